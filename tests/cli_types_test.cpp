// A typed game against the untyped one (users.types, docs/types.md): where types matter (a light
// airframe, no mean wind, two hotspots far apart) the typed table flies at less energy per bit,
// paired over the same random streams.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "support/test_support.hpp"
#include "types_fixture.hpp"

namespace mfswarm {
namespace {

using test::light_two_hotspots;

// Paired over replications (the same seed: the same users, pairing and noise), the typed table
// saves energy per bit against the untyped one; measured 0.82% (7.323e-10 against 7.383e-10
// J/bit). The test asks the paired difference to exceed 0 by more than its 95% CI.
TEST(CliTypes, TypedTableBeatsTheUntypedOneWhereTypesMatter) {
  const Scenario typed = light_two_hotspots();
  const Scenario untyped = apply_overrides(typed, {"users.types=one"});
  const PolicyTable pt = solve_mfg(typed), pu = solve_mfg(untyped);
  ASSERT_EQ(pt.report.status, SolveStatus::converged);
  ASSERT_EQ(pu.report.status, SolveStatus::converged);
  ASSERT_EQ(pt.types.size(), 2u);
  const RunResult rt = simulate(typed, &pt, {}), ru = simulate(untyped, &pu, {});
  const Summary* et = rt.find_summary("time_avg_energy_per_bit");
  const Summary* eu = ru.find_summary("time_avg_energy_per_bit");
  ASSERT_TRUE(et && eu);
  const int r = typed.sim.replications;
  double mean = 0.0, sq = 0.0;
  for (int k = 0; k < r; ++k) {
    const double d = eu->per_replication[k] - et->per_replication[k];
    mean += d / r;
    sq += d * d;
  }
  const double sd = std::sqrt(std::max(0.0, (sq - r * mean * mean) / (r - 1)));
  const double ci = 2.262 * sd / std::sqrt(static_cast<double>(r));  // t_{0.975, 9}
  EXPECT_GT(mean - ci, 0.0) << "saving " << mean << " +- " << ci << " J/bit of " << eu->mean;
  EXPECT_GT(mean / eu->mean, 0.004);  // at least half the measured 0.82%
}

// A typed table flown under another users.types is refused, naming the key; nash refuses typed
// games; a type config without hotspots names its file and line. Each exits 2 and writes nothing.
TEST(CliTypes, MismatchedTypesAndUnsupportedCommandsExitTwo) {
  test::TempDir dir;
  const std::string cfg = (test::source_dir() / "configs" / "two_hotspots_types.yaml").string();
  const std::string pol = (dir / "p.h5").string(), out = (dir / "r.h5").string();
  const std::vector<std::string> coarse = {"--set", "mfg.dx=4",       "--set",  "mfg.dt=0.4",
                                           "--set", "time.horizon=4", "--quiet"};
  std::vector<std::string> solve = {"solve", "--config", cfg, "-o", pol};
  solve.insert(solve.end(), coarse.begin(), coarse.end());
  ASSERT_EQ(run_mfswarm(solve).exit_code, 0);
  std::vector<std::string> fly = {"simulate", "--config", cfg,     "--policy",       pol,
                                  "-o",       out,        "--set", "users.types=one"};
  fly.insert(fly.end(), coarse.begin(), coarse.end());
  auto r = run_mfswarm(fly);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(test::contains(r.err, "users.types")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::vector<std::string> nash = {"nash", "--config", cfg, "--sizes", "2", "-o", out};
  nash.insert(nash.end(), coarse.begin(), coarse.end());
  r = run_mfswarm(nash);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(test::contains(r.err, "users.types")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string bad = (dir / "bad.yaml").string();
  test::write_file(bad, "geometry:\n  altitude: 50\nusers:\n  types: hotspot\n");
  r = run_mfswarm({"solve", "--config", bad, "-o", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(test::contains(r.err, "bad.yaml:4:")) << r.err;
  EXPECT_TRUE(test::contains(r.err, "users.types")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A typed table written and read back holds the same types, on the line and in the plane (where
// a type's vector field has five dimensions: type, time, x, y, component).
TEST(CliTypes, TypedPolicyRoundTripsOnTheLineAndInThePlane) {
  test::TempDir dir;
  for (const char* name : {"two_hotspots_types.yaml", "two_hotspots_plane_types.yaml"}) {
    const Scenario s =
        apply_overrides(load_scenario_file((test::source_dir() / "configs" / name).string()),
                        {"mfg.dx=20", "mfg.dt=0.5", "time.horizon=2", "mfg.coarse_grids=0"});
    PolicyTable t = solve_mfg(s);
    ASSERT_EQ(t.types.size(), 2u) << name;
    t.config_yaml = dump_yaml(s);
    const std::string path = (dir / "p.h5").string();
    io::save_policy_file(path, t, {});
    const PolicyTable back = io::load_policy_file(path);
    ASSERT_EQ(back.types.size(), 2u) << name;
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(back.types[k].name, t.types[k].name);
      EXPECT_EQ(back.types[k].users, t.types[k].users);
      EXPECT_EQ(back.types[k].mass, t.types[k].mass);
      EXPECT_EQ(back.types[k].velocity, t.types[k].velocity) << name;
      EXPECT_EQ(back.types[k].density, t.types[k].density) << name;
      EXPECT_EQ(back.types[k].value, t.types[k].value) << name;
      EXPECT_EQ(back.types[k].grad_psi, t.types[k].grad_psi) << name;
      EXPECT_EQ(back.types[k].expected_rate, t.types[k].expected_rate) << name;
    }
  }
}

}  // namespace
}  // namespace mfswarm
