// Fuzz target: --set overrides, one per line of the input, applied to the paper's defaults as
// `mfswarm CMD --set a=b --set c=d` does. Bad overrides must end in InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> sets;
  for (std::string line; std::getline(in, line);) sets.push_back(line);
  try {
    (void)mfswarm::apply_overrides(mfswarm::paper_defaults(), sets);
  } catch (const mfswarm::InputError&) {
  }
  return 0;
}
