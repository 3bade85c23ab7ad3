// A sweep's definition (study/sweep_spec.hpp): the sweep: block, its errors and its points, the
// matched (`match:`) variants among them, and a grid's cells (study/sweep_grid.hpp).
#include <gtest/gtest.h>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/sweep_grid.hpp"
#include "mfswarm/study/sweep_spec.hpp"
#include "study_match_block.hpp"

namespace mfswarm {
namespace {

TEST(SweepMatch, ExpandsOnePointPerMatchedPoint) {
  const study::SweepSpec spec =
      study::parse_sweep_block(test::match_block("      range: 0.01:1000\n"), "s.yaml");
  Scenario base = paper_defaults();
  base.costs.congestion = Congestion::gust;
  const std::vector<study::SweepPoint> points = study::expand(spec, base);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[2].name, "002_gust_matched_mfg.gamma=1");
  ASSERT_TRUE(points[3].match.has_value());
  EXPECT_EQ(points[3].match->reference, "001_gust_mfg.gamma=10");
  EXPECT_EQ(points[3].match->reference_scenario.mfg.gamma, 10.0);
  EXPECT_EQ(points[3].match->reference_scenario.costs.w_e, base.costs.w_e);
  EXPECT_EQ(points[3].scenario.costs.w_e, 0.0);
  EXPECT_TRUE(points[3].baseline);
  EXPECT_EQ(points[3].match->request.key, "mfg.gamma");
  EXPECT_EQ(points[3].match->request.lo, 0.01);
  EXPECT_EQ(points[3].match->request.hi, 1000.0);
  EXPECT_FALSE(points[1].match.has_value());
  EXPECT_NE(spec.yaml().find("match: gust\n    range: 0.01:1000"), std::string::npos)
      << spec.yaml();
}

TEST(SweepMatch, FindsItsReferenceBeyondAThousandPoints) {
  // 600 values x (gust_matched, gust): the gust points are numbered 600 .. 1199, so a matched
  // point's reference has an index of three digits or four.
  study::SweepSpec spec;
  spec.key = "mfg.gamma";
  for (int k = 1; k <= 600; ++k) spec.values.push_back(std::to_string(k));
  spec.variants = {{"gust_matched", {"costs.w_e=0"}, {}, {}}, {"gust", {}, {}, {}}};
  spec.variants[0].match = "gust";
  spec.variants[0].range = "0.01:1000";
  Scenario base = paper_defaults();
  base.costs.congestion = Congestion::gust;
  const std::vector<study::SweepPoint> points = study::expand(spec, base);
  ASSERT_EQ(points.size(), 1200u);
  EXPECT_EQ(points[1000].name, "1000_gust_mfg.gamma=401");
  ASSERT_TRUE(points[400].match.has_value());
  EXPECT_EQ(points[0].match->reference, "600_gust_mfg.gamma=1");
  EXPECT_EQ(points[400].match->reference, "1000_gust_mfg.gamma=401");
  EXPECT_EQ(points[599].match->reference, "1199_gust_mfg.gamma=600");
}

TEST(SweepMatch, TakesTheMatchedVariantsOwnValues) {
  const study::SweepSpec spec = study::parse_sweep_block(
      "sweep:\n  key: mfg.gamma\n  variants:\n    - name: a\n      values: [2, 3]\n"
      "    - name: b\n      set: {costs.w_e: 0}\n      match: a\n      key: costs.w_f\n"
      "      range: 0.1:10\n      metric: time_below\n",
      "s.yaml");
  const std::vector<study::SweepPoint> points = study::expand(spec, paper_defaults());
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[3].name, "003_b_mfg.gamma=3");
  EXPECT_EQ(points[3].match->reference, "001_a_mfg.gamma=3");
  EXPECT_EQ(points[3].match->request.key, "costs.w_f");
  EXPECT_EQ(points[3].match->request.metric.metric, study::Metric::time_below);
}

// Found by fuzz_config_yaml: `sweep:#...` is a scalar, whose ["sweep"] threw a yaml-cpp error
// instead of an InputError.
TEST(SweepSpec, ASweepLineThatIsAScalarIsAnInputError) {
  EXPECT_THROW(study::parse_sweep_block("sweep:# a comment without its space\n", "s.yaml"),
               InputError);
  EXPECT_THROW(study::parse_sweep_block("- sweep\n", "s.yaml"), InputError);
}

// Found by fuzz_config_yaml: `variants:` given as a map was iterated as a list, and yaml-cpp threw
// InvalidNode on its items instead of the InputError that names sweep.variants.
TEST(SweepSpec, VariantsThatAreAMapAreAnInputError) {
  try {
    study::parse_sweep_block("sweep:\n  key: mfg.gamma\n  values: [1]\n  variants: {a: 1}\n",
                             "s.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.variants"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:4"), std::string::npos) << e.what();
  }
}

TEST(SweepMatch, BadMatchesNameTheVariant) {
  auto problems = [](const std::string& block) {
    try {
      study::parse_sweep_block(block, "s.yaml");
    } catch (const InputError& e) {
      std::string all;
      for (const Problem& p : e.problems()) all += p.str() + "\n";
      return all;
    }
    return std::string("no error");
  };
  EXPECT_NE(problems(test::match_block("")).find("range"), std::string::npos);
  EXPECT_NE(problems(test::match_block("      range: 10:1\n")).find("0 < lo < hi"),
            std::string::npos);
  EXPECT_NE(problems(test::match_block("      range: 1:10\n      metric: nope\n"))
                .find("unknown metric 'nope'"),
            std::string::npos);
  EXPECT_NE(
      problems(test::match_block("      range: 1:10\n      values: [1]\n")).find("drop values"),
      std::string::npos);
  std::string other = test::match_block("      range: 1:10\n");
  other.replace(other.find("match: gust"), 11, "match: gusty");
  EXPECT_NE(problems(other).find("'gusty' is not the name of another variant"), std::string::npos);
}

// sweep.key crossed with sweep.grid, and a matched variant: one matched point per cell of the
// variant it matches, with that cell's grid values.
TEST(SweepGrid, ExpandsEveryCellAndMatchesEachCell) {
  const study::SweepSpec spec = study::parse_sweep_block(
      "sweep:\n  key: mfg.gamma\n  values: [1, 10]\n  grid:\n"
      "    channel.scenario: [umi_av, uma_av]\n  variants:\n    - name: gust\n"
      "    - name: gust_matched\n      set: {costs.w_e: 0}\n      match: gust\n"
      "      range: 0.01:1000\n",
      "s.yaml");
  EXPECT_NE(spec.yaml().find("values: [1, 10]\ngrid:\n  channel.scenario: [umi_av, uma_av]\n"),
            std::string::npos)
      << spec.yaml();
  Scenario base = paper_defaults();
  base.costs.congestion = Congestion::gust;
  const std::vector<study::SweepPoint> points = study::expand(spec, base);
  ASSERT_EQ(points.size(), 8u);
  EXPECT_EQ(points[1].name, "001_gust_mfg.gamma=1,channel.scenario=uma_av");
  EXPECT_EQ(points[1].key, "mfg.gamma");
  EXPECT_EQ(points[1].value, "1");
  EXPECT_EQ(points[1].scenario.channel.scenario, ChannelScenario::uma_av);
  const study::SweepPoint& m = points[7];
  EXPECT_EQ(m.name, "007_gust_matched_mfg.gamma=10,channel.scenario=uma_av");
  ASSERT_TRUE(m.match.has_value());
  EXPECT_EQ(m.match->reference, "003_gust_mfg.gamma=10,channel.scenario=uma_av");
  EXPECT_EQ(m.match->reference_scenario.mfg.gamma, 10.0);
  EXPECT_EQ(m.scenario.channel.scenario, ChannelScenario::uma_av);  // the cell's grid value
  EXPECT_EQ(m.overrides, (std::vector<std::string>{"costs.w_e=0", "channel.scenario=uma_av"}));

  const io::SweepGrid grid = study::sweep_grid(spec, points);
  ASSERT_EQ(grid.axes.size(), 2u);
  EXPECT_EQ(grid.axes[0].numbers, (std::vector<double>{1, 10}));
  EXPECT_EQ(grid.axes[1].units, "none");
  EXPECT_EQ(grid.point_index, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

// A grid alone: its first key names the points, as sweep.key does for a one-key sweep.
TEST(SweepGrid, AGridAloneSweepsItsCells) {
  const study::SweepSpec spec = study::parse_sweep_block(
      "sweep:\n  grid:\n    mfg.gamma: [0.1, 1]\n    costs.w_e: [0, 1]\n", "s.yaml");
  const std::vector<study::SweepPoint> points = study::expand(spec, paper_defaults());
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[2].name, "002_default_mfg.gamma=1,costs.w_e=0");
  EXPECT_TRUE(points[2].baseline);
  EXPECT_EQ(spec.keys(), (std::vector<std::string>{"mfg.gamma", "costs.w_e"}));
}

}  // namespace
}  // namespace mfswarm
