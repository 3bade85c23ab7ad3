#include "cli/common.hpp"

namespace mfswarm::cli {

void register_all(CLI::App& app, int& exit_code) {
  (void)app;
  (void)exit_code;
}

}  // namespace mfswarm::cli
