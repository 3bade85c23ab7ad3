#pragma once
// The flags that define a sweep's axes and variants, shared by `sweep` and `ceiling`, and the
// sweep they give together with --config's `sweep:` block.
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "mfswarm/study/sweep_axes.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::cli {

using SweepAxesOptions = study::SweepAxes;  // --key, --values, --variant

// Adds --key, --values and --variant.
void add_sweep_axes_options(CLI::App& cmd, SweepAxesOptions& opts);

// The base scenario and the sweep, from --config (with or without a sweep: block) and the flags.
// Without any axis it throws InputError when `axes_required`, else leaves `spec` without axes.
void load_sweep(const CommonOptions& common, const SweepAxesOptions& axes, Scenario& base,
                study::SweepSpec& spec, bool axes_required = true);

}  // namespace mfswarm::cli
