// Child processes for the desktop tests: the envmap window, envmap-render and xdotool, each with
// its output in files, a deadline, and killed when the test is done with it, whatever happened.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace envmap::test {

using Seconds = std::chrono::duration<double>;

class Process {
public:
    struct Options {
        std::string cwd;                                      // empty: the test's own
        std::map<std::string, std::optional<std::string>> env;  // set (or, with nullopt, unset)
        std::string stdout_path, stderr_path;                 // where the output goes (required)
    };
    Process(const std::vector<std::string>& argv, const Options& options);
    ~Process();  // kills the process if it still runs
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    pid_t pid() const { return pid_; }
    bool running();
    // The exit status once it has exited within `timeout`; 128 + signal if killed by one; nullopt if
    // still running at the deadline.
    std::optional<int> wait(Seconds timeout);
    void kill();

    std::string out() const;  // what it wrote so far
    std::string err() const;

private:
    pid_t pid_ = -1;
    std::optional<int> status_;
    Options options_;
};

struct Completed {
    int status = -1;  // exit status; -1 if it ran past the deadline (and was killed)
    std::string out, err;
};
// Runs a command to completion (or kills it at the deadline), its output in files under `scratch`.
Completed run(const std::vector<std::string>& argv, const std::string& scratch, Seconds timeout = Seconds(30),
              const std::map<std::string, std::optional<std::string>>& env = {});

// Polls `done` every 50 ms until it holds or the deadline passes.
bool wait_until(const std::function<bool()>& done, Seconds timeout);

std::string read_text(const std::string& path);

}  // namespace envmap::test
