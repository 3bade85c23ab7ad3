// `mfswarm config`: validates a scenario (file, --set, --seed) and prints the effective
// configuration as canonical YAML on stdout. A file with a `sweep:` block prints the base scenario,
// the sweep block in canonical form and, as comments, every point with its overrides (each point
// is validated). Bad input throws InputError: main() prints every problem and exits with code 2.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/common.hpp"
#include "cli/memory_check.hpp"
#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::cli {
using study::expand;
using study::parse_sweep_block;
using study::split_sweep_block;
using study::SweepPoint;
using study::SweepSpec;

namespace {

// The base scenario, the sweep block and its points; loads back as the same sweep config.
std::string dump_sweep(const Scenario& base, const SweepSpec& spec,
                       const std::vector<SweepPoint>& points) {
  std::ostringstream o;
  o << dump_yaml(base) << "\nsweep:\n";
  std::istringstream block(spec.yaml());
  for (std::string line; std::getline(block, line);) o << "  " << line << "\n";
  o << "# " << points.size() << " points (variants outer, values inner), each the base with its "
    << "overrides:\n";
  for (const SweepPoint& p : points) {
    o << "#   " << p.name << ":";
    for (const std::string& ov : p.overrides) o << " " << ov;
    o << "\n";
  }
  return o.str();
}

// The memory line of `mfswarm run` on `s` (the larger of its solve and its run) on stderr, and
// when it does not fit, why and what would (the commands that work on it refuse it).
void print_memory(const Scenario& s, const CommonOptions& o, const std::string& which) {
  const int threads = thread_count(o);
  const Work w{.simulate = true, .solve_threads = threads, .sim_threads = threads};
  const MemoryEstimate e = with_process(estimate_work(s, w));
  const MemoryLimit limit = memory_limit(threads + 1);
  std::cerr << memory_line(e, limit) << which << '\n';
  try {
    require_fit(s, w, e, limit);
  } catch (const InputError& err) {
    std::cerr << "warning: memory: " << err.problems().front().message << '\n';
  }
}

// The airframe's figures (hover power, best endurance and range, the loiter) as YAML comments, so
// that the output still loads back.
std::string airframe_comments(const Scenario& s) {
  std::istringstream lines(FlightModel(s.airframe, s.costs.a_m).describe());
  std::string out;
  for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  return out;
}

}  // namespace

void register_config(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CommonOptions>();
  auto reference = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "config",
      "Validate a scenario and print the effective configuration (every key, with units) as YAML");
  add_common_options(*cmd, *opts, "");
  cmd->add_flag("--reference", *reference,
                "print the Markdown reference of every key (docs/configs.md) and exit");
  cmd->footer(
      "Examples:\n"
      "  mfswarm config --config configs/paper.yaml\n"
      "  mfswarm config --config configs/quick.yaml --set mfg.gamma=1 --set sim.replications=4 "
      "> effective.yaml\n"
      "  mfswarm config --reference > docs/configs.md\n"
      "Without --config the paper's Section IV scenario is the base. The output loads back to the "
      "same scenario. A file with a sweep: block (configs/study_quick.yaml) prints the base "
      "scenario, the sweep and every point. Exit code 2 and one message per problem when the "
      "configuration is invalid.");
  cmd->callback([opts, reference, &exit_code] {
    if (*reference) {
      std::cout << config_reference() << std::flush;
      exit_code = kOk;
      return;
    }
    std::string scenario_yaml, block;
    if (!opts->config.empty())
      split_sweep_block(read_config_text(opts->config), scenario_yaml, block);
    if (block.empty()) {
      const Scenario s = load_scenario(*opts);  // throws InputError with every problem
      std::cout << dump_yaml(s) << airframe_comments(s) << std::flush;
      if (!opts->quiet) print_memory(s, *opts, "");
    } else {
      const Scenario base =
          load_scenario_string(scenario_yaml, opts->config, scenario_overrides(*opts));
      const SweepSpec spec = parse_sweep_block(block, opts->config);
      const std::vector<SweepPoint> points = expand(spec, base);
      std::cout << dump_sweep(base, spec, points) << std::flush;
      if (!opts->quiet && !points.empty()) {  // the point that needs the most
        size_t big = 0;
        double most = 0.0;
        const int t = thread_count(*opts);
        for (size_t i = 0; i < points.size(); ++i) {
          const double b = estimate_work(points[i].scenario,
                                         {.simulate = true, .solve_threads = t, .sim_threads = t})
                               .total();
          if (b > most) most = b, big = i;
        }
        print_memory(points[big].scenario, *opts, " for its largest point, " + points[big].name);
      }
    }
    exit_code = kOk;
  });
}

}  // namespace mfswarm::cli
