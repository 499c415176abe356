#pragma once
// Whether gp::emd sifts on a second thread depends on the load of the machine
// (cores_free_for_team, sift_team_policy.cpp). Knowing the load means reading /proc/loadavg,
// and the numerics library reads no files: the io library installs the probe that does
// (io/system_load.cpp), and where none is installed the load is unknown, which is treated as
// when /proc/loadavg cannot be read (a team is used).
#include <optional>

namespace gp::detail {

// The number of runnable tasks on the machine now, the caller included; nullopt when unknown.
using RunnableTasksProbe = std::optional<unsigned long> (*)();

// Makes `probe` (nullptr: none) the one every later cores_free_for_team asks; returns the
// previous one.
RunnableTasksProbe set_runnable_tasks_probe(RunnableTasksProbe probe);

}   // namespace gp::detail
