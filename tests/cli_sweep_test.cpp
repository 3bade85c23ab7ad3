// `mfswarm run`, `mfswarm sweep` (resume after an interruption), `mfswarm info`, and the figures
// script on a quick sweep — all end to end through the executable.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "cli_sweep_support.hpp"

namespace mfswarm {
namespace {

using test::files_in_points_folder;
using test::point_run_numbers;
using test::points_in;
using test::quick;
using test::read_file;
using test::run_mfswarm;
using test::start_sweep_and_wait_for_a_point;
using test::sweep_numbers;
using test::sweep_whole_and_killed;
using test::TempDir;
using test::write_file;
using test::write_sweep_config;

TEST(IntegrationRun, SolvesSimulatesAndEmbedsThePolicy) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  const auto r = run_mfswarm(
      {"run", "--config", quick(), "--set", "sim.replications=4", "-o", out, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("converged"), std::string::npos) << r.out;
  h5::File f = h5::File::open_read(out);
  EXPECT_TRUE(f.has_group("policy"));
  EXPECT_TRUE(f.has_group("series"));
  // The embedded policy is reusable by `simulate`.
  const auto again = run_mfswarm({"simulate", "--config", quick(), "--set", "sim.replications=2",
                                  "--policy", out, "-o", (dir / "again.h5").string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;

  const auto info = run_mfswarm({"info", out});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("run"), std::string::npos) << info.out;
}

TEST(IntegrationRun, KeepPolicyWritesTwoFiles) {
  TempDir dir;
  const auto r =
      run_mfswarm({"run", "--config", quick(), "--set", "sim.replications=2", "--keep-policy",
                   (dir / "p.h5").string(), "-o", (dir / "r.h5").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "p.h5"));
  EXPECT_FALSE(h5::File::open_read((dir / "r.h5").string()).has_group("policy"));
}

// A one-point sweep on quick.yaml (gamma = 1, 2 replications) into `out`; its exit code.
int run_one_point_sweep(const std::string& out) {
  return run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values", "1", "--set",
                      "sim.replications=2", "-o", out, "--quiet"})
      .exit_code;
}

TEST(IntegrationSweep, RunsEveryPointAndResumesWithoutRedoingThem) {
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto out = (dir / "s.h5").string();
  const auto r = run_mfswarm({"sweep", "--config", cfg, "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto names = points_in(out);
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "000_mf_mfg.gamma=1");
  EXPECT_EQ(names[3], "003_baseline_mfg.gamma=10");

  const auto point = io::point_path(out, names[0]);
  const auto before = std::filesystem::last_write_time(point);
  const auto again = run_mfswarm({"sweep", "--config", cfg, "-o", out});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 already complete"), std::string::npos) << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(point), before);  // no point was redone

  const auto info = run_mfswarm({"info", out});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("003_baseline_mfg.gamma=10"), std::string::npos) << info.out;
}

TEST(IntegrationSweep, FlagsDefineTheSweepAndTheThreadCountDoesNotChangeTheData) {
  TempDir dir;
  const auto one = (dir / "one.h5").string(), two = (dir / "two.h5").string();
  const std::vector<std::string> args{"sweep", "--config",  quick(),
                                      "--key", "mfg.gamma", "--values",
                                      "1,10",  "--set",     "sim.replications=3"};
  auto a = args, b = args;
  a.insert(a.end(), {"--threads", "1", "-o", one});
  b.insert(b.end(), {"--threads", "2", "-o", two});
  ASSERT_EQ(run_mfswarm(a).exit_code, 0);
  ASSERT_EQ(run_mfswarm(b).exit_code, 0);
  EXPECT_EQ(sweep_numbers(one), sweep_numbers(two));
}

// Kill the sweep (SIGKILL, the harshest interruption) while it works on a later point; the file
// keeps the finished points, and resuming gives the same data as an uninterrupted sweep.
TEST(IntegrationSweep, ResumeAfterAKillEqualsAnUninterruptedSweep) {
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto full = (dir / "full.h5").string(), cut = (dir / "cut.h5").string();
  ASSERT_NO_FATAL_FAILURE(sweep_whole_and_killed(cfg, full, cut));
  EXPECT_EQ(points_in(cut).size(), 4u);
  EXPECT_EQ(sweep_numbers(cut), sweep_numbers(full));
}

TEST(IntegrationSweep, SigintStopsCleanlyAndTheNextRunResumes) {
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto out = (dir / "s.h5").string();
  const pid_t pid = start_sweep_and_wait_for_a_point(cfg, out);
  ASSERT_GT(pid, 0);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  EXPECT_TRUE(code == 130 || code == 0) << code;  // 0 when it had already finished
  const auto resumed = run_mfswarm({"sweep", "--config", cfg, "-o", out});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(points_in(out).size(), 4u);
}

TEST(IntegrationSweep, AnotherSweepIntoTheSameFileIsRefused) {
  TempDir dir;
  const auto out = (dir / "s.h5").string();
  ASSERT_EQ(run_one_point_sweep(out), 0);
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values", "2",
                              "--set", "sim.replications=2", "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another base config or sweep"), std::string::npos) << r.err;
}

TEST(IntegrationSweep, AnEnumKeyCanBeSwept) {
  TempDir dir;
  const auto out = (dir / "s.h5").string();
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "costs.congestion", "--values",
                              "none,gust", "--set", "sim.replications=2", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto names = points_in(out);
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[1], "001_default_costs.congestion=gust");
  h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.open_group("points/" + names[1]).get_string("value_text"), "gust");
}

// By default a point keeps only its policy's density overview, which cannot steer a simulation;
// --keep-policies keeps the full table, which can.
TEST(IntegrationSweep, KeepPoliciesStoresTheFullTable) {
  TempDir dir;
  const std::vector<std::string> args{
      "sweep", "--config",           quick(),  "--key", "mfg.gamma", "--values", "10",
      "--set", "sim.replications=2", "--quiet"};
  auto lean = args, full = args;
  lean.insert(lean.end(), {"-o", (dir / "lean.h5").string()});
  full.insert(full.end(), {"--keep-policies", "-o", (dir / "full.h5").string()});
  ASSERT_EQ(run_mfswarm(lean).exit_code, 0);
  ASSERT_EQ(run_mfswarm(full).exit_code, 0);
  const std::string name = "000_default_mfg.gamma=10";
  const std::string lean_point = io::point_path((dir / "lean.h5").string(), name);
  const std::string full_point = io::point_path((dir / "full.h5").string(), name);
  {
    const h5::File f = h5::File::open_read(lean_point);
    EXPECT_FALSE(f.has_dataset("policy/velocity"));
    EXPECT_EQ(f.open_group("policy").get_int("overview"), 1);
    EXPECT_EQ(f.open_dataset("policy/density").shape().at(0), 201u);  // the 201 levels, stride 1
  }
  EXPECT_TRUE(h5::File::open_read(full_point).has_dataset("policy/velocity"));
  EXPECT_LT(std::filesystem::file_size(lean_point), std::filesystem::file_size(full_point));

  const auto refused = run_mfswarm({"simulate", "--config", quick(), "--set", "mfg.gamma=10",
                                    "--policy", lean_point, "-o", (dir / "r.h5").string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--keep-policies"), std::string::npos) << refused.err;
  const auto info = run_mfswarm({"info", lean_point});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("density overview only"), std::string::npos) << info.out;
}

// Under a 2 GB address space the point with 10^6 replications (16 GB of series) is not run; the
// other runs, and the index names the one not run.
TEST(Sweep, PointsThatDoNotFitInMemoryAreSkippedAndRecorded) {
  TempDir dir;
  auto sweep = [](const std::string& values, const std::string& out) {
    return test::run_program(
        "/bin/bash",
        {"-c", "ulimit -v 2000000; exec " + test::mfswarm_binary() + " sweep --config " + quick() +
                   " --key sim.replications --jobs 1 --values " + values + " -o " + out});
  };
  const auto out = (dir / "s.h5").string();
  const test::CommandResult r = sweep("2,1000000", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(points_in(out), (std::vector<std::string>{"000_default_sim.replications=2"}));
  EXPECT_NE(r.err.find("not run for memory: 001_default_sim.replications=1000000: the estimated "
                       "peak is"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("sim.replications"), std::string::npos) << r.err;
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.open_dataset("not_run_memory").read_strings(),
            (std::vector<std::string>{"001_default_sim.replications=1000000"}));
  EXPECT_FALSE(f.has("points/001_default_sim.replications=1000000"));
  // The index, not_run_memory included, still opens in xarray with named dimensions.
  const test::CommandResult x = test::run_program(
      "/usr/bin/python3", {(test::source_dir() / "scripts/check_xarray.py").string(), out});
  EXPECT_EQ(x.exit_code, 0) << x.out << x.err;

  // When no point fits, nothing runs: exit 2.
  const auto none = (dir / "none.h5").string();
  const test::CommandResult n = sweep("1000000", none);
  EXPECT_EQ(n.exit_code, 2) << n.err;
  EXPECT_NE(n.err.find("no point of the sweep fits"), std::string::npos) << n.err;
  EXPECT_FALSE(std::filesystem::exists(none));
}

TEST(Sweep, UnwritableOutputFolderFailsBeforeAnyComputing) {
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values",
                              "1,10", "-o", "/nonexistent-folder/s.h5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent-folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("sweep: "), std::string::npos) << "work started: " << r.err;
}

TEST(Sweep, BadSweepBlockNamesTheKeyAndLine) {
  TempDir dir;
  const auto cfg = dir / "bad.yaml";
  test::write_file(cfg, "sim:\n  replications: 2\nsweep:\n  key: mfg.gamma\n  valuez: [1]\n");
  const auto r = run_mfswarm({"sweep", "--config", cfg.string(), "-o", (dir / "s.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:5:3: sweep.valuez: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "s.h5"));
}

TEST(Sweep, BadValueOfAPointNamesThePoint) {
  TempDir dir;
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values",
                              "1,-1", "-o", (dir / "s.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mfg.gamma"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("001_default_mfg.gamma=-1"), std::string::npos) << r.err;
}

// The figures script on a quick sweep: valid, non-empty PNGs and the summary table.
TEST(IntegrationFigures, ScriptDrawsThePngsAndTheSummary) {
  if (std::system("/usr/bin/python3 -c 'import numpy, h5py, matplotlib' 2>/dev/null") != 0)
    GTEST_SKIP() << "Debian's python3-numpy, python3-h5py, python3-matplotlib are not installed";
  TempDir dir;
  const std::string cfg = write_sweep_config(dir);
  const auto out = (dir / "s.h5").string();
  ASSERT_EQ(run_mfswarm(
                {"sweep", "--config", cfg, "--set", "sim.snapshot_every=20", "-o", out, "--quiet"})
                .exit_code,
            0);
  const std::string cmd = "/usr/bin/python3 " +
                          (test::source_dir() / "scripts/figures.py").string() + " " + out + " " +
                          (dir / "fig").string() + " > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::read_file(dir / "log");
  for (const char* name : {"fig2_density.png", "fig3_collisions.png", "fig4_energy.png"}) {
    const std::string png = test::read_file(dir / "fig" / name);
    ASSERT_GT(png.size(), 10000u) << name;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  }
  const std::string md = test::read_file(dir / "fig" / "summary.md");
  EXPECT_NE(md.find("saving_equal_collision"), std::string::npos);
  EXPECT_NE(md.find("energy_per_bit_horizon_J_per_bit"), std::string::npos);
  EXPECT_NE(md.find("saving_same_setting_horizon"), std::string::npos);
  const std::string csv = test::read_file(dir / "fig" / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 4 points
  const std::string claims = test::read_file(dir / "fig" / "claims.txt");
  EXPECT_NE(claims.find("1. UAVs first drift together"), std::string::npos);
  EXPECT_NE(claims.find("whole-horizon sum_t sum e / sum_t sum R"), std::string::npos) << claims;
}

TEST(IntegrationSweep, ExtendKeepsTheUnchangedPointsUnderTheirNewNames) {
  // A value added in front renumbers every point; --extend keeps each unchanged point (its run
  // bit for bit), runs the new ones and removes the point the new sweep no longer has.
  TempDir dir;
  const std::string base = read_file(quick()) + "\n";
  auto sweep = [&](const std::string& values, const std::string& name) {
    const auto path = dir / name;
    write_file(path, base + "sweep:\n  key: mfg.gamma\n  values: " + values +
                         "\n  variants:\n    - name: mf\n    - name: baseline\n"
                         "      set: {costs.w_e: 0}\n");
    return path.string();
  };
  const auto out = (dir / "s.h5").string();
  const std::string first = sweep("[1, 10]", "a.yaml"), second = sweep("[0.5, 1]", "b.yaml");
  ASSERT_EQ(run_mfswarm({"sweep", "--config", first, "-o", out, "--quiet"}).exit_code, 0)
      << "first sweep";
  const auto read_numbers = [&](const std::string& name) { return point_run_numbers(out, name); };
  const auto mf1 = read_numbers("000_mf_mfg.gamma=1");
  const auto base1 = read_numbers("002_baseline_mfg.gamma=1");

  const auto refused = run_mfswarm({"sweep", "--config", second, "-o", out});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--extend"), std::string::npos) << refused.err;

  const auto r = run_mfswarm({"sweep", "--config", second, "-o", out, "--extend"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("kept 2 points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("removed 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 already complete"), std::string::npos) << r.err;
  const std::vector<std::string> want = {"000_mf_mfg.gamma=0.5", "001_mf_mfg.gamma=1",
                                         "002_baseline_mfg.gamma=0.5", "003_baseline_mfg.gamma=1"};
  EXPECT_EQ(points_in(out), want);
  EXPECT_EQ(files_in_points_folder(out).size(), want.size());  // no temporaries left
  EXPECT_EQ(read_numbers("001_mf_mfg.gamma=1"), mf1);
  EXPECT_EQ(read_numbers("003_baseline_mfg.gamma=1"), base1);
  // The extended output is the new sweep's own: the plain command now resumes it.
  const auto again = run_mfswarm({"sweep", "--config", second, "-o", out});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 already complete"), std::string::npos) << again.err;
}

TEST(IntegrationSweep, ExtendRefusesAnotherBaseConfig) {
  TempDir dir;
  const auto out = (dir / "s.h5").string();
  ASSERT_EQ(run_one_point_sweep(out), 0);
  const auto r = run_mfswarm({"sweep", "--config", quick(), "--key", "mfg.gamma", "--values", "1",
                              "--set", "sim.replications=3", "-o", out, "--extend"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another base config"), std::string::npos) << r.err;
  EXPECT_EQ(points_in(out).size(), 1u);  // nothing removed
}

}  // namespace
}  // namespace mfswarm
