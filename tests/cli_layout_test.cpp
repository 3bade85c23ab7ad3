// User layouts through the CLI: every writing command refuses a bad layout with exit code 2, the
// key, the file and the line, and writes nothing; a two-hotspot run and a map run fly end to end,
// and `mfswarm info` names the channel model and the layout.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;

// configs/quick.yaml's 100 m line with a layout instead of its shorthand.
std::string quick_with(const test::TempDir& dir, const std::string& users) {
  std::string text = test::read_file(test::source_dir() / "configs" / "quick.yaml");
  const auto a = text.find("users:"), b = text.find("initial:");
  text = text.substr(0, a) + "users:\n" + users + "\n" + text.substr(b);
  const auto path = dir / "layout.yaml";
  test::write_file(path, text);
  return path.string();
}

const char* kTwo =
    "  hotspots:\n"
    "    - {center_x: 25, shape: uniform, extent: 10, share: 0.5}\n"
    "    - {center_x: 75, shape: gaussian, std: 4, share: 0.5}\n";

}  // namespace

TEST(CliLayout, BadLayoutsExitTwoAndWriteNothing) {
  test::TempDir dir;
  const std::string bad = quick_with(dir,
                                     "  hotspots:\n"
                                     "    - {center_x: 25, extent: 10, share: 0.5}\n"
                                     "    - {center_x: 75, extent: 10, share: 0.6}\n");
  const std::string out = (dir / "out.h5").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"solve", "--config", bad, "-o", out},
        {"run", "--config", bad, "-o", out},
        {"simulate", "--config", bad, "--set", "sim.control=none", "-o", out},
        {"tune", "--config", bad, "--key", "mfg.gamma", "--range", "0.1:10", "--target",
         "time_avg_collision_fraction=0.1", "-o", out}}) {
    const test::CommandResult r = test::run_mfswarm(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "layout.yaml:")) << r.err;
    EXPECT_TRUE(contains(r.err, "users.hotspots: the hotspots' shares sum to 1.1")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args[0];
  }
  // A missing map names its key and the config's line.
  const std::string missing = quick_with(dir, "  map: nowhere.csv\n");
  const test::CommandResult r = test::run_mfswarm({"solve", "--config", missing, "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "layout.yaml:") && contains(r.err, "users.map: cannot open"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliLayout, TwoHotspotsAndAMapFlyAndInfoNamesTheLayout) {
  test::TempDir dir;
  const std::string two = quick_with(dir, kTwo);
  const std::string run = (dir / "two.h5").string();
  test::CommandResult r =
      test::run_mfswarm({"run", "--config", two, "-o", run, "--quiet", "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_mfswarm({"info", run});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "channel:   umi_av at h = 300.0 m")) << r.out;
  EXPECT_TRUE(contains(r.out,
                       "users:     2 hotspots: uniform 10.0 m at 25.0 m, share 0.5; "
                       "gaussian std 4.0 m at 75.0 m, share 0.5"))
      << r.out;
  // A map of 10 cells, relative to the config's folder.
  test::write_file(dir / "users.csv", "0\n0\n1\n2\n1\n0\n0\n0\n0\n0\n");
  const std::string mapped = quick_with(dir, "  map: users.csv\n");
  r = test::run_mfswarm({"run", "--config", mapped, "-o", run, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_mfswarm({"info", run});
  EXPECT_TRUE(contains(r.out, "users:     map '")) << r.out;
}

// The channel model and the consistency are sweep keys like any enumeration: three points over
// channel.scenario on the two-hotspot layout, each complete and its config naming its model.
TEST(CliLayout, SweepOverTheChannelModel) {
  test::TempDir dir;
  const std::string two = quick_with(dir, kTwo);
  const std::string out = (dir / "s.h5").string();
  test::CommandResult r = test::run_mfswarm(
      {"sweep", "--config", two, "--key", "channel.scenario", "--values", "umi_av,uma_av,rma_av",
       "--set", "sim.replications=2", "--set", "geometry.altitude=50", "-o", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_mfswarm({"info", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "3 points (3 complete)")) << r.out;
  for (const char* model : {"umi_av", "uma_av", "rma_av"})
    EXPECT_TRUE(contains(r.out, std::string("channel.scenario=") + model)) << r.out;
  EXPECT_TRUE(contains(r.out, "users:     2 hotspots")) << r.out;
}

}  // namespace mfswarm
