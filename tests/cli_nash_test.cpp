// `mfswarm nash` end to end: the file (kind "nash") holds one value per size with units, the
// per-replication rows, and the fits; a deviator flying the table itself gains exactly nothing;
// `info` reads it; bad input exits 2, names the flag or key, and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mfswarm/io/h5.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::run_mfswarm;
using test::TempDir;

// configs/quick.yaml under the `collision` coupling, on 1 m cells: a gap the agents resolve.
std::vector<std::string> nash_args(const std::string& out, std::vector<std::string> more = {}) {
  std::vector<std::string> a = {
      "nash",       "--config",    test::quick(), "--set",    "costs.congestion=collision",
      "--set",      "costs.w_c=3", "--set",       "mfg.dx=1", "--set",
      "mfg.dt=0.1", "-o",          out,           "--quiet"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

TEST(CliNash, WritesTheGapPerSizeWithUnits) {
  TempDir dir;
  const std::string out = (dir / "nash.h5").string();
  const auto r = run_mfswarm(nash_args(out, {"--sizes", "2,8,32", "--uav-runs", "4000"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.get_string("kind"), "nash");
  EXPECT_EQ(f.open_dataset("size").read_int(), (std::vector<std::int64_t>{2, 8, 32}));
  EXPECT_EQ(f.open_dataset("replications").read_int(), (std::vector<std::int64_t>{2000, 500, 125}));
  const std::vector<double> gap = f.open_dataset("gap_mf").read_double();
  EXPECT_GT(gap[0], gap[1]);
  EXPECT_GT(gap[1], gap[2]);
  EXPECT_GT(gap[2], 0.0);
  EXPECT_EQ(f.open_dataset("gap_mf").get_string("units"), "cost*s");
  EXPECT_EQ(f.open_dataset("rows").shape(), (std::vector<hsize_t>{3, 2000, 3}));
  EXPECT_NEAR(f.get_double("fit_mf_slope"), -2.0, 0.3);
  EXPECT_GT(f.get_double("fit_mf_points"), 2.0);
  const auto info = run_mfswarm({"info", out});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_TRUE(test::contains(info.out, "nash:")) << info.out;
  EXPECT_TRUE(test::contains(info.out, "N = 32")) << info.out;
  const auto x = test::run_program(
      "/usr/bin/python3", {(test::source_dir() / "scripts/check_xarray.py").string(), out});
  EXPECT_EQ(x.exit_code, 0) << x.out << x.err;
}

TEST(CliNash, OnThePaperGustLineTheGapFallsWithNAndItsSlopeHasACi) {
  // configs/paper_gust.yaml as it stands (the paper's line, 0.5 m cells, 40 s), three sizes: the
  // mean-field gap falls at every step, and the fit reports a slope near -2 with a CI.
  TempDir dir;
  const std::string out = (dir / "nash.h5").string();
  const auto r = run_mfswarm(
      {"nash", "--config", (test::source_dir() / "configs/paper_gust.yaml").string(), "--sizes",
       "10,100,1000", "--replications", "4", "--deviators", "2", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File f = h5::File::open_read(out);
  const std::vector<double> gap = f.open_dataset("gap_mf").read_double();
  ASSERT_EQ(gap.size(), 3u);
  EXPECT_GT(gap[0], gap[1]);
  EXPECT_GT(gap[1], gap[2]);
  EXPECT_GT(gap[2], 10.0 * std::abs(f.get_double("gap_floor_mf")));
  EXPECT_EQ(f.get_double("fit_mf_points"), 3.0);
  EXPECT_NEAR(f.get_double("fit_mf_slope"), -1.9, 0.2);
  EXPECT_GT(f.get_double("fit_mf_slope_ci95"), 0.0);
  EXPECT_LT(f.get_double("fit_mf_slope_ci95"), 0.5);
}

TEST(CliNash, TheTableAsItsOwnDeviationGainsNothing) {
  TempDir dir;
  const std::string policy = (dir / "policy.h5").string(), out = (dir / "nash.h5").string();
  std::vector<std::string> solve = nash_args(policy);
  solve[0] = "solve";
  ASSERT_EQ(run_mfswarm(solve).exit_code, 0);
  const auto r = run_mfswarm(nash_args(
      out, {"--policy", policy, "--deviation", policy, "--sizes", "4", "--replications", "5"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.open_dataset("gain").read_double().at(0), 0.0);
  EXPECT_GT(f.open_dataset("gap_mf").read_double().at(0), 0.0);  // the best response still wins
}

TEST(CliNash, BadInputExitsTwoAndWritesNothing) {
  TempDir dir;
  const std::string out = (dir / "nash.h5").string();
  const std::string policy = (dir / "policy.h5").string();
  ASSERT_EQ(run_mfswarm({"solve", "--config", test::quick(), "-o", policy, "--quiet"}).exit_code,
            0);
  struct Case {
    std::vector<std::string> args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"--sizes", "1,10"}, "--sizes"},
      {{"--sizes", "ten"}, "--sizes"},
      {{"--sizes", "2.5"}, "--sizes"},
      {{}, "--sizes"},
      {{"--sizes", "4", "--replications", "1"}, "--replications"},
      {{"--sizes", "4", "--replications", "4", "--uav-runs", "100"}, "--uav-runs"},
      {{"--sizes", "4", "--set", "sim.control=local"}, "sim.control"},
      {{"--sizes", "4", "--set", "wind.common_share=0.5"}, "wind.common_share"},
      {{"--sizes", "4", "--policy", policy}, "costs.congestion"},  // solved for the literal model
      {{"--sizes", "4", "--policy", (dir / "missing.h5").string()}, "missing.h5"},
  };
  for (const Case& c : cases) {
    const auto r = run_mfswarm(nash_args(out, c.args));
    EXPECT_EQ(r.exit_code, 2) << c.names << ": " << r.err;
    EXPECT_TRUE(test::contains(r.err, c.names)) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.names;
  }
}

}  // namespace mfswarm
