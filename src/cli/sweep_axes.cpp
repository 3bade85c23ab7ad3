// A sweep's axes from the flags and the config (sweep_axes.hpp).
#include "cli/sweep_axes.hpp"

#include <CLI/CLI.hpp>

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
  study::load_sweep_base(common.config, scenario_overrides(common), base, spec);
  study::apply_sweep_axes(o, spec, axes_required);
}

}  // namespace mfswarm::cli
