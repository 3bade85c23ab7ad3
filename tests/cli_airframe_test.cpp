// Airframes through the CLI: a bad airframe is refused with exit code 2, the key, the file and
// the line, and nothing written; a policy solved for one airframe is refused under another;
// `mfswarm config` and `info` describe the airframe; a rotary run stays above its floor.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;

// configs/quick.yaml with an airframe section.
std::string quick_with(const test::TempDir& dir, const std::string& airframe) {
  std::string text = test::read_file(test::source_dir() / "configs" / "quick.yaml");
  text += "airframe:\n" + airframe;
  const auto path = dir / "airframe.yaml";
  test::write_file(path, text);
  return path.string();
}

}  // namespace

TEST(CliAirframe, BadAirframesExitTwoNamingKeyFileAndLineAndWriteNothing) {
  test::TempDir dir;
  const std::string out = (dir / "out.h5").string();
  struct Case {
    std::string yaml, key;
  };
  for (const Case& c : std::vector<Case>{
           {"  model: rotary_wing\n  blade_power: -1\n", "airframe.blade_power"},
           {"  model: rotary_wing\n  induced_power: .nan\n", "airframe.induced_power"},
           {"  model: rotary_wing\n  max_airspeed: 0\n", "airframe.max_airspeed"},
           {"  model: rotary_wing\n  max_airspeed: -5\n", "airframe.max_airspeed"},
           {"  model: rotary_wing\n  loiter_radius: 12\n", "airframe.loiter_radius"},
           {"  model: rotary_wing\n  max_acceleration: 2\n", "airframe.max_acceleration"},
           {"  model: rotary\n", "airframe.model"}}) {
    const std::string cfg = quick_with(dir, c.yaml);
    for (const char* cmd : {"solve", "run"}) {
      const test::CommandResult r = test::run_mfswarm({cmd, "--config", cfg, "-o", out});
      EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
      EXPECT_TRUE(contains(r.err, "airframe.yaml:")) << r.err;  // file and line
      EXPECT_TRUE(contains(r.err, c.key)) << c.key << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(out)) << c.yaml;
    }
  }
}

TEST(CliAirframe, APolicyOfOneAirframeIsRefusedUnderAnother) {
  test::TempDir dir;
  const std::string policy = (dir / "rotary.h5").string(), out = (dir / "run.h5").string();
  ASSERT_EQ(test::run_mfswarm({"solve", "--config", test::quick(), "--set",
                               "airframe.model=rotary_wing", "-o", policy, "--quiet"})
                .exit_code,
            0);
  for (const std::vector<std::string>& set :
       {std::vector<std::string>{},  // kinetic
        {"--set", "airframe.model=rotary_wing", "--set", "airframe.loiter_radius=40"}}) {
    std::vector<std::string> args{"simulate", "--config", test::quick(), "--policy", policy,
                                  "-o",       out};
    args.insert(args.end(), set.begin(), set.end());
    const test::CommandResult r = test::run_mfswarm(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, set.empty() ? "airframe.model" : "airframe.loiter_radius"))
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  // Under kinetic the rotary keys do not enter the policy: a kinetic policy flies with them
  // changed.
  const std::string kinetic = (dir / "kinetic.h5").string();
  ASSERT_EQ(
      test::run_mfswarm({"solve", "--config", test::quick(), "-o", kinetic, "--quiet"}).exit_code,
      0);
  EXPECT_EQ(test::run_mfswarm({"simulate", "--config", test::quick(), "--policy", kinetic, "--set",
                               "airframe.loiter_radius=40", "-o", out, "--quiet"})
                .exit_code,
            0);
}

TEST(CliAirframe, ConfigAndInfoDescribeTheAirframeAndARunStaysAboveItsFloor) {
  test::TempDir dir;
  const test::CommandResult c = test::run_mfswarm(
      {"config", "--config", test::quick(), "--set", "airframe.model=rotary_wing", "--quiet"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(contains(c.out, "#   hover:          168.49 W")) << c.out;
  EXPECT_TRUE(contains(c.out, "#   best endurance: 10.21 m/s at 126.01 W")) << c.out;
  EXPECT_TRUE(contains(c.out, "#   best range:     18.3 m/s")) << c.out;
  const std::string run = (dir / "run.h5").string();
  ASSERT_EQ(test::run_mfswarm({"run", "--config", test::quick(), "--set",
                               "airframe.model=rotary_wing", "-o", run, "--quiet"})
                .exit_code,
            0);
  const test::CommandResult i = test::run_mfswarm({"info", run});
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_TRUE(contains(i.out, "airframe:  rotary_wing")) << i.out;
  EXPECT_TRUE(contains(i.out, "best endurance: 10.21 m/s")) << i.out;
  EXPECT_TRUE(contains(i.out, "hovering above its user:")) << i.out;
  EXPECT_TRUE(contains(i.out, "loitering over the best centre:")) << i.out;
  const test::CommandResult h5 = test::run_program(
      "/usr/bin/python3",
      {"-c",
       "import h5py,sys; f=h5py.File(sys.argv[1]); g=f['run'] if 'run' in f else f; "
       "e=g['summaries/time_avg_energy_per_bit'].attrs['mean']; a=g.attrs; "
       "print(e >= a['energy_floor'], a['hover_floor'] > a['loiter_floor'] > a['energy_floor'])",
       run});
  EXPECT_EQ(h5.out, "True True\n") << h5.err;
}

}  // namespace mfswarm
