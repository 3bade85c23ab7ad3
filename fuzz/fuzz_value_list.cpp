// Fuzz target: the value lists of --values (sweep), --height and --d2d (channel): items split at
// newlines, each a comma list of values and start:stop:step ranges. Bad lists must end in
// InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> items;
  for (std::string line; std::getline(in, line);) items.push_back(line);
  try {
    (void)mfswarm::study::expand_values("--values", items);
  } catch (const mfswarm::InputError&) {
  }
  try {
    (void)mfswarm::study::parse_numbers("--d2d", items);
  } catch (const mfswarm::InputError&) {
  }
  return 0;
}
