#include "signals.hpp"

#include <csignal>

#include "gyroprint/io/temp_files.hpp"

namespace gp::cli {
namespace {

void cleanup_and_die(int sig) {
    // A set of renames is being switched in: it ends first, then raises the signal again.
    if (gp::defer_signal(sig)) return;
    gp::remove_temporary_files();
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

}   // namespace

void install_cleanup_on_signals() {
    struct sigaction sa {};
    sa.sa_handler = cleanup_and_die;
    sa.sa_flags = SA_NODEFER;
    sigemptyset(&sa.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXFSZ}) {
        struct sigaction old {};
        // A signal ignored by whoever started us (nohup, a shell's background job) stays ignored.
        if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(s, &sa, nullptr);
    }
}

}   // namespace gp::cli
