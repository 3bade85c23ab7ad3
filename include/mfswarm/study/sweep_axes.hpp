#pragma once
// A sweep's base scenario and its axes and variants, from a config (with or without a `sweep:`
// block) and the axes given beside it: `mfswarm sweep` and `ceiling` (--key, --values,
// --variant) and the Python module's ceiling().
#include <string>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::study {

struct SweepAxes {
  std::vector<std::string> keys;      // --key, once per axis
  std::vector<std::string> values;    // --values, one list per key (YAML scalars, ranges)
  std::vector<std::string> variants;  // --variant NAME[:key=value,...]
};

// The base scenario of the config file `config` (empty: the defaults) with `sets` applied, and its
// `sweep:` block as `spec` (empty when it has none). Throws InputError.
void load_sweep_base(const std::string& config, const std::vector<std::string>& sets,
                     Scenario& base, SweepSpec& spec);

// `axes` over `spec`: several keys make a grid that replaces the config's, the first key and its
// values replace the config's axis, the variants replace the config's; no variant gives one named
// "default". Without any axis it throws InputError when `axes_required`, else leaves `spec`
// without axes.
void apply_sweep_axes(const SweepAxes& axes, SweepSpec& spec, bool axes_required = true);

}  // namespace mfswarm::study
