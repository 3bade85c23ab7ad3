// A sweep's base and axes from a config and the axes beside it (sweep_axes.hpp).
#include "mfswarm/study/sweep_axes.hpp"

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {

void load_sweep_base(const std::string& config, const std::vector<std::string>& sets,
                     Scenario& base, SweepSpec& spec) {
  spec = SweepSpec{};
  if (config.empty()) {
    base = apply_overrides(paper_defaults(), sets);
    return;
  }
  std::string scenario_yaml, block;
  split_sweep_block(read_config_text(config), scenario_yaml, block);
  base = load_scenario_string(scenario_yaml, config, sets);
  if (!block.empty()) spec = parse_sweep_block(block, config);
}

void apply_sweep_axes(const SweepAxes& o, SweepSpec& spec, bool axes_required) {
  if (o.keys.size() > 1 || o.values.size() > 1) {  // a grid: the flags' axes replace the file's
    if (o.keys.size() != o.values.size())
      throw InputError("--values", "a grid takes one --values after each --key; got " +
                                       std::to_string(o.keys.size()) + " --key and " +
                                       std::to_string(o.values.size()) + " --values");
    spec.grid.clear();
    for (size_t i = 1; i < o.keys.size(); ++i)
      spec.grid.push_back({o.keys[i], expand_values("--values", {o.values[i]})});
  }
  if (!o.keys.empty()) spec.key = o.keys.front();
  if (!o.values.empty()) spec.values = expand_values("--values", {o.values.front()});
  if (!o.variants.empty()) {
    spec.variants.clear();
    for (const std::string& v : o.variants) spec.variants.push_back(parse_variant_flag(v));
  }
  if (spec.variants.empty()) spec.variants.push_back({"default", {}, {}, {}});
  if (axes_required || !spec.keys().empty() || !spec.values.empty()) check_axes(spec);
}

}  // namespace mfswarm::study
