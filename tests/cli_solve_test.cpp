// `mfswarm solve`: input checked before any work, and an end-to-end solve of configs/quick.yaml.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "mfswarm/io/policy_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;
using test::quick;

TEST(CliSolve, UnwritableOutputFolderFailsBeforeComputing) {
  test::TempDir dir;
  const std::string out = (dir / "no_such_folder" / "policy.h5").string();
  const auto start = std::chrono::steady_clock::now();
  // A grid 10 x finer in space and 5 x in time: solving it takes several seconds.
  const test::CommandResult r = test::run_mfswarm(
      {"solve", "--config", quick(), "--set", "mfg.dx=0.05", "--set", "mfg.dt=0.01", "-o", out});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, (dir / "no_such_folder").string())) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_LT(seconds, 2.0);  // refused at once, before the solve
}

TEST(CliSolve, BadOverrideIsRefusedWithTheKey) {
  test::TempDir dir;
  const test::CommandResult r = test::run_mfswarm(
      {"solve", "--config", quick(), "--set", "mfg.gamma=-1", "-o", (dir / "p.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "mfg.gamma")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.h5"));
}

// tests/data/diverges.yaml overflows the value function on the first sweep (its comment says
// how): exit code 3, a message that says diverged and what was not finite, and no file at all.
TEST(CliSolve, DivergingConfigExitsWithThreeAndWritesNothing) {
  test::TempDir dir;
  const std::string out = (dir / "p.h5").string();
  const std::string config = (test::data_dir() / "diverges.yaml").string();
  for (const char* command : {"solve", "run"}) {
    const test::CommandResult r = test::run_mfswarm({command, "--config", config, "-o", out});
    EXPECT_EQ(r.exit_code, 3) << command << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "diverged")) << r.err;
    EXPECT_TRUE(contains(r.err, "not finite")) << r.err;
    EXPECT_TRUE(contains(r.err, "nothing was written")) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << command;
  }
}

TEST(IntegrationSolve, QuickConfigWritesAValidPolicyFile) {
  test::TempDir dir;
  const std::string out = (dir / "policy.h5").string();
  // A grid 10 x finer in space and 5 x in time: solving it takes several seconds.
  const test::CommandResult r = test::run_mfswarm(
      {"solve", "--config", quick(), "--set", "mfg.dx=0.05", "--set", "mfg.dt=0.01", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PolicyTable t = io::load_policy_file(out);  // validates shapes and finiteness
  EXPECT_NE(t.report.status, SolveStatus::diverged);
  EXPECT_GE(t.report.iterations, 1);
  // The one-line summary names the status and the output; a warning goes with non-convergence.
  EXPECT_TRUE(contains(r.out, to_string(t.report.status))) << r.out;
  EXPECT_TRUE(contains(r.out, out)) << r.out;
  EXPECT_EQ(contains(r.err, "warning"), t.report.status == SolveStatus::not_converged) << r.err;
  EXPECT_TRUE(contains(t.config_yaml, "num_uavs: 20")) << t.config_yaml;
  EXPECT_EQ(std::filesystem::directory_iterator(dir.path())->path().filename(), "policy.h5");
  // --quiet prints nothing on stdout.
  const test::CommandResult q =
      test::run_mfswarm({"solve", "--config", quick(), "-o", out, "--quiet"});
  EXPECT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.out, "");
}

// An allocation that fails (here under an address-space limit of 400 MB, where the plane at
// dx = 1 m needs about 3 GB) is exit 1 with a message that names memory and the keys that set
// it, not a bare std::bad_alloc; nothing is written.
// An estimate above the address-space limit is refused at once, before any allocation. Two
// threads: the limit less their stacks and arenas leaves room for the suggestions on any machine.
TEST(CliSolve, EstimateAboveTheLimitIsRefusedBeforeAnyWork) {
  test::TempDir dir;
  const std::string out = (dir / "p.h5").string();
  const std::string plane = (test::source_dir() / "configs" / "paper_plane.yaml").string();
  const auto start = std::chrono::steady_clock::now();
  const test::CommandResult r = test::run_program(
      "/bin/bash", {"-c", "ulimit -v 1000000; exec " + test::mfswarm_binary() +
                              " solve --threads 2 --config " + plane + " -o " + out});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "memory: estimated peak")) << r.err;  // the line, then the refusal
  EXPECT_TRUE(contains(r.err, "error: memory: the estimated peak is")) << r.err;
  EXPECT_TRUE(contains(r.err, "(ulimit -v)")) << r.err;
  EXPECT_TRUE(contains(r.err, "mfg.dx = ")) << r.err;
  EXPECT_TRUE(contains(r.err, "time.horizon = ")) << r.err;
  EXPECT_TRUE(contains(r.err, "geometry")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_LT(seconds, 5.0);
}

// An allocation that fails anyway (here with the check skipped) is exit 1 naming memory.
TEST(CliSolve, FailedAllocationNamesMemory) {
  test::TempDir dir;
  const std::string out = (dir / "p.h5").string();
  const std::string plane = (test::source_dir() / "configs" / "paper_plane.yaml").string();
  const test::CommandResult r =
      test::run_program("/bin/bash", {"-c", "ulimit -v 400000; MFSWARM_SKIP_MEMORY_CHECK=1 exec " +
                                                test::mfswarm_binary() + " solve --config " +
                                                plane + " --quiet -o " + out});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "error: out of memory: an allocation failed")) << r.err;
  EXPECT_TRUE(contains(r.err, "mfg.dx")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace mfswarm
