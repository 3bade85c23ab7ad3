// The shipped configs: paper.yaml is exactly the built-in defaults, quick.yaml is valid and small.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::cat;

std::string config(const std::string& name) {
  return (test::source_dir() / "configs" / name).string();
}

TEST(ConfigFiles, PaperYamlIsExactlyThePaperDefaults) {
  const Scenario s = load_scenario_file(config("paper.yaml"));
  for (const std::string& key : differing_keys(s, paper_defaults())) ADD_FAILURE() << key;
}

// Every key appears in paper.yaml, on a line with a comment.
TEST(ConfigFiles, PaperYamlNamesAndExplainsEveryKey) {
  const std::string text = test::read_file(config("paper.yaml"));
  for (const Field& f : scenario_fields()) {
    const std::string section = cat({"\n", f.section(), ":\n"});
    const std::size_t sec = text.find(section);
    ASSERT_NE(sec, std::string::npos) << f.section();
    const std::size_t at = text.find(cat({"\n  ", f.name(), ":"}), sec);
    ASSERT_NE(at, std::string::npos) << f.key;
    const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find('#'), std::string::npos) << line;
  }
}

// The plane configs: valid, in the plane, and each what its name says.
TEST(ConfigFiles, PlaneConfigsAreValid) {
  for (const char* name : {"paper_plane.yaml", "paper_plane_gust.yaml",
                           "paper_plane_collision.yaml", "paper_plane_variance.yaml"}) {
    const Scenario s = load_scenario_file(config(name));
    EXPECT_TRUE(validate(s).empty()) << name;
    EXPECT_EQ(s.geometry.dims, 2) << name;
    EXPECT_EQ(s.geometry.y_max - s.geometry.y_min, 300.0) << name;
    EXPECT_EQ(s.users.center_y, 150.0) << name;
    EXPECT_EQ(s.initial.mean_y, 150.0) << name;
  }
  EXPECT_EQ(load_scenario_file(config("paper_plane_gust.yaml")).costs.congestion, Congestion::gust);
  EXPECT_EQ(load_scenario_file(config("paper_plane_collision.yaml")).costs.congestion,
            Congestion::collision);
  EXPECT_DOUBLE_EQ(load_scenario_file(config("paper_plane_variance.yaml")).initial.std,
                   std::pow(30.0, 0.25));
}

TEST(ConfigFiles, QuickYamlIsValidAndSmall) {
  const Scenario s = load_scenario_file(config("quick.yaml"));  // throws when invalid
  EXPECT_TRUE(validate(s).empty());
  EXPECT_EQ(s.geometry.num_uavs, 20);
  EXPECT_EQ(s.geometry.x_max - s.geometry.x_min, 100.0);
  EXPECT_EQ(s.horizon, 10.0);
  EXPECT_EQ(s.mfg.dx, 0.5);
  EXPECT_EQ(s.mfg.dt, 0.05);
  EXPECT_EQ(s.sim.replications, 8);
  EXPECT_EQ(s.sim.collision_every, 1);
  // The paper's physics is unchanged.
  EXPECT_EQ(s.mfg.gamma, paper_defaults().mfg.gamma);
  EXPECT_EQ(s.wind.mean_x, paper_defaults().wind.mean_x);
}

}  // namespace
}  // namespace mfswarm
