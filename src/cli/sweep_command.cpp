// mfswarm sweep: one config key over a list of values, crossed with named variants; every point is
// solved and simulated, and lands in its own group points/<name> of one HDF5 file. Each group is
// added atomically and marked complete last, so an interrupted sweep (Ctrl-C, a kill, a full disk)
// leaves a valid file, and re-running the same command skips the finished points.
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>

#include "cli/common.hpp"
#include "cli/interrupt.hpp"
#include "cli/pipeline.hpp"
#include "cli/sweep_point.hpp"
#include "cli/sweep_spec.hpp"
#include "cli/value_list.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::cli {
namespace {

struct SweepOptions {
  CommonOptions common;
  std::string key;
  std::string values;
  std::vector<std::string> variants;
  int jobs = 0;
};

std::string join_overrides(const std::vector<std::string>& overrides) {
  std::string s;
  for (const std::string& o : overrides) s += o + "\n";
  return s;
}

// The base scenario and the sweep, from --config (with or without a sweep: block) and the flags.
void load_sweep(const SweepOptions& o, Scenario& base, SweepSpec& spec) {
  const std::vector<std::string> sets = scenario_overrides(o.common);
  std::string block;
  if (o.common.config.empty()) {
    base = apply_overrides(paper_defaults(), sets);
  } else {
    std::string scenario_yaml;
    split_sweep_block(read_config_text(o.common.config), scenario_yaml, block);
    base = load_scenario_string(scenario_yaml, o.common.config, sets);
  }
  if (!block.empty()) spec = parse_sweep_block(block, o.common.config);
  if (!o.key.empty()) spec.key = o.key;
  if (!o.values.empty()) spec.values = expand_values("--values", {o.values});
  if (!o.variants.empty()) {
    spec.variants.clear();
    for (const std::string& v : o.variants) spec.variants.push_back(parse_variant_flag(v));
  }
  if (spec.key.empty())
    throw InputError("--key",
                     "no sweep key: give --key (e.g. --key mfg.gamma --values 0.1,1,10) "
                     "or a sweep: block in the config");
  if (spec.variants.empty()) spec.variants.push_back({"default", {}, {}, {}});
  for (const SweepVariant& v : spec.variants)
    if (v.match.empty() && v.values.empty() && spec.values.empty())
      throw InputError("--values", "no values for variant '" + v.name + "'");
}

// A sweep file written by another base config or sweep cannot be resumed into.
void check_resumable(const std::string& path, const std::string& config, const std::string& sweep) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return;
  h5::File f = h5::File::open_read(path);
  if (io::read_kind(f) != "sweep")
    throw InputError("-o", "'" + path + "' exists and is not a sweep file; choose another path");
  if (f.get_string("config") != config || f.get_string("sweep") != sweep)
    throw InputError("-o", "'" + path +
                               "' holds a sweep with another base config or sweep "
                               "definition; choose another path or remove it to start over");
}

void write_point(const h5::Group& g, const SweepPoint& p, const PolicyTable& policy,
                 const RunResult& run, const io::StorageOptions& store) {
  g.set_string("variant", p.variant);
  g.set_string("model", p.model);
  g.set_int("baseline", p.baseline ? 1 : 0);
  g.set_string("key", p.key);
  g.set_string("value_text", p.value);
  // The swept value as a number for plotting; NaN for a non-numeric key such as an enum name.
  double value = std::numeric_limits<double>::quiet_NaN();
  try {
    value = parse_number("--values", p.value);
  } catch (const InputError&) {
  }
  g.set_double("value", value);
  g.set_string("overrides", join_overrides(p.overrides));
  g.set_string("config", dump_yaml(p.scenario));
  io::write_policy(g.create_group("policy"), policy, store.compression);
  io::write_run(g.create_group("run"), run, store);
}

int run_sweep(const SweepOptions& o) {
  Scenario base;
  SweepSpec spec;
  load_sweep(o, base, spec);
  const std::vector<SweepPoint> points = expand(spec, base);
  const std::string& out = o.common.output;
  check_writable(out, "-o");
  const std::string base_yaml = dump_yaml(base), sweep_yaml = spec.yaml();
  check_resumable(out, base_yaml, sweep_yaml);

  std::vector<char> done(points.size(), 0);
  int skipped = 0;
  for (const std::string& name : io::list_complete_groups(out, "points"))
    for (size_t i = 0; i < points.size(); ++i)
      if (points[i].name == name) done[i] = 1, ++skipped;

  const bool verbose = !o.common.quiet;
  const bool progress = show_progress(o.common);
  const int threads = thread_count(o.common);
  const int remaining = static_cast<int>(points.size()) - skipped;
  // Points run in parallel; each point's Monte Carlo gets the cores its job leaves free.
  const int jobs = std::max(1, std::min(o.jobs > 0 ? o.jobs : threads, remaining));
  const int sim_threads = std::max(1, threads / jobs);
  if (verbose)
    std::cerr << "sweep: " << points.size() << " points (" << skipped << " already complete), "
              << jobs << " at a time -> " << out << "\n";

  const SigintGuard guard;
  std::atomic<bool>& g_interrupted = interrupt_flag();

  std::mutex write_mutex;  // one writer at a time: each point is an atomic copy-and-rename
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0};
  std::exception_ptr failure;
  const io::StorageOptions store{base.output.compression, base.output.per_replication};
  const io::Provenance prov{base_yaml, "mfswarm sweep"};
  auto worker = [&] {
    for (size_t i = next++; i < points.size(); i = next++) {
      if (done[i] || g_interrupted.load()) continue;
      {
        std::lock_guard<std::mutex> lock(write_mutex);
        if (failure) return;
      }
      try {
        const SweepPoint& p = points[i];
        PointResult res;
        const bool complete = evaluate_point(
            p, sim_threads, &g_interrupted,
            [&](const std::string& w) {
              std::lock_guard<std::mutex> lock(write_mutex);
              std::cerr << "warning: " << p.name << ": " << w << "\n";
            },
            res);
        if (!complete) return;  // an interrupted point is incomplete: not written
        const PolicyTable& policy = res.policy;
        const RunResult& run = res.run;
        std::lock_guard<std::mutex> lock(write_mutex);
        io::append_group_atomically(
            out, "points/" + p.name,
            [&](h5::Group& g) {
              write_point(g, res.point, policy, run, store);
              write_match(g, res);
            },
            [&](h5::File& f) {
              io::write_provenance(f, "sweep", prov);
              f.set_string("sweep", sweep_yaml);
              f.set_string("sweep_key", spec.key);
            });
        const int n = ++finished;
        if (progress || verbose)
          std::cerr << "[" << n + skipped << "/" << points.size() << "] " << p.name << ": "
                    << describe_solve(policy) << "; run " << run.seconds << " s\n";
      } catch (...) {
        std::lock_guard<std::mutex> lock(write_mutex);
        if (!failure) failure = std::current_exception();
        g_interrupted.store(true);  // stop the other jobs
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  if (failure) std::rethrow_exception(failure);
  if (g_interrupted.load()) {
    std::cerr << "sweep: interrupted; " << finished + skipped << " of " << points.size()
              << " points are complete in " << out << "; run the same command to resume\n";
    return kInterrupted;
  }
  if (verbose) std::cerr << "sweep: all " << points.size() << " points complete in " << out << "\n";
  return kOk;
}

}  // namespace

void register_sweep(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "Solve and simulate every point of a parameter sweep");
  add_common_options(*cmd, opts->common, "Sweep file (HDF5, one group per point)");
  cmd->add_option("--key", opts->key, "Config key to sweep, e.g. mfg.gamma");
  cmd->add_option("--values", opts->values, "Values: a list 0.1,1,10 or a range start:stop:step");
  cmd->add_option("--variant", opts->variants,
                  "Variant NAME[:key=value,...] crossed with the values (repeatable), "
                  "e.g. baseline:costs.w_e=0");
  cmd->add_option("--jobs", opts->jobs, "Points run at the same time; 0 = one per thread")
      ->check(CLI::Range(0, 256));
  cmd->footer(
      "Examples:\n"
      "  mfswarm sweep --config configs/paper.yaml --key mfg.gamma --values 0.1,1,10 \\\n"
      "      --variant mf --variant baseline:costs.w_e=0 -o gamma.h5\n"
      "  mfswarm sweep --config configs/study_paper.yaml -o out/paper/study.h5\n"
      "Re-running the same command resumes: complete points are kept. Ctrl-C stops cleanly.");
  cmd->callback([opts, &exit_code] { exit_code = run_sweep(*opts); });
}

}  // namespace mfswarm::cli
