// The energy-per-bit floor over the shipped scenarios (docs/model.md section 13): no simulated
// run of any configs/*.yaml (shortened: 2 s, 10 UAVs, coarse cells) goes below it, flying the
// table, or `local` control on its own instantaneous rate under the spatially consistent
// channel; and the floor, R_best and a baseline's ceiling are attributes with units in policy
// and run files, which `mfswarm info` prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;

// configs/NAME.yaml with its `sweep:` block (the last top-level key) cut off, shortened.
Scenario shortened(const std::filesystem::path& path, std::vector<std::string> more = {}) {
  std::string text = read_config_text(path.string());
  const std::size_t at = text.find("\nsweep:");
  if (at != std::string::npos) text.resize(at + 1);
  const Scenario base = load_scenario_string(text, path.string());
  std::vector<std::string> set = {
      "time.horizon=2",     "geometry.num_uavs=10", "sim.replications=4",   "sim.snapshot_every=0",
      "mfg.coarse_grids=0", "mfg.table_every=1",    "mfg.max_iterations=30"};
  if (base.geometry.dims == 2) set.push_back("mfg.dx=10");
  if (base.geometry.x_max - base.geometry.x_min > 1000.0) set.push_back("mfg.dx=10");
  set.insert(set.end(), more.begin(), more.end());
  return apply_overrides(base, set);
}

std::vector<std::filesystem::path> shipped_configs() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(test::source_dir() / "configs"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(EnergyFloor, NoShippedScenarioGoesBelowIt) {
  const std::vector<std::filesystem::path> files = shipped_configs();
  ASSERT_GE(files.size(), 10u);
  for (const auto& file : files) {
    for (const std::vector<std::string>& how :
         {std::vector<std::string>{},
          {"sim.control=local", "sim.local_rate=instantaneous", "channel.consistency=spatial"}}) {
      const Scenario s = shortened(file, how);
      const PolicyTable policy = solve_mfg(s, {});
      ASSERT_NE(policy.report.status, SolveStatus::diverged) << file;
      EXPECT_EQ(policy.energy_floor, energy_floor(s).energy_floor) << file;
      const RunResult run = simulate(s, &policy, {});
      const Summary* e = run.find_summary("time_avg_energy_per_bit");
      ASSERT_NE(e, nullptr);
      ASSERT_EQ(e->defined, s.sim.replications) << file;
      EXPECT_GE(e->mean + e->ci95, run.floor.energy_floor)
          << file.filename() << (how.empty() ? " (table)" : " (local, spatial)") << ": " << e->mean
          << " +- " << e->ci95 << " against the floor " << run.floor.energy_floor;
    }
  }
}

TEST(EnergyFloor, AttributesWithUnitsAndInfo) {
  test::TempDir dir;
  Scenario s = shortened(test::source_dir() / "configs" / "quick.yaml", {"costs.w_e=0"});
  const PolicyTable policy = solve_mfg(s, {});
  const RunResult run = simulate(s, &policy, {});
  const std::string pol = (dir / "policy.h5").string(), out = (dir / "run.h5").string();
  PolicyTable stored = policy;
  stored.config_yaml = dump_yaml(s);
  io::save_policy_file(pol, stored, {});
  io::save_run_file(out, run, {dump_yaml(s), "test"}, nullptr, {});

  const EnergyFloor f = energy_floor(s);
  const Summary* e = run.find_summary("time_avg_energy_per_bit");
  const SavingCeiling c = saving_ceiling(f.energy_floor, e->mean, e->ci95);
  for (const std::string& path : {pol, out}) {
    const h5::File h = h5::File::open_read(path);
    EXPECT_EQ(h.get_double("energy_floor"), f.energy_floor) << path;
    EXPECT_EQ(h.get_string("energy_floor_units"), "J/bit") << path;
    EXPECT_EQ(h.get_double("rate_best"), f.rate_best) << path;
    EXPECT_EQ(h.get_string("rate_best_units"), "bit/s") << path;
  }
  const h5::File h = h5::File::open_read(out);
  EXPECT_DOUBLE_EQ(h.get_double("saving_ceiling"), c.value);
  EXPECT_EQ(h.get_string("saving_ceiling_units"), "1");
  EXPECT_DOUBLE_EQ(h.get_double("saving_ceiling_ci95"), c.ci95);
  EXPECT_EQ(h.get_string("saving_ceiling_ci95_units"), "1");
  EXPECT_GT(c.value, 0.0);
  EXPECT_LT(c.value, 0.2);
  // Read back.
  const RunResult back = io::load_run_file(out);
  EXPECT_EQ(back.floor.energy_floor, f.energy_floor);
  EXPECT_TRUE(back.baseline);
  EXPECT_EQ(io::load_policy_file(pol).rate_best, f.rate_best);

  const test::CommandResult ri = test::run_mfswarm({"info", out});
  ASSERT_EQ(ri.exit_code, 0) << ri.err;
  EXPECT_TRUE(contains(ri.out, "floor:     energy per bit >= ")) << ri.out;
  EXPECT_TRUE(contains(ri.out, "ceiling:   no policy saves more than ")) << ri.out;
  const test::CommandResult pi = test::run_mfswarm({"info", pol});
  ASSERT_EQ(pi.exit_code, 0) << pi.err;
  EXPECT_TRUE(contains(pi.out, "floor:     energy per bit >= ")) << pi.out;
  EXPECT_FALSE(contains(pi.out, "ceiling:")) << pi.out;
}

}  // namespace mfswarm
