// `mfswarm nash` end to end: the file (kind "nash") holds one value per size with units, the
// per-replication rows, and the fits; a deviator flying the table itself gains exactly nothing;
// `info` reads it; bad input exits 2, names the flag or key, and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli_interrupt.hpp"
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

TEST(CliNash, CtrlCStopsWithinSecondsAndKeepsTheSizesDone) {
  // Sizes 4 and 16 take milliseconds; a replication of 10^6 UAVs takes tens of seconds, so the
  // SIGINT after 4 s lands inside it. Nash stops within a step, writes the two sizes done with
  // complete = 0, and exits 130; their numbers are those of an uninterrupted run of them (each
  // size draws its own streams).
  TempDir dir;
  const std::string out = (dir / "nash.h5").string(), whole = (dir / "whole.h5").string();
  const std::vector<std::string> common = {"nash", "--config",  test::quick(), "--replications",
                                           "2",    "--threads", "1",           "--quiet"};
  std::vector<std::string> cut = common, two = common;
  cut.insert(cut.end(), {"--sizes", "4,16,1000000", "-o", out});
  two.insert(two.end(), {"--sizes", "4,16", "-o", whole});
  const test::Interrupted r = test::interrupt_after(cut, 4000);
  ASSERT_LT(r.seconds, 5.0) << "nash did not stop within 5 s of SIGINT";
  ASSERT_TRUE(WIFEXITED(r.status)) << "ended by signal " << WTERMSIG(r.status);
  EXPECT_EQ(WEXITSTATUS(r.status), 130);
  ASSERT_TRUE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".lock"));
  ASSERT_EQ(run_mfswarm(two).exit_code, 0);
  const h5::File f = h5::File::open_read(out), g = h5::File::open_read(whole);
  EXPECT_EQ(f.open_dataset("size").read_int(), (std::vector<std::int64_t>{4, 16}));
  EXPECT_EQ(f.get_int("complete"), 0);
  EXPECT_EQ(f.get_string("sizes_requested"), "4,16,1000000");
  EXPECT_EQ(g.get_int("complete"), 1);
  for (const char* d : {"rows", "gap_mf", "gain", "cost_conform"})
    EXPECT_EQ(f.open_dataset(d).read_double(), g.open_dataset(d).read_double()) << d;
  // Any HDF5 client reads it.
  const auto py = test::run_program("/usr/bin/python3",
                                    {"-c",
                                     "import h5py, sys; f = h5py.File(sys.argv[1], 'r'); "
                                     "assert list(f['size'][()]) == [4, 16], f['size'][()]; "
                                     "assert f.attrs['complete'] == 0; print(f['gap_mf'][()])",
                                     out});
  EXPECT_EQ(py.exit_code, 0) << py.out << py.err;
  const auto info = run_mfswarm({"info", out});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_TRUE(test::contains(info.out, "interrupted: the sizes requested were 4,16,1000000"))
      << info.out;
}

}  // namespace mfswarm
