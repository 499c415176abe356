#pragma once
// A set of files in one folder that belong together (emdav's av.csv, coefficients.csv,
// imfs.csv and summary.json): the folder shows the previous set or the new one, never a mix.
//
// Every member is first written whole to a temporary file in the folder (atomic_write.hpp);
// a failure there (full disk, error, signal) removes the temporary files and leaves the
// previous set as it was. Then, with SIGINT, SIGTERM, SIGHUP and SIGQUIT held back, the set
// is switched in by renames: the marker (the last member) is removed first, the other members
// are renamed into place, the names of `obsolete` (members of an earlier set that this one
// does not have, e.g. imfs.csv) are removed, and the marker is renamed in last. A set without
// its marker is therefore incomplete (only a power cut or SIGKILL in that short switch can
// leave one). Other files in the folder are never touched.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace gp {

struct FileSetMember {
    std::string name;   // file name inside the folder
    std::function<void(std::ostream&)> write;
};

// Creates `folder` if missing. Throws InputError naming the file or folder on failure.
void write_file_set(const std::string& folder, const std::vector<FileSetMember>& members,
                    const std::vector<std::string>& obsolete);

}   // namespace gp
