// `mfswarm simulate`: policy checks before any work, end-to-end runs of configs/quick.yaml,
// Ctrl-C, and the progress bar's arithmetic.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <tuple>

#include "cli/progress.hpp"
#include "cli_interrupt.hpp"
#include "io_fixtures.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;
using test::quick;
namespace fs = std::filesystem;

TEST(Progress, BarShowsShareElapsedAndEta) {
  // 5 of 20 after 10 s: a quarter of the bar, and 15 more at 2 s each gives ETA 0:30.
  EXPECT_EQ(cli::Progress::bar_line("simulate", 5, 20, 10.0, 8),
            "simulate [##......] 5/20  elapsed 0:10  ETA 0:30");
  EXPECT_EQ(cli::Progress::bar_line("s", 0, 4, 3.0, 4), "s [....] 0/4  elapsed 0:03  ETA --:--");
  EXPECT_EQ(cli::Progress::bar_line("s", 4, 4, 3.0, 4), "s [####] 4/4  elapsed 0:03  ETA 0:00");
  EXPECT_EQ(cli::Progress::duration(3725.0), "1:02:05");
  EXPECT_EQ(cli::Progress::duration(-1.0), "--:--");
}

TEST(Progress, SimulationLineShowsTimeRateAndEta) {
  // A quarter of 4 x 801 steps of 1000 UAVs after 2 s: 801000 UAV-steps in 2 s, ETA 6 s.
  SimProgress p;
  p.replications_done = 1;
  p.replications_total = 4;
  p.steps_done = 801;
  p.steps_total = 4 * 801;
  p.num_uavs = 1000;
  p.time = 12.5;
  p.horizon = 40.0;
  EXPECT_EQ(cli::Progress::simulation_line("simulate", p, 2.0, 8),
            "simulate [##......] rep 2/4  t 12.5/40 s  0.401 M UAV-steps/s  elapsed 0:02  ETA "
            "0:06");
}

TEST(CliSimulate, PolicyIsRequiredUnlessControlIsNone) {
  test::TempDir dir;
  const test::CommandResult r =
      test::run_mfswarm({"simulate", "--config", quick(), "-o", (dir / "run.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--policy")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
}

TEST(CliSimulate, CorruptPolicyAndUnwritableOutputAreRefused) {
  test::TempDir dir;
  test::write_file(dir / "policy.h5", std::string(2048, 'x'));
  test::CommandResult r =
      test::run_mfswarm({"simulate", "--config", quick(), "--policy", (dir / "policy.h5").string(),
                         "-o", (dir / "run.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "not an HDF5 file")) << r.err;
  r = test::run_mfswarm({"simulate", "--config", quick(), "--set", "sim.control=none", "-o",
                         (dir / "missing" / "run.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, (dir / "missing").string())) << r.err;
}

TEST(IntegrationSimulate, WithoutControlNeedsNoPolicy) {
  test::TempDir dir;
  const std::string out = (dir / "drift.h5").string();
  const test::CommandResult r = test::run_mfswarm(
      {"simulate", "--config", quick(), "--set", "sim.control=none", "-o", out, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunResult run = io::load_run_file(out);
  EXPECT_EQ(run.replications, 8);
  EXPECT_EQ(run.num_uavs, 20);
  EXPECT_FALSE(run.series.empty());
  EXPECT_TRUE(contains(r.out, out)) << r.out;
  EXPECT_TRUE(contains(h5::File::open_read(out).get_string("config"), "control: none"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

// The Cucker–Smale flock flies without a table and records its N - 1 messages per UAV-step; the
// table's run records 0; a negative strength exits 2 naming its key and writes nothing.
TEST(IntegrationSimulate, CuckerSmaleNeedsNoPolicyAndRecordsItsMessages) {
  test::TempDir dir;
  const std::string out = (dir / "flock.h5").string();
  const test::CommandResult r =
      test::run_mfswarm({"simulate", "--config", quick(), "--set", "sim.control=cucker_smale",
                         "--set", "sim.cs_repulsion=0.01", "-o", out, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunResult run = io::load_run_file(out);
  EXPECT_EQ(run.messages_per_uav_step, 19.0);
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.get_double("messages_per_uav_step"), 19.0);
  EXPECT_EQ(f.get_string("messages_per_uav_step_units"), "1");
  const test::CommandResult drift = test::run_mfswarm(
      {"simulate", "--config", quick(), "--set", "sim.control=none", "-o", out + ".none.h5"});
  ASSERT_EQ(drift.exit_code, 0) << drift.err;
  EXPECT_EQ(io::load_run_file(out + ".none.h5").messages_per_uav_step, 0.0);

  for (const char* key : {"sim.cs_alignment", "sim.cs_repulsion"}) {
    const std::string bad = (dir / "bad.h5").string();
    const test::CommandResult b =
        test::run_mfswarm({"simulate", "--config", quick(), "--set", "sim.control=cucker_smale",
                           "--set", std::string(key) + "=-1", "-o", bad});
    EXPECT_EQ(b.exit_code, 2) << key;
    EXPECT_TRUE(contains(b.err, std::string(key) + ": value -1 is out of range")) << b.err;
    EXPECT_FALSE(fs::exists(bad));
  }
}

TEST(IntegrationSimulate, PolicyOfAnotherScenarioIsRefusedNamingTheKeys) {
  test::TempDir dir;
  const std::string policy = (dir / "policy.h5").string(), out = (dir / "run.h5").string();
  test::CommandResult r =
      test::run_mfswarm({"solve", "--config", quick(), "-o", policy, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // sim.* keys may differ from the solve: accepted without a word.
  r = test::run_mfswarm({"simulate", "--config", quick(), "--policy", policy, "--set",
                         "sim.replications=2", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "warning")) << r.err;
  EXPECT_FALSE(h5::File::open_read(out).has_attribute("warnings"));
  fs::remove(out);
  // Another N (here the shared bandwidth per UAV too): flown, with a warning on stderr naming
  // geometry.num_uavs and both bandwidths, recorded in the run file.
  r = test::run_mfswarm({"simulate", "--config", quick(), "--policy", policy, "--set",
                         "sim.replications=2", "--set", "geometry.num_uavs=10", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(io::load_run_file(out).replications, 2);
  EXPECT_TRUE(contains(r.err, "warning")) << r.err;
  EXPECT_TRUE(contains(r.err, "geometry.num_uavs = 20")) << r.err;
  EXPECT_TRUE(contains(r.err, "geometry.num_uavs = 10")) << r.err;
  EXPECT_TRUE(contains(r.err, "1000000 Hz")) << r.err;  // 20 MHz / 20
  EXPECT_TRUE(contains(r.err, "2000000 Hz")) << r.err;  // 20 MHz / 10
  const std::string recorded = h5::File::open_read(out).get_string("warnings");
  EXPECT_TRUE(contains(recorded, "geometry.num_uavs = 10")) << recorded;
  // A policy key differs: refused, naming each key with both values, and nothing is written.
  fs::remove(out);
  r = test::run_mfswarm({"simulate", "--config", quick(), "--policy", policy, "--set",
                         "mfg.gamma=0.5", "--set", "wind.eta=0.25", "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "mfg.gamma")) << r.err;
  EXPECT_TRUE(contains(r.err, "0.5")) << r.err;
  EXPECT_TRUE(contains(r.err, "wind.eta")) << r.err;
  EXPECT_TRUE(contains(r.err, "0.25")) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliSimulate, LinePolicyForThePlaneAndTheReverseAreRefusedNamingTheKey) {
  test::TempDir dir;
  const std::string line = (dir / "line.h5").string(), plane = (dir / "plane.h5").string();
  io::save_policy_file(line, test::make_policy(1), {});
  io::save_policy_file(plane, test::make_policy(2), {});
  const std::string out = (dir / "run.h5").string();
  // A plane policy for the line (configs/quick.yaml), then a line policy for the plane.
  for (const auto& [policy, dims, want] :
       {std::tuple{plane, "geometry.dims=1", "is a table for the plane (dims: 2)"},
        std::tuple{line, "geometry.dims=2", "is a table for the line (dims: 1)"}}) {
    const test::CommandResult r = test::run_mfswarm(
        {"simulate", "--config", quick(), "--set", dims, "--policy", policy, "-o", out});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "geometry.dims")) << r.err;
    EXPECT_TRUE(contains(r.err, want)) << r.err;
    EXPECT_TRUE(contains(r.err, policy)) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

using test::interrupt_after;
using test::Interrupted;

// Ctrl-C during a long run: the run stops, exit code 130, and no file (or temporary) is left.
TEST(IntegrationSimulate, InterruptStopsCleanlyAndWritesNothing) {
  test::TempDir dir;
  const std::string out = (dir / "run.h5").string();
  const Interrupted r =
      interrupt_after({"simulate", "--config", quick(), "--set", "sim.control=none", "--set",
                       "sim.replications=20000", "--threads", "1", "--quiet", "-o", out},
                      1500);
  // The run would take about a minute; after Ctrl-C it must end within 20 s.
  ASSERT_LT(r.seconds, 20.0) << "simulate did not stop within 20 s of SIGINT";
  ASSERT_TRUE(WIFEXITED(r.status)) << "ended by signal " << WTERMSIG(r.status);
  EXPECT_EQ(WEXITSTATUS(r.status), 130);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0);
}

// Ctrl-C inside one long replication of a large swarm on two threads: it stops between steps
// (one step takes ~10 ms here; the bound leaves room for a busy machine), exit 130, nothing left.
TEST(IntegrationSimulate, InterruptInsideOneLongReplication) {
  test::TempDir dir;
  const Interrupted r =
      interrupt_after({"simulate", "--config", quick(), "--set", "sim.control=none", "--set",
                       "geometry.num_uavs=100000", "--set", "channel.bandwidth_mode=per_uav",
                       "--set", "sim.replications=1", "--set", "time.horizon=1000", "--threads",
                       "2", "--quiet", "-o", (dir / "run.h5").string()},
                      2000);
  ASSERT_LT(r.seconds, 5.0) << "simulate did not stop within 5 s of SIGINT";
  ASSERT_TRUE(WIFEXITED(r.status)) << "ended by signal " << WTERMSIG(r.status);
  EXPECT_EQ(WEXITSTATUS(r.status), 130);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0);
}

}  // namespace
}  // namespace mfswarm
