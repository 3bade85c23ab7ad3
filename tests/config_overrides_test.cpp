// --set key=value overrides: the same typed table and validation as files, located at "--set".
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config_problems.hpp"
#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace {

using test::only;

std::vector<Problem> override_problems(const std::vector<std::string>& sets) {
  try {
    apply_overrides(paper_defaults(), sets);
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "overrides accepted";
  return {};
}

TEST(ConfigOverrides, ValidOverridesApplyInOrder) {
  const Scenario s = apply_overrides(
      paper_defaults(), {"mfg.gamma=1", "channel.shadowing=3gpp", "sim.seed=7", "mfg.gamma=0.1",
                         " output.per_replication = false", "users.pairing='sorted'"});
  EXPECT_EQ(s.mfg.gamma, 0.1);  // the later one wins
  EXPECT_EQ(s.channel.shadowing, ShadowingModel::tgpp);
  EXPECT_EQ(s.sim.seed, 7u);
  EXPECT_FALSE(s.output.per_replication);
  EXPECT_EQ(s.users.pairing, Pairing::sorted);
  EXPECT_EQ(differing_keys(s, paper_defaults()).size(), 5u);
}

TEST(ConfigOverrides, UnknownKey) {
  EXPECT_EQ(only(override_problems({"mfg.gama=1"})),
            "--set: mfg.gama: unknown key; did you mean mfg.gamma?");
  EXPECT_EQ(only(override_problems({"gamma=1"})),
            "--set: gamma: unknown key; did you mean mfg.gamma?");
  EXPECT_EQ(only(override_problems({"mfg.gamma"})), "--set: expected key=value, got 'mfg.gamma'");
}

TEST(ConfigOverrides, BadValues) {
  EXPECT_EQ(only(override_problems({"mfg.gamma=abc"})),
            "--set: mfg.gamma: expected a number [1/m^2], got 'abc' (in --set mfg.gamma=abc)");
  EXPECT_EQ(
      only(override_problems({"mfg.gamma="})),
      "--set: mfg.gamma: expected a number [1/m^2], got nothing (null) (in --set mfg.gamma=)");
  EXPECT_EQ(only(override_problems({"sim.replications=2.5"})),
            "--set: sim.replications: expected an integer, got '2.5' (in --set "
            "sim.replications=2.5)");
  EXPECT_EQ(only(override_problems({"mfg.gamma=[1"})).substr(0, 46),
            "--set: mfg.gamma: cannot read '[1' as a YAML v");
  // Range and combination checks: the same validation as a file.
  EXPECT_EQ(only(override_problems({"mfg.beta=0.6"})),
            "--set: mfg.beta: value 0.6 is out of range; allowed: (0, 0.5]");
  EXPECT_EQ(only(override_problems({"geometry.x_max=200"})),
            "--set: initial.mean_x: value 210 must lie inside the domain [0, 200] [m]");
}

TEST(ConfigOverrides, OverrideLocatesAfterTheFile) {
  try {
    load_scenario_string("mfg:\n  beta: 0.4\n", "f.yaml", {"mfg.beta=0.9", "costs.w_e=-1"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0].str(), "--set: costs.w_e: value -1 is out of range; allowed: >= 0");
    EXPECT_EQ(e.problems()[1].str(),
              "--set: mfg.beta: value 0.9 is out of range; allowed: (0, 0.5]");
  }
  // A good override repairs a bad file value.
  EXPECT_EQ(load_scenario_string("mfg:\n  beta: 0.9\n", "f.yaml", {"mfg.beta=0.4"}).mfg.beta, 0.4);
}

}  // namespace
}  // namespace mfswarm
