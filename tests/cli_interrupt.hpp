#pragma once
// Commands started in a child process, and Ctrl-C sent to them: the exit status and how long the
// command took to stop.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/test_support.hpp"

namespace mfswarm::test {

// Starts mfswarm with `args` in a child process (stdout and stderr shared); returns its pid.
inline pid_t start_mfswarm(std::vector<std::string> args) {
  args.insert(args.begin(), mfswarm_binary());
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

struct Interrupted {
  int status = 0;
  double seconds = 0.0;  // from SIGINT to the end; 1e9 when killed after 20 s
};

// Sends SIGINT to the child `pid` and waits for it to end (it is killed after 20 s).
inline Interrupted interrupt(pid_t pid) {
  kill(pid, SIGINT);
  const auto t0 = std::chrono::steady_clock::now();
  Interrupted r;
  pid_t ended = 0;
  for (int i = 0; i < 2000 && ended == 0; ++i) {
    ended = waitpid(pid, &r.status, WNOHANG);
    if (ended == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (ended == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &r.status, 0);
    r.seconds = 1e9;
  }
  return r;
}

// Runs mfswarm with `args`, sends SIGINT after `wait_ms`, and waits for the end.
inline Interrupted interrupt_after(const std::vector<std::string>& args, int wait_ms) {
  const pid_t pid = start_mfswarm(args);
  std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
  return interrupt(pid);
}

}  // namespace mfswarm::test
