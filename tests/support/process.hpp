// Child processes for the tests, the one way they start one: a program (envmap, envmap-render,
// xdotool) or a function run in a forked copy of the test (to cap its memory), each with its input
// from /dev/null, its output in files, a deadline, and killed when the test is done with it,
// whatever happened.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace envmap::test {

using Seconds = std::chrono::duration<double>;
// Variables to set (or, with nullopt, unset) in the child; the rest of the environment is inherited.
using Environment = std::map<std::string, std::optional<std::string>>;

struct Completed {
    int status = -1;  // exit status (128 + signal if a signal ended it); -1 if it ran past the deadline (and was killed)
    int signal = 0;   // the signal that ended it before the deadline; 0 if it exited (or ran past the deadline)
    std::string out, err;
};

class Process {
public:
    struct Options {
        std::string cwd;                       // empty: the test's own
        Environment env;
        std::string stdout_path, stderr_path;  // where the output goes (required); the same path for
                                               // both gives one stream, in the order it was written
        // Non-zero: the child's address space (RLIMIT_AS) is capped at what this test process uses
        // when it starts the child plus this many bytes. A larger allocation then fails in the child.
        std::size_t address_space_headroom = 0;
    };
    // Runs the program argv[0] (looked up in PATH unless it has a slash) with argv.
    Process(const std::vector<std::string>& argv, const Options& options);
    // Runs `body` in a forked copy of this process, which exits with the status it returns (125 if
    // it throws). What it writes to file descriptors 1 and 2 goes to the files, like a program's.
    Process(const std::function<int()>& body, const Options& options);
    ~Process();  // kills the process if it still runs
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    pid_t pid() const { return pid_; }
    bool running();
    // The exit status once it has exited within `timeout`; 128 + signal if a signal ended it (kill()
    // included); nullopt if still running at the deadline. Setting the child up (cwd, files, the
    // cap) failed: 126; the program cannot be run: 127.
    std::optional<int> wait(Seconds timeout);
    // The signal that ended it; 0 while it runs or if it exited.
    int signal() const { return signal_; }
    void kill();
    // Waits until it exits, kills it at the deadline, and gives its status and output.
    Completed finish(Seconds timeout);

    std::string out() const;  // what it wrote so far
    std::string err() const;

private:
    void start(const std::function<void()>& child);

    pid_t pid_ = -1;
    std::optional<int> status_;
    int signal_ = 0;
    Options options_;
};

// Runs a command to completion (or kills it at the deadline), its output in files under `scratch`.
Completed run(const std::vector<std::string>& argv, const std::string& scratch, Seconds timeout = Seconds(30),
              const Environment& env = {});

// Runs envmap-render (ENVMAP_RENDER_EXE) with `args`, its output captured under a scratch folder;
// a run past 60 s is killed and fails the test: a hang is a failure too.
Completed run_render(const std::vector<std::string>& args, const Environment& env = {});

// "exit 3\nstderr: ...\nstdout: ...", for a failed expectation's message.
std::string describe(const Completed& run);

// Polls `done` every 50 ms until it holds or the deadline passes.
bool wait_until(const std::function<bool()>& done, Seconds timeout);

}  // namespace envmap::test
