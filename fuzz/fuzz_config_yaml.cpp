// Fuzz target: a config file's text, as `mfswarm config --config FILE` reads it. The scenario part
// goes through the pre-scan, the field table and validation; a sweep: block is parsed and expanded
// into its points. Bad text must end in InputError, never in another exception or a crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::string scenario_yaml, block;
    mfswarm::study::split_sweep_block(text, scenario_yaml, block);
    const mfswarm::Scenario base = mfswarm::load_scenario_string(scenario_yaml, "fuzz.yaml");
    // The canonical dump must load back to a valid scenario.
    (void)mfswarm::load_scenario_string(mfswarm::dump_yaml(base), "dump");
    if (!block.empty()) {
      const mfswarm::study::SweepSpec spec = mfswarm::study::parse_sweep_block(block, "fuzz.yaml");
      // At most 64 points (variants x the largest value list x the grid's axes): each point
      // loads a whole scenario, and a large grid of bad keys is slow, not wrong.
      std::size_t values = spec.values.size();
      for (const auto& v : spec.variants) values = std::max(values, v.values.size());
      std::size_t points = spec.variants.size() * std::max<std::size_t>(1, values);
      for (const auto& axis : spec.grid) points *= std::max<std::size_t>(1, axis.values.size());
      if (points <= 64) (void)expand(spec, base);
    }
  } catch (const mfswarm::InputError&) {
  }
  return 0;
}
