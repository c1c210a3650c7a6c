// SPDX-License-Identifier: Apache-2.0
// cv::FileStorage parse in a child process with a deadline (see yaml_guard.hpp).
#include "yaml_guard.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <opencv2/core.hpp>

namespace omnicalib {

bool fileStorageParsesInTime(const std::string& source, int flags, double seconds) {
    const pid_t pid = fork();
    if (pid < 0) return true;  // no child: the caller parses unguarded, as before
    if (pid == 0) {
        try {
            cv::FileStorage fs(source, flags);
        } catch (...) {
        }
        _exit(0);
    }
    // Poll every 1 ms at first, then every 10 ms.
    timespec step{0, 1000000};
    for (double waited = 0; waited < seconds;) {
        int status = 0;
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (done < 0) return true;  // not our child any more (cannot happen): do not block
        nanosleep(&step, nullptr);
        waited += step.tv_nsec * 1e-9;
        if (waited > 0.05) step.tv_nsec = 10000000;
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    return false;
}

}  // namespace omnicalib
