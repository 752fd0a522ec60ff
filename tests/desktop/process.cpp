#include "process.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace envmap::test {

Process::Process(const std::vector<std::string>& argv, const Options& options) : options_(options) {
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
        // The child: only async-signal-safe calls matter little here; it execs at once.
        if (!options.cwd.empty() && chdir(options.cwd.c_str()) != 0) _exit(126);
        for (const auto& [name, value] : options.env) {
            if (value) setenv(name.c_str(), value->c_str(), 1);
            else unsetenv(name.c_str());
        }
        const int out = open(options.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(options.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0) _exit(126);
        dup2(out, 1), dup2(err, 2);
        close(out), close(err);
        execvp(args[0], args.data());
        std::fprintf(stderr, "cannot run %s\n", args[0]);
        _exit(127);
    }
}

Process::~Process() { kill(); }

bool Process::running() { return pid_ > 0 && !wait(Seconds(0)); }

std::optional<int> Process::wait(Seconds timeout) {
    if (status_ || pid_ <= 0) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        int raw = 0;
        if (waitpid(pid_, &raw, WNOHANG) == pid_) {
            status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
            return status_;
        }
        if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

void Process::kill() {
    if (pid_ <= 0 || status_) return;
    ::kill(pid_, SIGKILL);
    int raw = 0;
    waitpid(pid_, &raw, 0);
    status_ = 128 + SIGKILL;
}

std::string read_text(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

std::string Process::out() const { return read_text(options_.stdout_path); }
std::string Process::err() const { return read_text(options_.stderr_path); }

Completed run(const std::vector<std::string>& argv, const std::string& scratch, Seconds timeout,
              const std::map<std::string, std::optional<std::string>>& env) {
    static int counter = 0;
    const std::string stem = scratch + "/run-" + std::to_string(++counter);
    Process process(argv, {"", env, stem + ".out", stem + ".err"});
    Completed completed;
    const std::optional<int> status = process.wait(timeout);
    if (!status) process.kill();
    completed.status = status ? *status : -1;
    completed.out = process.out();
    completed.err = process.err();
    return completed;
}

bool wait_until(const std::function<bool()>& done, Seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() >= deadline) return done();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
}

}  // namespace envmap::test
