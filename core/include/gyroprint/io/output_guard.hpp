#pragma once
// The one check every writer of a command makes before it starts: an output must never be
// one of the inputs, whatever the spelling (relative or absolute, "..", symbolic links, hard
// links, bind mounts), because writing it would destroy the recording.
#include <string>
#include <vector>

#include "gyroprint/common/error.hpp"

namespace gp {

// A usage error: the command line names an input as an output.
class OutputIsInputError : public SettingsError {
public:
    using SettingsError::SettingsError;
};

struct NamedOutput {
    std::string path;     // the file that would be written
    std::string option;   // how the user named it, for the message ("--output", "--results")
};

// Throws OutputIsInputError when an output resolves to an input: the same canonical path, or
// the same file by device and inode. An input folder (a ROS 2 bag) counts with every file
// directly in it; a metadata.yaml input counts with its folder. "-" and descriptors of the
// process (/dev/stdout) are never inputs of this kind and are skipped.
void check_outputs_are_not_inputs(const std::vector<NamedOutput>& outputs,
                                  const std::vector<std::string>& inputs);

}   // namespace gp
