// `mfswarm nash`: the ε-Nash gap of a policy table at finite N (study/nash.hpp): for each swarm
// size, one UAV's best response while the others fly the table, its mean-field gap and its
// Monte Carlo gain with common random numbers -> nash.h5.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/failure.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_check.hpp"
#include "cli/policy_fit.hpp"
#include "cli/progress.hpp"
#include "cli/ranks.hpp"
#include "cli/terminal_steps.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/nash_file.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/policy_match.hpp"
#include "mfswarm/study/nash.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {
namespace {

struct NashCliOptions {
  CommonOptions common;
  std::string policy;              // --policy FILE; empty: solve the scenario first
  std::string deviation;           // --deviation FILE; empty: the best response
  std::vector<std::string> sizes;  // --sizes
  int replications = 0;            // --replications; 0: sim.replications
  long long uav_runs = 0;          // --uav-runs; 0: --replications per size
  int deviators = 0;               // --deviators; 0: min(N, 16)
};

constexpr int kMaxSize = 1000000;  // N above this is refused: its O(N) cost sums per step

std::vector<int> parse_sizes(const std::vector<std::string>& items) {
  const std::vector<double> values = study::parse_numbers("--sizes", items);
  std::vector<int> sizes;
  for (double v : values) {
    if (!(v >= 2.0) || v > kMaxSize || v != std::floor(v)) {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v);
      throw InputError("--sizes", "every size must be a whole number of UAVs from 2 to " +
                                      std::to_string(kMaxSize) + "; got " + got +
                                      ", e.g. --sizes 10,100,1000");
    }
    sizes.push_back(static_cast<int>(v));
  }
  if (sizes.empty()) throw InputError("--sizes", "give at least one size, e.g. --sizes 10,100");
  return sizes;
}

// What the estimator assumes of the scenario (docs/model.md section 9): the others fly `table`
// control, which does not react to the deviator, and their wind is independent of its.
void check_scenario(const Scenario& s, const std::string& config) {
  const SourceLocation where{config.empty() ? "defaults and --set" : config, 0, 0};
  std::vector<Problem> problems;
  if (s.sim.control != ControlMode::table)
    problems.push_back({"sim.control",
                        "nash needs table control (the others fly the table and do not react to "
                        "the deviator); set sim.control: table",
                        where});
  if (s.wind.common_share != 0.0)
    problems.push_back({"wind.common_share",
                        "nash needs independent wind (the best response is against the others' "
                        "law, which a common gust correlates); set wind.common_share: 0",
                        where});
  if (!problems.empty()) throw InputError(std::move(problems));
}

io::NashTable table_of(const study::NashResult& r) {
  io::NashTable t;
  io::SizeCount reps{"replications", "replications flown", {}},
      devs{"deviators", "deviating UAVs per replication", {}};
  for (const study::NashSize& z : r.sizes) {
    t.sizes.push_back(z.num_uavs);
    reps.values.push_back(z.replications);
    devs.values.push_back(z.deviators);
  }
  t.counts = {reps, devs};
  struct Column {
    const char* name;
    const char* units;
    const char* description;
    double (*get)(const study::NashSize&);
  };
  static const Column columns[] = {
      {"share", "1", "(N - 1)/N: the weight of the others in one UAV's cost",
       [](const study::NashSize& z) { return z.share; }},
      {"gap_mf", "cost*s",
       "mean-field ε: J(table) - J(best response) of one UAV against the others' law",
       [](const study::NashSize& z) { return z.gap_mf; }},
      {"cost_table_mf", "cost*s", "mean-field J over [0, T] of one UAV flying the table",
       [](const study::NashSize& z) { return z.cost_table_mf; }},
      {"cost_best_mf", "cost*s", "mean-field J over [0, T] of one UAV flying its best response",
       [](const study::NashSize& z) { return z.cost_best_mf; }},
      {"value_best_mf", "cost*s", "the HJB's value of the best response, int m0 psi_BR(0)",
       [](const study::NashSize& z) { return z.value_best_mf; }},
      {"max_velocity_change", "m/s", "largest |v_BR - v_table| over the table's levels and cells",
       [](const study::NashSize& z) { return z.max_deviation; }},
      {"gain_mf", "cost*s",
       "mean-field prediction of gain: J(table) - J(what the deviators fly), the best response "
       "or --deviation",
       [](const study::NashSize& z) { return z.gain_mf; }},
      {"gain", "cost*s",
       "Monte Carlo gain J(conforming) - J(deviating) of one UAV with common random numbers: a "
       "lower bound of ε(N)",
       [](const study::NashSize& z) { return z.gain.mean; }},
      {"gain_ci95", "cost*s", "95% CI half-width of gain over replications",
       [](const study::NashSize& z) { return z.gain.ci95; }},
      {"cost_conform", "cost*s", "Monte Carlo J over [0, T] of one UAV flying the table",
       [](const study::NashSize& z) { return z.cost_conform.mean; }},
      {"cost_conform_ci95", "cost*s", "95% CI half-width of cost_conform",
       [](const study::NashSize& z) { return z.cost_conform.ci95; }},
      {"cost_deviate", "cost*s",
       "Monte Carlo J over [0, T] of one UAV flying the deviation (its best response or "
       "--deviation)",
       [](const study::NashSize& z) { return z.cost_deviate.mean; }},
      {"cost_deviate_ci95", "cost*s", "95% CI half-width of cost_deviate",
       [](const study::NashSize& z) { return z.cost_deviate.ci95; }},
  };
  for (const Column& c : columns) {
    io::CellColumn col{c.name, c.units, c.description, {}};
    for (const study::NashSize& z : r.sizes) col.values.push_back(c.get(z));
    t.columns.push_back(std::move(col));
  }
  t.quantities = {"cost_conform", "cost_deviate", "gain"};
  size_t most = 0;
  for (const study::NashSize& z : r.sizes) most = std::max(most, z.rows.size());
  t.rows.assign(r.sizes.size() * most, NAN);
  for (size_t i = 0; i < r.sizes.size(); ++i)
    std::copy(r.sizes[i].rows.begin(), r.sizes[i].rows.end(),
              t.rows.begin() + static_cast<std::ptrdiff_t>(i * most));
  t.rows_units = "cost*s";
  t.rows_description = "per replication: the mean over its deviators of each quantity";
  t.attributes = {
      {"gap_floor_mf", r.gap_floor_mf},           {"fit_mf_slope", r.fit_mf.slope},
      {"fit_mf_slope_ci95", r.fit_mf.slope_ci95}, {"fit_mf_amplitude", r.fit_mf.amplitude},
      {"fit_mf_points", r.fit_mf.points},         {"fit_mc_slope", r.fit_mc.slope},
      {"fit_mc_slope_ci95", r.fit_mc.slope_ci95}, {"fit_mc_amplitude", r.fit_mc.amplitude},
      {"fit_mc_points", r.fit_mc.points}};
  return t;
}

void print_summary(const study::NashResult& r, const std::string& path) {
  std::printf("nash: %zu size%s in %.1f s -> %s\n", r.sizes.size(), r.sizes.size() == 1 ? "" : "s",
              r.seconds, path.c_str());
  std::printf("  mean-field gap at N -> infinity (the numerics' floor): %.4g cost*s\n",
              r.gap_floor_mf);
  std::printf("  %8s %12s %12s %12s %12s %10s\n", "N", "J table", "gap MF", "gain MC", "+-95%",
              "|dv| max");
  for (const study::NashSize& z : r.sizes)
    std::printf("  %8d %12.6g %12.4g %12.4g %12.2g %10.3g\n", z.num_uavs, z.cost_table_mf, z.gap_mf,
                z.gain.mean, z.gain.ci95, z.max_deviation);
  auto fit = [](const char* what, const study::PowerFit& f) {
    if (f.points < 2)
      std::printf("  %s: fewer than 2 resolved sizes, no slope\n", what);
    else
      std::printf("  %s: ε ~ N^(%.3f +- %.3f) over %d sizes\n", what, f.slope, f.slope_ci95,
                  f.points);
  };
  fit("mean-field gap", r.fit_mf);
  fit("Monte Carlo gain", r.fit_mc);
}

int run_nash(const NashCliOptions& o) {
  Scenario s;
  std::vector<int> sizes;
  std::optional<PolicyTable> policy, deviation;
  std::string warning;
  io::OutputLock lock;
  ranks::agree_on_setup(
      [&] {
        s = load_scenario(o.common);
        sizes = parse_sizes(o.sizes);
        if (o.replications > 0 && o.uav_runs > 0)
          throw InputError("--uav-runs", "give --replications or --uav-runs, not both");
        if (o.replications == 1)
          throw InputError("--replications", "a CI needs at least 2 replications; got 1");
        check_scenario(s, o.common.config);
        check_writable(o.common.output, "-o");
        lock = lock_output(o.common.output, "-o", "mfswarm nash");
        if (!o.policy.empty()) {
          policy = io::load_policy_file(o.policy);
          warning = check_policy_fits(*policy, s, o.policy, o.common.config);
        }
        // The best response holds what a solve does (the control and density at every level),
        // beside the table; the agents, the largest N on every thread.
        Scenario largest = s;
        largest.geometry.num_uavs = *std::max_element(sizes.begin(), sizes.end());
        const int threads = thread_count(o.common);
        check_memory(largest,
                     {.solve = true,
                      .simulate = true,
                      .solve_threads = threads,
                      .sim_threads = threads,
                      .policy_bytes = policy ? resident_bytes(*policy) : 0.0},
                     o.common.quiet || ranks::rank() != 0);
        if (!o.deviation.empty()) {
          deviation = io::load_policy_file(o.deviation);
          io::check_policy_dims(deviation->dims, s.geometry.dims, o.deviation,
                                o.common.config.empty() ? "defaults and --set" : o.common.config);
        }
      },
      describe_failure);
  const bool root = ranks::rank() == 0;
  if (!warning.empty() && root) std::cerr << "nash: warning: " << warning << "\n";
  const SigintGuard guard;
  if (!policy) {  // every rank solves (deterministic), as `run` does
    CommonOptions solve_options = o.common;
    solve_options.quiet = o.common.quiet || !root;
    bool stopped = false;
    try {
      policy = solve_with_progress(s, solve_options, &interrupt_flag());
    } catch (const SolveInterrupted&) {
      stopped = true;
    }
    if (ranks::max_over_ranks(stopped ? kInterrupted : kOk) != kOk) {
      if (root) std::cerr << "nash: interrupted during the solve; nothing was written\n";
      return kInterrupted;
    }
    if (!solve_options.quiet) std::cout << "solve: " << study::describe_solve(*policy) << '\n';
  }
  study::NashOptions no;
  no.sizes = sizes;
  no.replications = o.replications;
  no.deviators = o.deviators;
  no.deviation = deviation ? &*deviation : nullptr;
  no.threads = thread_count(o.common);
  no.uav_runs = o.uav_runs;
  no.block = ranks::replication_block;
  no.stop = &interrupt_flag();
  Progress progress(show_progress(o.common) && root, "nash");
  no.progress = [&](int size, int done, int total) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "N = %d: replication %d of %d", sizes[size], done, total);
    progress.text(buf);
  };
  study::NashResult result;
  const bool complete = study::nash_gap(s, *policy, no, result);
  progress.finish();
  const bool interrupted =
      ranks::max_over_ranks(complete && !interrupt_flag().load() ? kOk : kInterrupted) != kOk;
  if (interrupted) {  // keep the sizes that every rank finished
    const int done = -ranks::max_over_ranks(-static_cast<int>(result.sizes.size()));
    result.sizes.resize(static_cast<size_t>(done));
    if (done == 0) {
      if (root) std::cerr << "nash: interrupted before the first size was done; nothing was written\n";
      return kInterrupted;
    }
  }
  if (ranks::size() > 1) {
    for (study::NashSize& z : result.sizes) {
      int first = 0, count = 0;
      ranks::replication_block(z.replications, first, count);
      ranks::gather_rows(z.rows, z.replications, study::kNashRowWidth, first, count);
    }
    if (root) study::nash_statistics(result);
  }
  if (!root) return interrupted ? kInterrupted : kOk;
  io::NashTable table = table_of(result);
  table.requested.assign(sizes.begin(), sizes.end());
  io::save_nash_file(o.common.output, table, {dump_yaml(s), "mfswarm nash", warning});
  if (interrupted) {
    std::cerr << "nash: interrupted; the " << result.sizes.size() << " of " << sizes.size()
              << " sizes done are in " << o.common.output << " (complete = 0)\n";
    return kInterrupted;
  }
  if (!o.common.quiet) print_summary(result, o.common.output);
  return kOk;
}

}  // namespace

void register_nash(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<NashCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "nash", "Estimate the ε-Nash gap of the policy table at finite swarm sizes (HDF5)");
  add_common_options(*cmd, opts->common, "Nash file to write (HDF5), e.g. nash.h5");
  cmd->add_option("--policy", opts->policy,
                  "Policy file from `mfswarm solve` for this scenario; omitted: solve it first");
  cmd->add_option("--sizes", opts->sizes,
                  "Swarm sizes N, a list 10,100,1000 or a range start:stop:step")
      ->required()
      ->delimiter(',');
  cmd->add_option("--deviation", opts->deviation,
                  "Policy file the deviators fly instead of the best response (any table of the "
                  "same dims, e.g. one solved for another gamma): its gain is a lower bound of ε");
  cmd->add_option("--replications", opts->replications,
                  "Replications per size (default: sim.replications)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--uav-runs", opts->uav_runs,
                  "UAV-runs per size: ceil(K / N) replications of size N (at least 2), instead of "
                  "--replications")
      ->check(CLI::Range(0LL, 1000000000000LL));
  cmd->add_option("--deviators", opts->deviators,
                  "Deviating UAVs per replication (default: min(N, 16))")
      ->check(CLI::Range(0, 1000000));
  cmd->footer(
      "Examples:\n"
      "  mfswarm nash --config configs/paper_gust.yaml --sizes 10,100,1000 -o nash.h5\n"
      "  mfswarm nash --config configs/quick.yaml --policy policy.h5 --sizes 4,16,64 \\\n"
      "      --replications 400 -o nash.h5\n"
      "For each N: one UAV's best response over controls of its own (t, z) while the N - 1 others\n"
      "fly the table (one backward HJB sweep with the others' weight (N - 1)/N), its mean-field\n"
      "gap, and its Monte Carlo gain with common random numbers (docs/model.md section 9).\n"
      "Needs sim.control: table and wind.common_share: 0. Ctrl-C stops within a step of the\n"
      "running replications and writes the sizes done (the root attribute complete = 0), exit\n"
      "130; during the solve it stops after the running iteration and writes nothing.");
  cmd->callback([opts, &exit_code] { exit_code = run_nash(*opts); });
}

}  // namespace mfswarm::cli
