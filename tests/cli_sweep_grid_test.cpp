// `mfswarm sweep` over a grid of keys (sweep.grid, or --key and --values repeated), end to end:
// the points and their names, the index's axes, resume after a kill, --extend along one axis,
// and bad input.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli_sweep_support.hpp"

namespace mfswarm {
namespace {

using namespace test;  // the sweep helpers of cli_sweep_support.hpp

// quick.yaml with `block` below its `sweep:` line, as `dir/name`.
std::string write_grid_config(const TempDir& dir, const std::string& block,
                              const std::string& name = "grid.yaml") {
  const auto path = dir / name;
  write_file(path, read_file(quick()) + "\nsweep:\n" + block);
  return path.string();
}

// The line of `block`'s first line in a config of write_grid_config.
int first_block_line() {
  const std::string q = read_file(quick());
  return static_cast<int>(std::count(q.begin(), q.end(), '\n')) + 3;
}

const std::string kGrid =
    "  grid:\n"
    "    mfg.gamma: [1, 10]\n"
    "    channel.scenario: [umi_av, uma_av]\n";

const std::vector<std::string> kNames = {"000_default_mfg.gamma=1,channel.scenario=umi_av",
                                         "001_default_mfg.gamma=1,channel.scenario=uma_av",
                                         "002_default_mfg.gamma=10,channel.scenario=umi_av",
                                         "003_default_mfg.gamma=10,channel.scenario=uma_av"};

TEST(IntegrationSweepGrid, EveryCellIsAPointNamedByEveryKey) {
  TempDir dir;
  const std::string cfg = write_grid_config(dir, kGrid);
  const auto out = (dir / "g.h5").string();
  const auto r =
      run_mfswarm({"sweep", "--config", cfg, "--set", "sim.replications=2", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(points_in(out), kNames);
  {  // The index holds the axes as dimension scales and each cell's point.
    const h5::File f = h5::File::open_read(out);
    EXPECT_EQ(f.get_string("sweep_key"), "mfg.gamma,channel.scenario");
    EXPECT_EQ(f.open_dataset("grid/mfg.gamma").read_double(), (std::vector<double>{1, 10}));
    EXPECT_EQ(f.open_dataset("grid/channel.scenario").read_strings(),
              (std::vector<std::string>{"umi_av", "uma_av"}));
    EXPECT_EQ(f.open_dataset("grid/variant").read_strings(), std::vector<std::string>{"default"});
    const h5::Dataset index = f.open_dataset("grid/point_index");
    EXPECT_EQ(index.shape(), (std::vector<hsize_t>{1, 2, 2}));
    EXPECT_EQ(index.read_int(), (std::vector<std::int64_t>{0, 1, 2, 3}));
    EXPECT_EQ(f.open_group("points/" + kNames[1]).get_string("overrides"),
              "mfg.gamma=1\nchannel.scenario=uma_av\n");
  }
  // The same grid from the flags gives the same points, bit for bit.
  const auto flags = (dir / "flags.h5").string();
  const auto r2 = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values",
                               "1,10", "--key", "channel.scenario", "--values", "umi_av,uma_av",
                               "--set", "sim.replications=2", "-o", flags, "--quiet"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(points_in(flags), kNames);
  EXPECT_EQ(sweep_numbers(flags), sweep_numbers(out));

  const auto info = run_mfswarm({"info", out});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("grid:      mfg.gamma (2 values) x channel.scenario (2 values)"),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("4 points (4 complete)"), std::string::npos) << info.out;

  // The figures along gamma for each channel model, and the heat map over both axes.
  if (std::system("/usr/bin/python3 -c 'import numpy, h5py, matplotlib' 2>/dev/null") != 0)
    GTEST_SKIP() << "Debian's python3-numpy, python3-h5py, python3-matplotlib are not installed";
  const std::string cmd = "/usr/bin/python3 " + (source_dir() / "scripts/figures.py").string() +
                          " " + out + " " + (dir / "fig").string() + " > " +
                          (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "log");
  EXPECT_GT(read_file(dir / "fig" / "grid_heatmap.png").size(), 10000u);
  for (const char* cell : {"channel.scenario=umi_av", "channel.scenario=uma_av"})
    EXPECT_GT(read_file(dir / "fig" / cell / "fig3_collisions.png").size(), 10000u) << cell;
}

// SIGKILL part way through a grid, then the same command: the data of an uninterrupted sweep.
TEST(IntegrationSweepGrid, ResumeAfterAKillEqualsAnUninterruptedSweep) {
  TempDir dir;
  const std::string cfg = write_grid_config(dir, kGrid);
  const auto full = (dir / "full.h5").string(), cut = (dir / "cut.h5").string();
  ASSERT_NO_FATAL_FAILURE(sweep_whole_and_killed(cfg, full, cut));
  EXPECT_EQ(points_in(cut), kNames);
  EXPECT_EQ(sweep_numbers(cut), sweep_numbers(full));
}

// A value added to one axis: --extend keeps every point of the other cells, bit for bit.
TEST(IntegrationSweepGrid, ExtendingOneAxisKeepsTheOtherPoints) {
  TempDir dir;
  const std::string first = write_grid_config(
      dir, "  grid:\n    mfg.gamma: [1, 10]\n    channel.scenario: [umi_av]\n", "a.yaml");
  const std::string second = write_grid_config(dir, kGrid, "b.yaml");
  const auto out = (dir / "s.h5").string();
  ASSERT_EQ(
      run_mfswarm({"sweep", "--config", first, "--set", "sim.replications=2", "-o", out, "--quiet"})
          .exit_code,
      0);
  const auto numbers = [&](const std::string& name) { return point_run_numbers(out, name); };
  const auto g1 = numbers("000_default_mfg.gamma=1,channel.scenario=umi_av");
  const auto g10 = numbers("001_default_mfg.gamma=10,channel.scenario=umi_av");
  const auto r = run_mfswarm(
      {"sweep", "--config", second, "--set", "sim.replications=2", "-o", out, "--extend"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("kept 2 points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 already complete"), std::string::npos) << r.err;
  EXPECT_EQ(points_in(out), kNames);
  EXPECT_EQ(numbers(kNames[0]), g1);
  EXPECT_EQ(numbers(kNames[2]), g10);
}

// A match: variant over a grid: each matched point tunes itself to the point of its own cell.
TEST(IntegrationSweepGrid, MatchedVariantsMatchThePointOfTheirCell) {
  TempDir dir;
  const auto cfg = dir / "m.yaml";
  write_file(cfg, quick_gust_yaml() +
                      "\nsweep:\n  key: mfg.gamma\n  values: [1, 10]\n  grid:\n"
                      "    channel.scenario: [umi_av, uma_av]\n  variants:\n    - name: gust\n"
                      "    - name: gust_matched\n      set: {costs.w_e: 0}\n      match: gust\n"
                      "      range: 0.01:1000\n");
  const auto out = (dir / "m.h5").string();
  const auto r = run_mfswarm(
      {"sweep", "--config", cfg.string(), "--set", "sim.replications=2", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File f = h5::File::open_read(out);
  const std::string cells[] = {
      "mfg.gamma=1,channel.scenario=umi_av", "mfg.gamma=1,channel.scenario=uma_av",
      "mfg.gamma=10,channel.scenario=umi_av", "mfg.gamma=10,channel.scenario=uma_av"};
  for (int i = 0; i < 4; ++i) {
    const h5::Group m =
        f.open_group("points/00" + std::to_string(4 + i) + "_gust_matched_" + cells[i]);
    EXPECT_EQ(m.get_string("matched_to"), "00" + std::to_string(i) + "_gust_" + cells[i]);
    EXPECT_EQ(m.get_string("match_status"), "found");
    const std::string scenario = cells[i].substr(cells[i].find(",channel.scenario=") + 18);
    EXPECT_NE(m.get_string("overrides").find("channel.scenario=" + scenario), std::string::npos)
        << m.get_string("overrides");
  }
}

TEST(SweepGrid, BadInputNamesTheKeyAndTheLine) {
  const int line = first_block_line() + 1;  // the first axis
  struct Case {
    std::string block;
    int line;            // of the problem
    std::string column;  // ":5" or "" (any)
    std::string message;
  };
  const std::vector<Case> cases = {
      {"  grid:\n    mfg.gamm: [1, 10]\n", line, ":5",
       "sweep.grid.mfg.gamm: unknown key; did you mean mfg.gamma?"},
      {"  grid:\n    mfg.gamma: []\n", line, "", "sweep.grid.mfg.gamma: expected a non-empty list"},
      {"  grid:\n    mfg.gamma: [1, abc]\n", line, ":20",
       "sweep.grid.mfg.gamma: expected a number"},
      {"  grid:\n    channel.scenario: [umi_av, nope]\n", line, ":32",
       "sweep.grid.channel.scenario: expected one of umi_av, uma_av, rma_av; got 'nope'"},
      {"  grid:\n    mfg.gamma: [1]\n  variants:\n    - name: a\n      key: mfg.gamma\n"
       "      values: [2]\n",
       line + 3, "", "sweep.variants[0].key: 'mfg.gamma' is also an axis of sweep.grid"},
      {"  grid:\n    mfg.gamma: [1]\n  variants:\n    - name: a\n      set: {mfg.gamma: 2}\n",
       line + 3, "", "sweep.variants[0].set.mfg.gamma: 'mfg.gamma' is an axis of sweep.grid"},
  };
  for (const Case& c : cases) {
    TempDir dir;
    const std::string cfg = write_grid_config(dir, c.block);
    const auto out = (dir / "s.h5").string();
    const auto r = run_mfswarm({"sweep", "--config", cfg, "-o", out});
    EXPECT_EQ(r.exit_code, 2) << c.block << r.err;
    std::string where = "grid.yaml:";
    where += std::to_string(c.line);
    where += c.column;
    EXPECT_NE(r.err.find(where), std::string::npos) << c.block << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.block << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.block;
  }
  // On the command line, every --key takes its --values.
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values",
                              "1,10", "--key", "channel.scenario", "-o", "/tmp/never.h5"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("one --values after each --key"), std::string::npos) << r.err;
  // A variant that sets a grid axis would be overridden by the grid: refused, not ignored.
  const auto v = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values",
                              "1,10", "--key", "channel.scenario", "--values", "umi_av",
                              "--variant", "b:channel.scenario=uma_av", "-o", "/tmp/never.h5"});
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_NE(v.err.find("--variant b: 'channel.scenario' is an axis of sweep.grid"),
            std::string::npos)
      << v.err;
  EXPECT_FALSE(std::filesystem::exists("/tmp/never.h5"));
}

}  // namespace
}  // namespace mfswarm
