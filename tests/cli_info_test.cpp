// `mfswarm info`: a summary of policy, run and sweep files; anything else is refused with exit 2.
#include <gtest/gtest.h>

#include "io_fixtures.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/run_file.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;

const char* kConfig =
    "geometry:\n  num_uavs: 20\nmfg:\n  gamma: 10\ncosts:\n  w_e: 1\n"
    "  congestion: gust\ntime:\n  horizon: 10\n";

TEST(CliInfo, PolicyFile) {
  test::TempDir dir;
  const std::string path = (dir / "p.h5").string();
  PolicyTable t = test::make_policy(1);
  t.config_yaml = kConfig;
  io::save_policy_file(path, t, {});
  const test::CommandResult r = test::run_mfswarm({"info", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "kind:      policy")) << r.out;
  EXPECT_TRUE(contains(r.out, "not_converged, 3 iterations")) << r.out;
  EXPECT_TRUE(contains(r.out, "grid 5 x 7")) << r.out;
  EXPECT_TRUE(contains(r.out, "stored:    float64, every time level (0.25 s")) << r.out;
  // A plane table stored in single precision on every 2nd level.
  io::save_policy_file(path, test::make_policy(2), {}, 0, PolicyStorage{true, 2});
  const test::CommandResult p = test::run_mfswarm({"info", path});
  EXPECT_TRUE(contains(
      p.out, "stored:    float32, one in 2 time levels (0.5 s; the table's step is 0.25 s)"))
      << p.out;
  EXPECT_TRUE(contains(r.out, "N = 20, gamma = 10 1/m^2, congestion = gust, w_e = 1, horizon = 10"))
      << r.out;
  // A config from before channel.consistency: its draws were independent.
  EXPECT_TRUE(contains(
      r.out,
      "channel:   ? at h = ? m, shadowing ?, fading ?, bandwidth ?, consistency independent"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "users:     ?\n")) << r.out;  // no users section: nothing to name
}

TEST(CliInfo, RunFileWithEmbeddedPolicyShowsSummaries) {
  test::TempDir dir;
  const std::string path = (dir / "run.h5").string();
  const PolicyTable t = test::make_policy(1);
  const std::string config = std::string(kConfig) +
                             "channel:\n  scenario: umi_av\n  shadowing: 3gpp\n  fading: none\n"
                             "  consistency: spatial\n";
  io::save_run_file(path, test::make_run(), {config, ""}, &t, {});
  const test::CommandResult r = test::run_mfswarm({"info", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "kind:      run+policy")) << r.out;
  EXPECT_TRUE(contains(r.out, "shadowing 3gpp, fading none, bandwidth ?, consistency spatial"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "3 replications of 4 UAVs, seed 4000000000")) << r.out;
  EXPECT_TRUE(contains(r.out, "time_to_collision_free")) << r.out;
  EXPECT_TRUE(contains(r.out, "(2 of 3 replications)")) << r.out;
}

// The older single-file layout: one group per point below points/, marked complete.
TEST(CliInfo, SingleFileSweepListsPointsWithOverridesAndCompletion) {
  test::TempDir dir;
  const std::string path = (dir / "sweep.h5").string();
  {
    h5::File f = h5::File::create(path);
    io::write_provenance(f, "sweep", {kConfig, "mfswarm sweep"});
    f.set_string("sweep_key", "mfg.gamma");
    for (const char* v : {"1", "10", "100"}) {
      const h5::Group g = f.create_group(std::string("points/g") + v);
      g.set_string("overrides", std::string("mfg.gamma=") + v);
      if (std::string(v) != "100") g.set_int("complete", 1);  // g100 was never finished
    }
    f.close();
  }
  const test::CommandResult r = test::run_mfswarm({"info", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "kind:      sweep")) << r.out;
  EXPECT_TRUE(contains(r.out, "3 points (2 complete)")) << r.out;
  EXPECT_TRUE(contains(r.out, "mfg.gamma=10")) << r.out;
  EXPECT_TRUE(contains(r.out, "partial")) << r.out;
}

TEST(CliInfo, NonHdf5AndForeignFilesExitWithTwo) {
  test::TempDir dir;
  test::write_file(dir / "notes.txt", "hello\n");
  test::CommandResult r = test::run_mfswarm({"info", (dir / "notes.txt").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "is not an HDF5 file")) << r.err;
  {
    h5::File f = h5::File::create((dir / "other.h5").string());
    f.set_string("creator", "another program");
    f.close();
  }
  r = test::run_mfswarm({"info", (dir / "other.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "not an mfswarm output file")) << r.err;
  r = test::run_mfswarm({"info", (dir / "absent.h5").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "does not exist")) << r.err;
}

}  // namespace
}  // namespace mfswarm
