// `mfswarm config` end to end, and the top-level flags: --help, --version, a bad flag.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::contains;

using test::run_mfswarm;

std::string config(const std::string& name) {
  return (test::source_dir() / "configs" / name).string();
}

// The scenario's YAML, then the airframe's figures as comment lines.
void expect_yaml_then_airframe(const std::string& out, const Scenario& s) {
  const std::string yaml = dump_yaml(s);
  ASSERT_EQ(out.substr(0, yaml.size()), yaml);
  const std::string rest = out.substr(yaml.size());
  EXPECT_EQ(rest.rfind("# airframe:", 0), 0u) << rest;
  std::istringstream lines(rest);
  for (std::string line; std::getline(lines, line);) EXPECT_EQ(line.rfind("# ", 0), 0u) << line;
}

TEST(CliConfig, PrintsYamlThatLoadsBackToTheSameScenario) {
  const auto r = run_mfswarm({"config", "--config", config("quick.yaml"), "--set", "mfg.gamma=1",
                              "--set", "channel.shadowing=3gpp", "--seed", "42"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("memory: estimated peak ", 0), 0u) << r.err;  // on stderr, one line
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  Scenario expected = load_scenario_file(config("quick.yaml"));
  expected.mfg.gamma = 1.0;
  expected.channel.shadowing = ShadowingModel::tgpp;
  expected.sim.seed = 42;
  const Scenario back = load_scenario_string(r.out, "stdout");
  for (const std::string& key : differing_keys(back, expected)) ADD_FAILURE() << key;
  expect_yaml_then_airframe(r.out, expected);
}

TEST(CliConfig, PrintsTheEstimatedPeakMemoryAndTheLimit) {
  const auto r = run_mfswarm({"config", "--config", config("paper_plane.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The plane at 1 m holds v and m at 801 levels (1.7 GB) and Anderson's history (1 GB); the
  // table (1.3 GB) fills the pages of v and m the final pass hands back.
  for (const char* part :
       {"memory: estimated peak 2.9", "fields 1.73 GB", "mixing 1 GB", "; limit "})
    EXPECT_TRUE(contains(r.err, part)) << part << " in " << r.err;
  EXPECT_TRUE(run_mfswarm({"config", "--quiet"}).err.empty());
}

TEST(CliConfig, WithoutConfigPrintsThePaperDefaults) {
  const auto r = run_mfswarm({"config"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_yaml_then_airframe(r.out, paper_defaults());
}

TEST(CliConfig, BadConfigExitsWithTwoAndEveryMessage) {
  test::TempDir dir;
  const std::string path = (dir / "bad.yaml").string();
  test::write_file(path, "mfg:\n  gama: 1\n  beta: 0.9\nsim:\n  replications: many\n");
  const auto r = run_mfswarm({"config", "--config", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(
      contains(r.err, "error: " + path + ":2:3: mfg.gama: unknown key; did you mean mfg.gamma?"))
      << r.err;
  EXPECT_TRUE(contains(r.err, path + ":5:17: sim.replications: expected an integer, got 'many'"))
      << r.err;
  EXPECT_TRUE(
      contains(r.err, path + ":3:9: mfg.beta: value 0.9 is out of range; allowed: (0, 0.5]"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "3 problem(s)")) << r.err;
}

// An empty or comments-only file is refused (a truncated or unsaved file is not a valid run); the
// message says that leaving out --config gives the paper's defaults.
TEST(CliConfig, EmptyOrCommentsOnlyFileExitsWithTwo) {
  test::TempDir dir;
  test::write_file(dir / "empty.yaml", "");
  test::write_file(dir / "comments.yaml", "# nothing yet\n\n   # indented comment\n---\n");
  for (const char* name : {"empty.yaml", "comments.yaml"}) {
    const std::string path = (dir / name).string();
    for (const char* command : {"config", "sweep"}) {
      std::vector<std::string> args{command, "--config", path};
      if (std::string(command) == "sweep")
        args.insert(args.end(), {"-o", (dir / "out.h5").string()});
      const auto r = run_mfswarm(args);
      EXPECT_EQ(r.exit_code, 2) << command << " " << name << ": " << r.err;
      EXPECT_TRUE(contains(r.err, path)) << r.err;
      EXPECT_TRUE(contains(r.err, "empty")) << r.err;
      EXPECT_TRUE(contains(r.err, "leave out --config")) << r.err;
      EXPECT_TRUE(contains(r.err, "paper's defaults")) << r.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.h5"));
}

// A file with a sweep: block prints the base scenario, the sweep and every point; the output is
// itself a sweep config that prints the same again.
TEST(CliConfig, SweepFilePrintsTheBaseAndEveryPoint) {
  const auto r = run_mfswarm({"config", "--config", config("study_quick.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "  num_uavs: 20")) << r.out;
  EXPECT_TRUE(contains(r.out, "\nsweep:\n  key: mfg.gamma\n  values: [1, 10]\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "# 8 points")) << r.out;
  EXPECT_TRUE(contains(r.out, "#   000_gust_mfg.gamma=1: costs.congestion=gust")) << r.out;
  EXPECT_TRUE(contains(r.out, "#   005_gust_baseline_mfg.gamma=100: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "costs.w_e=0 mfg.gamma=100\n")) << r.out;
  test::TempDir dir;
  test::write_file(dir / "again.yaml", r.out);
  const auto again = run_mfswarm({"config", "--config", (dir / "again.yaml").string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  // A point that does not validate is refused with its name.
  test::write_file(dir / "bad.yaml", "sweep:\n  key: mfg.gamma\n  values: [1, -1]\n");
  const auto bad = run_mfswarm({"config", "--config", (dir / "bad.yaml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "001_default_mfg.gamma=-1")) << bad.err;
}

TEST(CliConfig, BadSetExitsWithTwo) {
  const auto r = run_mfswarm({"config", "--set", "mfg.gamma=abc"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--set: mfg.gamma: expected a number [1/m^2], got 'abc'")) << r.err;
}

TEST(CliConfig, UnknownChannelConsistencyExitsWithTwoNamingTheKey) {
  test::TempDir dir;
  const std::string path = (dir / "bad.yaml").string();
  test::write_file(path, "channel:\n  consistency: foo\n");
  const std::string out = (dir / "run.h5").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"config", "--config", path},
        std::vector<std::string>{"simulate", "--config", path, "--set", "sim.control=none", "-o",
                                 out}}) {
    const auto r = run_mfswarm(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_TRUE(contains(r.err, path + ":2:16: channel.consistency: expected one of independent, "
                                       "spatial; got 'foo'"))
        << r.err;
  }
}

TEST(CliConfig, MissingFileExitsWithTwo) {
  const auto r = run_mfswarm({"config", "--config", "/nonexistent/paper.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "/nonexistent/paper.yaml")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliConfig, BadFlagExitsWithTwo) {
  const auto r = run_mfswarm({"config", "--no-such-flag"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--no-such-flag")) << r.err;
  EXPECT_EQ(run_mfswarm({"--no-such-flag"}).exit_code, 2);
  EXPECT_EQ(run_mfswarm({}).exit_code, 2);  // a subcommand is required
}

TEST(CliConfig, HelpShowsAnExampleAndVersionPrints) {
  const auto help = run_mfswarm({"config", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(contains(help.out, "mfswarm config --config configs/paper.yaml")) << help.out;
  EXPECT_TRUE(contains(help.out, "--set")) << help.out;
  const auto top = run_mfswarm({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_TRUE(contains(top.out, "config")) << top.out;
  const auto version = run_mfswarm({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(contains(version.out, "mfswarm ")) << version.out;
}

}  // namespace
// docs/configs.md is generated from the field table: the committed page equals the output of
// `mfswarm config --reference` (regenerate it with that command when a key changes).
TEST(CliConfig, ReferencePageIsCurrent) {
  const test::CommandResult r = test::run_mfswarm({"config", "--reference"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| `mfg.gamma` | number | 1/m^2 | `10.0` | > 0 |"), std::string::npos);
  EXPECT_NE(r.out.find("| `users.hotspots` | list |"), std::string::npos);
  EXPECT_EQ(r.out, test::read_file(test::source_dir() / "docs" / "configs.md"))
      << "docs/configs.md is stale: run `mfswarm config --reference > docs/configs.md`";
}

}  // namespace mfswarm
