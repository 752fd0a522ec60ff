#include "support/process.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace envmap::test {
namespace {

std::string read_text(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

// In the child: caps the address space at its present size (that of the test process it was
// forked from) plus `headroom`.
bool cap_address_space(std::size_t headroom) {
    long pages = 0;
    if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
        std::fclose(statm);
    }
    const rlim_t cap = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + rlim_t(headroom);
    const rlimit limit{cap, cap};
    return pages > 0 && setrlimit(RLIMIT_AS, &limit) == 0;
}

}  // namespace

Process::Process(const std::vector<std::string>& argv, const Options& options) : options_(options) {
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    start([&] {
        execvp(args[0], args.data());
        std::fprintf(stderr, "cannot run %s\n", args[0]);
        _exit(127);
    });
}

Process::Process(const std::function<int()>& body, const Options& options) : options_(options) {
    start([&] {
        int status = 125;
        try {
            status = body();
        } catch (...) {
        }
        std::fflush(nullptr);
        _exit(status);
    });
}

void Process::start(const std::function<void()>& child) {
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ < 0) {
        status_ = 127;
        return;
    }
    if (pid_ > 0) return;
    // The child (the test process has no other threads): set up, then exec or run the body.
    if (!options_.cwd.empty() && chdir(options_.cwd.c_str()) != 0) _exit(126);
    for (const auto& [name, value] : options_.env) {
        if (value) setenv(name.c_str(), value->c_str(), 1);
        else unsetenv(name.c_str());
    }
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(options_.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = options_.stderr_path == options_.stdout_path
                        ? dup(out)
                        : open(options_.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(126);
    dup2(in, 0), dup2(out, 1), dup2(err, 2);
    close(in), close(out), close(err);
    if (options_.address_space_headroom && !cap_address_space(options_.address_space_headroom)) _exit(126);
    child();
    _exit(127);
}

Process::~Process() { kill(); }

bool Process::running() { return pid_ > 0 && !wait(Seconds(0)); }

std::optional<int> Process::wait(Seconds timeout) {
    if (status_ || pid_ <= 0) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    // A short first poll, for the many children that are done in milliseconds; then every 20 ms.
    auto pause = std::chrono::milliseconds(1);
    while (true) {
        int raw = 0;
        if (waitpid(pid_, &raw, WNOHANG) == pid_) {
            signal_ = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
            status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + signal_;
            return status_;
        }
        if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::milliseconds(20));
    }
}

void Process::kill() {
    if (pid_ <= 0 || status_) return;
    ::kill(pid_, SIGKILL);
    int raw = 0;
    waitpid(pid_, &raw, 0);
    signal_ = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + signal_;
}

std::string Process::out() const { return read_text(options_.stdout_path); }
std::string Process::err() const { return read_text(options_.stderr_path); }

Completed Process::finish(Seconds timeout) {
    Completed completed;
    if (const std::optional<int> status = wait(timeout)) {
        completed.status = *status;
        completed.signal = signal_;
    } else {
        kill();
    }
    completed.out = out();
    completed.err = err();
    return completed;
}

Completed run(const std::vector<std::string>& argv, const std::string& scratch, Seconds timeout,
              const Environment& env) {
    static int counter = 0;
    const std::string stem = scratch + "/run-" + std::to_string(++counter);
    Process::Options options;
    options.env = env;
    options.stdout_path = stem + ".out";
    options.stderr_path = stem + ".err";
    return Process(argv, options).finish(timeout);
}

bool wait_until(const std::function<bool()>& done, Seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() >= deadline) return done();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
}

Completed run_render(const std::vector<std::string>& args, const Environment& env) {
    TempDir capture;
    std::vector<std::string> argv{ENVMAP_RENDER_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    const Completed completed = run(argv, capture.path(), Seconds(60), env);
    if (completed.status == -1) ADD_FAILURE() << "envmap-render hung; killed after 60 s";
    return completed;
}

std::string describe(const Completed& run) {
    return "exit " + std::to_string(run.status) + (run.signal ? ", signal " + std::to_string(run.signal) : "") +
           "\nstderr: " + run.err + "\nstdout: " + run.out.substr(0, 400);
}

}  // namespace envmap::test
