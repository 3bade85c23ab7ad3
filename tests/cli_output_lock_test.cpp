// The advisory lock on every command's output (io/output_lock.hpp): a second sweep into an output
// that a sweep is writing is refused at once with exit 2 and loses nothing; every writing command
// is refused while its output is held; a lock file left by a killed process blocks nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_interrupt.hpp"
#include "cli_sweep_support.hpp"
#include "mfswarm/io/output_lock.hpp"

namespace mfswarm {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::quick;
using test::run_mfswarm;
using test::TempDir;

// Two points of quick.yaml with enough replications that the sweep runs for seconds.
std::vector<std::string> slow_sweep(const std::string& out) {
  return {"sweep",     "--config",  quick(),
          "--key",     "mfg.gamma", "--values",
          "1,10",      "--set",     "sim.replications=600",
          "--threads", "1",         "--jobs",
          "1",         "--quiet",   "-o",
          out};
}

TEST(OutputLock, ASecondSweepIntoTheSameOutputIsRefusedAtOnceAndNothingIsLost) {
  TempDir dir;
  const std::string out = (dir / "s.h5").string(), reference = (dir / "ref.h5").string();
  const pid_t first = test::start_mfswarm(slow_sweep(out));
  ASSERT_GT(first, 0);
  // The first sweep holds the lock from its setup on.
  for (int i = 0; i < 600 && !fs::exists(io::lock_path(out)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(io::lock_path(out)));

  const auto t0 = std::chrono::steady_clock::now();
  const auto second = run_mfswarm(slow_sweep(out));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int status = 0;
  ASSERT_EQ(waitpid(first, &status, WNOHANG), 0) << "the first sweep ended before the second ran";
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_TRUE(contains(second.err, test::cat({"'", out, "' is being written by mfswarm process ",
                                              std::to_string(first)})))
      << second.err;
  EXPECT_TRUE(contains(second.err, "mfswarm sweep")) << second.err;
  EXPECT_LT(seconds, 5.0) << "the second sweep was not refused at once";

  ASSERT_EQ(waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_FALSE(fs::exists(io::lock_path(out)));  // removed when the first let go
  // The first sweep's output is whole and holds what an undisturbed sweep computes.
  EXPECT_EQ(test::points_in(out).size(), 2u);
  const auto verify = run_mfswarm({"info", "--verify", out});
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  ASSERT_EQ(run_mfswarm(slow_sweep(reference)).exit_code, 0);
  EXPECT_EQ(test::sweep_numbers(out), test::sweep_numbers(reference));
}

TEST(OutputLock, EveryCommandThatWritesIsRefusedWhileItsOutputIsHeld) {
  TempDir dir;
  const std::string out = (dir / "out.h5").string(), policy = (dir / "policy.h5").string();
  ASSERT_EQ(run_mfswarm({"solve", "--config", quick(), "--quiet", "-o", policy}).exit_code, 0);
  const std::vector<std::vector<std::string>> commands = {
      {"solve", "--config", quick()},
      {"simulate", "--config", quick(), "--policy", policy, "--set", "sim.replications=2"},
      {"run", "--config", quick(), "--set", "sim.replications=2"},
      {"sweep", "--config", quick(), "--key", "mfg.gamma", "--values", "1", "--set",
       "sim.replications=2"},
      {"tune", "--config", quick(), "--key", "mfg.gamma", "--range", "0.1:100", "--target",
       "time_avg_collision_fraction=0.24", "--tolerance", "1e-3"},
      {"ceiling", "--config", quick(), "--key", "mfg.gamma", "--values", "1,10"},
      {"nash", "--config", quick(), "--policy", policy, "--sizes", "4", "--replications", "2"}};
  {
    const io::OutputLock held(out, "-o", "the test");
    ASSERT_TRUE(held.held()) << held.warning();
    for (std::vector<std::string> c : commands) {
      c.insert(c.end(), {"--quiet", "-o", out});
      const auto r = run_mfswarm(c);
      EXPECT_EQ(r.exit_code, 2) << c[0] << ": " << r.err;
      EXPECT_TRUE(contains(r.err, test::cat({"-o: '", out, "' is being written by mfswarm process ",
                                             std::to_string(getpid())})))
          << c[0] << ": " << r.err;
      EXPECT_TRUE(contains(r.err, "`the test`")) << r.err;
      EXPECT_FALSE(fs::exists(out)) << c[0];
    }
  }
  // Let go: the same command runs, and leaves no lock file.
  ASSERT_EQ(run_mfswarm({"solve", "--config", quick(), "--quiet", "-o", out}).exit_code, 0);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::lock_path(out)));
}

TEST(OutputLock, OneOutputGivenTwiceToOneCommandIsRefused) {
  TempDir dir;
  const std::string out = (dir / "run.h5").string();
  const auto r = run_mfswarm({"run", "--config", quick(), "--set", "sim.replications=2", "--quiet",
                              "-o", out, "--keep-policy", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(
      r.err, test::cat({"--keep-policy: '", out, "' is already an output of this command"})))
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::lock_path(out)));
}

TEST(OutputLock, TheLockFileOfAKilledProcessBlocksNothing) {
  TempDir dir;
  const std::string out = (dir / "s.h5").string();
  // A sweep killed outright (SIGKILL) leaves its lock file, with nobody holding it.
  const pid_t pid = test::start_mfswarm(slow_sweep(out));
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 600 && !fs::exists(io::lock_path(out)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(io::lock_path(out)));
  const auto resumed = run_mfswarm(slow_sweep(out));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(test::points_in(out).size(), 2u);
  EXPECT_FALSE(fs::exists(io::lock_path(out)));
}

}  // namespace
}  // namespace mfswarm
