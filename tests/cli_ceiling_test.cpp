// `mfswarm ceiling` end to end: the drift baseline's energy per bit from the channel alone equals
// the simulated w_e = 0 baseline of the literal model within its CI; the map's file (cells/,
// grid/) opens in xarray with units; bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mfswarm/io/h5.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::run_mfswarm;
using test::TempDir;

// UMa-AV at 25 m, 20 MHz per UAV, the swarm 1 m wide and spread by a strong OU gust (to about
// 3 m in 10 s) while the mean wind carries it 30 m towards the users: both the drift and the
// spread change R-bar by percent.
const std::vector<std::string> kScenario = {"--set", "channel.scenario=uma_av",
                                            "--set", "geometry.altitude=25",
                                            "--set", "channel.bandwidth_mode=per_uav",
                                            "--set", "channel.bandwidth_per_uav_hz=2e7",
                                            "--set", "initial.std=1",
                                            "--set", "wind.model=ou",
                                            "--set", "wind.theta=2",
                                            "--set", "wind.sigma_u=2",
                                            "--set", "time.horizon=10",
                                            "--set", "geometry.num_uavs=1000",
                                            "--set", "sim.replications=8"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

}  // namespace

TEST(CliCeiling, DriftEnergyEqualsTheSimulatedBaseline) {
  TempDir dir;
  const std::string map = (dir / "map.h5").string(), run = (dir / "run.h5").string();
  auto r = run_mfswarm(with({"ceiling", "-o", map, "--quiet"}, kScenario));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mfswarm(with({"run", "--set", "costs.w_e=0", "-o", run, "--quiet"}, kScenario));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File m = h5::File::open_read(map);
  EXPECT_EQ(m.get_string("kind"), "ceiling");
  const double e_drift = m.open_dataset("cells/energy_drift").read_double().at(0);
  const double ceiling = m.open_dataset("cells/saving_ceiling").read_double().at(0);
  const double start = m.open_dataset("cells/rate_start").read_double().at(0);
  const double drift = m.open_dataset("cells/rate_drift").read_double().at(0);
  EXPECT_GT(std::abs(drift / start - 1.0), 0.01);  // the drift matters here
  const h5::File f = h5::File::open_read(run);
  const h5::Dataset e = f.open_dataset("summaries/time_avg_energy_per_bit");
  const double mean = e.get_double("mean"), ci = e.get_double("ci95");
  // Beside the CI, the Jensen gap of N / sum R over 1000 UAVs: CV^2 / N < 1e-4 here.
  EXPECT_NEAR(mean, e_drift, ci + 1e-4 * e_drift) << "CI " << ci;
  EXPECT_LT(ci, 2e-3 * mean);  // a CI tight enough for the comparison to mean something
  EXPECT_NEAR(f.get_double("saving_ceiling"), ceiling,
              f.get_double("saving_ceiling_ci95") + 1e-4 * (1.0 - ceiling));
}

TEST(CliCeiling, LineCellsGetTheMovementAwareCeilingAndPlaneMapsDoNot) {
  // kScenario's line at a_m = 1 and 0.01 kg: E_floor <= E_move <= the drift's whole-horizon
  // ratio, so 0 <= move_ceiling <= saving_ceiling, and a lighter airframe moves for less.
  TempDir dir;
  const std::string map = (dir / "map.h5").string(), plane = (dir / "plane.h5").string();
  auto r = run_mfswarm(
      with({"ceiling", "-o", map, "--key", "costs.a_m", "--values", "1,0.01"}, kScenario));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("the largest movement-aware ceiling is"), std::string::npos) << r.out;
  const h5::File m = h5::File::open_read(map);
  const auto move = m.open_dataset("cells/move_ceiling").read_double();
  const auto drift = m.open_dataset("cells/saving_ceiling").read_double();
  const auto floor = m.open_dataset("cells/energy_floor").read_double();
  const auto e_move = m.open_dataset("cells/energy_floor_move").read_double();
  EXPECT_EQ(m.open_dataset("cells/energy_floor_move").get_string("units"), "J/bit");
  ASSERT_EQ(move.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(move[i], -5e-6) << i;
    EXPECT_LE(move[i], drift[i]) << i;
    EXPECT_GE(e_move[i], floor[i]) << i;
  }
  EXPECT_GT(move[1], move[0]);
  const auto info = run_mfswarm({"info", map});
  EXPECT_NE(info.out.find("the largest movement-aware ceiling is"), std::string::npos) << info.out;
  r = run_mfswarm({"ceiling", "--config", test::quick(), "--set", "geometry.dims=2", "--set",
                   "mfg.dx=2", "-o", plane, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(h5::File::open_read(plane).has_dataset("cells/move_ceiling"));
}

TEST(CliCeiling, TheMapHasItsCellsAndGridAndOpensInXarray) {
  TempDir dir;
  const auto cfg = dir / "map.yaml";
  test::write_file(
      cfg,
      "channel:\n  bandwidth_mode: per_uav\nsweep:\n  grid:\n"
      "    channel.scenario: [umi_av, rma_av]\n    geometry.altitude: [12, 100]\n"
      "  variants:\n    - name: disc\n    - name: wide\n      set: {users.extent: 300}\n");
  const std::string out = (dir / "map.h5").string();
  const auto r = run_mfswarm({"ceiling", "--config", cfg.string(), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("8 cells, 2 without a ceiling"), std::string::npos) << r.out;
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.get_int("num_cells"), 8);
  const std::vector<std::string> problems = f.open_dataset("cells/problem").read_strings();
  EXPECT_NE(problems[0].find("UMi-AV"), std::string::npos);
  EXPECT_EQ(problems[2], "");
  EXPECT_TRUE(std::isnan(f.open_dataset("cells/saving_ceiling").read_double()[0]));
  EXPECT_EQ(f.open_dataset("cells/geometry.altitude").read_double(),
            (std::vector<double>{12, 100, 12, 100, 12, 100, 12, 100}));
  EXPECT_EQ(f.open_dataset("cells/overrides").read_strings()[7],
            "users.extent=300\nchannel.scenario=rma_av\ngeometry.altitude=100\n");
  EXPECT_EQ(f.open_dataset("grid/point_index").shape(), (std::vector<hsize_t>{2, 2, 2}));
  const double wide = f.open_dataset("cells/saving_ceiling").read_double()[7];
  const double disc = f.open_dataset("cells/saving_ceiling").read_double()[3];
  EXPECT_GT(wide, disc);  // spread users: the swarm is farther from the typical user
  const auto info = run_mfswarm({"info", out});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("8 cells of channel.scenario,geometry.altitude, 6 with a ceiling"),
            std::string::npos)
      << info.out;
  const auto x = test::run_program(
      "/usr/bin/python3", {(test::source_dir() / "scripts/check_xarray.py").string(), out});
  EXPECT_EQ(x.exit_code, 0) << x.out << x.err;
}

TEST(CliCeiling, BadInputExitsTwoAndWritesNothing) {
  TempDir dir;
  const std::string out = (dir / "map.h5").string();
  struct Case {
    std::vector<std::string> args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"--key", "mfg.gama", "--values", "1,10"}, "mfg.gama"},
      {{"--key", "channel.scenario", "--values", "umi_av,umi"}, "channel.scenario"},
      {{"--key", "geometry.altitude", "--values", "-5,50"}, "geometry.altitude"},
      {{"--key", "mfg.gamma", "--values", ""}, "--values"},
      {{"--set", "channel.bandwidth_per_uav_hz=abc"}, "channel.bandwidth_per_uav_hz"},
  };
  for (const Case& c : cases) {
    const auto r = run_mfswarm(with({"ceiling", "-o", out}, c.args));
    EXPECT_EQ(r.exit_code, 2) << c.names << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.names;
  }
  const auto r = run_mfswarm({"ceiling", "-o", (dir / "no/such/folder/map.h5").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
}

}  // namespace mfswarm
