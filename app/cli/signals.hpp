#pragma once
// What gyroprint-cli does when it is told to stop.
namespace gp::cli {

// On SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE and SIGXFSZ: remove the temporary files being
// written (gp::remove_temporary_files), then die of the same signal as without the handler,
// so that the caller sees the usual status (130 for Ctrl-C in a shell).
void install_cleanup_on_signals();

}   // namespace gp::cli
