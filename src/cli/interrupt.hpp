#pragma once
// Ctrl-C handling for long commands: while a SigintGuard lives, SIGINT (and SIGTERM, which
// mpirun sends every rank on Ctrl-C) sets a flag that the
// solver loop, the simulator (SimOptions::stop) and the sweep check; finished work is kept and the
// command exits with 130. A second Ctrl-C ends the process at once (SA_RESETHAND).
#include <atomic>
#include <csignal>

namespace mfswarm::cli {

// The flag SIGINT sets; reset to false by every new SigintGuard.
std::atomic<bool>& interrupt_flag();

class SigintGuard {
 public:
  SigintGuard();
  ~SigintGuard();
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  struct sigaction old_ {};
  struct sigaction old_term_ {};
};

}  // namespace mfswarm::cli
