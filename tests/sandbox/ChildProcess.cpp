#include "ChildProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace mn::test {
namespace fs = std::filesystem;

std::string sandboxExe() { return MN_SANDBOX_EXE; }

std::string testOutDir(const std::string& name) {
    const fs::path dir = fs::path(MN_SANDBOX_TEST_OUT) / name;
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    return dir.string();
}

namespace {
std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
}  // namespace

ChildResult runSandbox(const std::vector<std::string>& args, double timeoutSeconds,
                       const std::function<bool()>& interruptWhen) {
    ChildOptions o;
    o.timeoutSeconds = timeoutSeconds;
    o.signalWhen = interruptWhen;
    return runSandbox(args, o);
}

ChildResult runSandbox(const std::vector<std::string>& args, const ChildOptions& options) {
    const double timeoutSeconds = options.timeoutSeconds;
    const std::function<bool()>& interruptWhen = options.signalWhen;
    const int pollMs = interruptWhen ? 10 : 50;
    static int counter = 0;
    const fs::path logDir = fs::path(MN_SANDBOX_TEST_OUT) / "logs";
    fs::create_directories(logDir);
    const std::string id = std::to_string(getpid()) + "_" + std::to_string(counter++);
    const std::string outPath = (logDir / ("out_" + id + ".txt")).string();
    const std::string errPath = (logDir / ("err_" + id + ".txt")).string();

    std::vector<std::string> full{sandboxExe()};
    full.insert(full.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : full) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 29))
    if (!options.workingDir.empty()) posix_spawn_file_actions_addchdir_np(&fa, options.workingDir.c_str());
#endif
    // The child must run headless whatever the test machine has.
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string s(*e);
        if (s.rfind("DISPLAY=", 0) == 0 || s.rfind("WAYLAND_DISPLAY=", 0) == 0) continue;
        env.push_back(s);
    }
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);

    pid_t pid = 0;
    ChildResult r;
    if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data()) != 0) {
        posix_spawn_file_actions_destroy(&fa);
        r.err = "posix_spawn failed for " + full[0];
        return r;
    }
    posix_spawn_file_actions_destroy(&fa);

    const auto start = std::chrono::steady_clock::now();
    bool interrupted = false, repeated = false;
    std::chrono::steady_clock::time_point signalledAt;
    int status = 0;
    for (;;) {
        const pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > timeoutSeconds) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            r.timedOut = true;
            break;
        }
        if (interruptWhen && !interrupted && interruptWhen()) {
            kill(pid, options.signal);
            interrupted = true;
            signalledAt = std::chrono::steady_clock::now();
        }
        if (interrupted && !repeated && options.repeatAfterMs >= 0 &&
            std::chrono::steady_clock::now() - signalledAt >= std::chrono::milliseconds(options.repeatAfterMs)) {
            kill(pid, options.signal);
            repeated = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(pollMs));
    }
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.out = slurp(outPath);
    r.err = slurp(errPath);
    return r;
}

}  // namespace mn::test
