#include "cli/interrupt.hpp"

namespace mfswarm::cli {
namespace {
std::atomic<bool> g_interrupted{false};  // the only state a signal handler may touch
extern "C" void on_sigint(int) { g_interrupted.store(true); }
}  // namespace

std::atomic<bool>& interrupt_flag() { return g_interrupted; }

SigintGuard::SigintGuard() {
  g_interrupted.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_);
  sigaction(SIGTERM, &sa, &old_term_);  // mpirun turns Ctrl-C into SIGTERM for every rank
}

SigintGuard::~SigintGuard() {
  sigaction(SIGINT, &old_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

}  // namespace mfswarm::cli
