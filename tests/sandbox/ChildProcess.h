#pragma once
// Runs minnaert-sandbox as a child process (stdout and stderr captured to
// files), optionally sending it a signal once a condition holds.
#include <functional>
#include <string>
#include <vector>

namespace mn::test {

struct ChildResult {
    int exitCode = -1;      // exit status, or 128 + signal when killed by one
    std::string out, err;   // captured stdout / stderr
    bool timedOut = false;
};

// Runs the sandbox with args. If interruptWhen is given, it is polled every
// 50 ms and SIGINT is sent once it returns true. Kills the child after
// timeoutSeconds.
ChildResult runSandbox(const std::vector<std::string>& args, double timeoutSeconds = 120,
                       const std::function<bool()>& interruptWhen = {});

// The same with more control: which signal, sent again after a delay, and the
// child's working directory.
struct ChildOptions {
    double timeoutSeconds = 120;
    std::function<bool()> signalWhen;  // polled every 10 ms; the signal goes once it is true
    int signal = 2;                    // SIGINT
    int repeatAfterMs = -1;            // >= 0: the same signal once more after this delay
    std::string workingDir;            // empty: the test's own
};
ChildResult runSandbox(const std::vector<std::string>& args, const ChildOptions& options);

std::string sandboxExe();
std::string testOutDir(const std::string& name);  // fresh (emptied) folder per test

}  // namespace mn::test
