// A sweep's axes from the flags and the config (sweep_axes.hpp).
#include "cli/sweep_axes.hpp"

#include <CLI/CLI.hpp>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {

void add_sweep_axes_options(CLI::App& cmd, SweepAxesOptions& opts) {
  cmd.add_option("--key", opts.keys,
                 "Config key to sweep, e.g. mfg.gamma; repeated with --values, a grid")
      ->allow_extra_args(false);
  cmd.add_option("--values", opts.values,
                 "Values of the --key before: a list 0.1,1,10 or a range start:stop:step")
      ->allow_extra_args(false);
  cmd.add_option("--variant", opts.variants,
                 "Variant NAME[:key=value,...] crossed with the values (repeatable), "
                 "e.g. baseline:costs.w_e=0");
}

void load_sweep(const CommonOptions& common, const SweepAxesOptions& o, Scenario& base,
                study::SweepSpec& spec, bool axes_required) {
  const std::vector<std::string> sets = scenario_overrides(common);
  std::string block;
  if (common.config.empty()) {
    base = apply_overrides(paper_defaults(), sets);
  } else {
    std::string scenario_yaml;
    study::split_sweep_block(read_config_text(common.config), scenario_yaml, block);
    base = load_scenario_string(scenario_yaml, common.config, sets);
  }
  if (!block.empty()) spec = study::parse_sweep_block(block, common.config);
  if (o.keys.size() > 1 || o.values.size() > 1) {  // a grid: the flags' axes replace the file's
    if (o.keys.size() != o.values.size())
      throw InputError("--values", "a grid takes one --values after each --key; got " +
                                       std::to_string(o.keys.size()) + " --key and " +
                                       std::to_string(o.values.size()) + " --values");
    spec.grid.clear();
    for (size_t i = 1; i < o.keys.size(); ++i)
      spec.grid.push_back({o.keys[i], study::expand_values("--values", {o.values[i]})});
  }
  if (!o.keys.empty()) spec.key = o.keys.front();
  if (!o.values.empty()) spec.values = study::expand_values("--values", {o.values.front()});
  if (!o.variants.empty()) {
    spec.variants.clear();
    for (const std::string& v : o.variants) spec.variants.push_back(study::parse_variant_flag(v));
  }
  if (spec.variants.empty()) spec.variants.push_back({"default", {}, {}, {}});
  if (axes_required || !spec.keys().empty() || !spec.values.empty()) study::check_axes(spec);
}

}  // namespace mfswarm::cli
