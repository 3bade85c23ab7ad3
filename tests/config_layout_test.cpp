// The user layout in YAML: users.hotspots and users.map load, dump and read back; every bad layout
// is an InputError that names the key, the file and the line (of the config, or of the CSV map).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config_problems.hpp"
#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::only;

// The problems of loading `yaml` from a file named `source`.
std::vector<Problem> layout_problems(const std::string& yaml,
                                     const std::string& source = "t.yaml") {
  return test::problems_of(yaml, {}, source);
}

const char* kTwo =
    "geometry:\n"
    "  dims: 2\n"
    "users:\n"
    "  hotspots:\n"
    "    - {center_x: 80, center_y: 100, shape: uniform, extent: 40, share: 0.25}\n"
    "    - {center_x: 220, center_y: 200, shape: gaussian, std: 10, share: 0.75}\n";

}  // namespace

TEST(ConfigLayout, HotspotsLoadDumpAndReadBack) {
  const Scenario s = load_scenario_string(kTwo, "t.yaml");
  ASSERT_EQ(s.users.hotspots.size(), 2u);
  EXPECT_EQ(s.users.hotspots[1].shape, HotspotShape::gaussian);
  EXPECT_EQ(s.users.hotspots[1].size, 10.0);
  EXPECT_EQ(s.users.hotspots[0].share, 0.25);
  const std::string dump = dump_yaml(s);
  EXPECT_NE(dump.find("hotspots:"), std::string::npos) << dump;
  const Scenario back = load_scenario_string(dump, "dump");
  EXPECT_TRUE(differing_keys(s, back).empty());
  EXPECT_EQ(differing_keys(s, paper_defaults()).size(), 2u);  // geometry.dims, users.layout
  // The shorthand's dump has no layout lines: configs without a layout dump as before.
  EXPECT_EQ(dump_yaml(paper_defaults()).find("hotspots"), std::string::npos);
  EXPECT_EQ(user_hotspots(paper_defaults().users).size(), 1u);
}

TEST(ConfigLayout, OneHotspotNeedsNoShare) {
  const Scenario s = load_scenario_string(
      "users:\n  hotspots:\n    - {center_x: 150, shape: gaussian, std: 5}\n", "t.yaml");
  ASSERT_EQ(s.users.hotspots.size(), 1u);
  EXPECT_EQ(s.users.hotspots[0].share, 1.0);
}

TEST(ConfigLayout, SharesMustSumToOne) {
  const std::string e =
      only(layout_problems("users:\n  hotspots:\n    - {center_x: 100, extent: 10, share: 0.5}\n"
                           "    - {center_x: 200, extent: 10, share: 0.4}\n"));
  EXPECT_NE(e.find("t.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("users.hotspots: the hotspots' shares sum to 0.9"), std::string::npos) << e;
}

TEST(ConfigLayout, HotspotOutsideTheDomainNamesItsCentre) {
  const std::string e =
      only(layout_problems("users:\n  hotspots:\n    - {center_x: 100, extent: 10, share: 0.5}\n"
                           "    - {center_x: 290, extent: 30, share: 0.5}\n"));
  EXPECT_NE(e.find("t.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("users.hotspots[1].center_x: hotspot 1 spans x in [275, 305] m"),
            std::string::npos)
      << e;
}

TEST(ConfigLayout, GaussianSupportMustFitTheDomain) {
  const std::string e = only(
      layout_problems("users:\n  hotspots:\n    - {center_x: 100, shape: gaussian, std: 30}\n"));
  EXPECT_NE(e.find("users.hotspots[0].center_x"), std::string::npos) << e;
  EXPECT_NE(e.find("4 std"), std::string::npos) << e;
}

TEST(ConfigLayout, NegativeSizeAndUnknownKeysAndWrongShapeKey) {
  EXPECT_NE(only(layout_problems("users:\n  hotspots:\n    - {center_x: 100, extent: -5}\n"))
                .find("t.yaml:3:31: users.hotspots[0].extent: value -5 is out of range"),
            std::string::npos);
  EXPECT_NE(
      only(layout_problems("users:\n  hotspots:\n    - {center_x: 100, extent: 5, colour: 1}\n"))
          .find("users.hotspots[0].colour: unknown hotspot key"),
      std::string::npos);
  EXPECT_NE(only(layout_problems("users:\n  hotspots:\n    - {center_x: 100, shape: gaussian, "
                                 "extent: 5}\n"))
                .find("users.hotspots[0].extent: a gaussian hotspot takes std"),
            std::string::npos);
  EXPECT_NE(only(layout_problems("users:\n  hotspots: []\n"))
                .find("users.hotspots: expected a "
                      "non-empty list"),
            std::string::npos);
}

TEST(ConfigLayout, ShorthandKeysBesideAListAreAnError) {
  const std::string e = only(
      layout_problems("users:\n  extent: 20\n  hotspots:\n    - {center_x: 100, extent: 5}\n"));
  EXPECT_NE(e.find("t.yaml:2:11: users.extent: describes the one-hotspot shorthand"),
            std::string::npos)
      << e;
}

TEST(ConfigLayout, HotspotsFromTheCommandLine) {
  const Scenario s =
      load_scenario_string("", "t.yaml",
                           {"users.hotspots=[{center_x: 100, extent: 5, share: 0.5}, "
                            "{center_x: 200, extent: 5, share: 0.5}]"});
  EXPECT_EQ(s.users.hotspots.size(), 2u);
}

TEST(ConfigLayout, MapLoadsRelativeToTheConfigAndNormalises) {
  test::TempDir dir;
  test::write_file(dir / "m.csv", "# users per cell\n1, 3\n0, 4\n");
  const std::string cfg = (dir / "c.yaml").string();
  const Scenario s = load_scenario_string("geometry:\n  dims: 2\nusers:\n  map: m.csv\n", cfg);
  EXPECT_EQ(s.users.map.rows, 2);
  EXPECT_EQ(s.users.map.cols, 2);
  EXPECT_EQ(s.users.map.weight, (std::vector<double>{0.125, 0.375, 0.0, 0.5}));
  EXPECT_EQ(s.users.map.file, (dir / "m.csv").lexically_normal().string());
  EXPECT_TRUE(user_hotspots(s.users).empty());
  EXPECT_NE(dump_yaml(s).find("map: '" + s.users.map.file + "'"), std::string::npos);
  EXPECT_TRUE(differing_keys(load_scenario_string(dump_yaml(s), cfg), s).empty());
}

TEST(ConfigLayout, BadMapsNameTheFileAndLine) {
  test::TempDir dir;
  const std::string cfg = (dir / "c.yaml").string();
  const std::string yaml = "geometry:\n  dims: 2\nusers:\n  map: m.csv\n";
  const std::string csv = (dir / "m.csv").lexically_normal().string();
  // Missing: the config's line.
  std::string e = only(layout_problems(yaml, cfg));
  EXPECT_NE(e.find(cfg + ":4:3: users.map: cannot open the user map"), std::string::npos) << e;
  // Ragged, negative, NaN, not a number: the CSV's own line and column.
  test::write_file(dir / "m.csv", "1, 2\n3\n");
  e = only(layout_problems(yaml, cfg));
  EXPECT_NE(e.find(csv + ":2:1: users.map: this row has 1 values"), std::string::npos) << e;
  test::write_file(dir / "m.csv", "1, 2\n3, -1\n");
  e = only(layout_problems(yaml, cfg));
  EXPECT_NE(e.find(csv + ":2:4: users.map: value -1 is not a finite density"), std::string::npos)
      << e;
  test::write_file(dir / "m.csv", "1, nan\n");
  EXPECT_NE(only(layout_problems(yaml, cfg)).find(csv + ":1:4: users.map: value nan"),
            std::string::npos);
  test::write_file(dir / "m.csv", "1, x\n");
  EXPECT_NE(only(layout_problems(yaml, cfg)).find("'x' is not a number"), std::string::npos);
  test::write_file(dir / "m.csv", "0, 0\n");
  EXPECT_NE(only(layout_problems(yaml, cfg)).find("every density"), std::string::npos);
  // Not a regular file (a folder, a device): refused before reading.
  for (const char* odd : {"/dev/zero", "."}) {
    e = only(
        layout_problems("geometry:\n  dims: 2\nusers:\n  map: " + std::string(odd) + "\n", cfg));
    EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
  }
  // On the line the map is one column.
  test::write_file(dir / "m.csv", "1, 2\n");
  e = only(layout_problems("users:\n  map: m.csv\n", cfg));
  EXPECT_NE(e.find("users.map: the map"), std::string::npos) << e;
  EXPECT_NE(e.find("one column"), std::string::npos) << e;
  // A map and hotspots together.
  test::write_file(dir / "m.csv", "1\n2\n");
  e = only(layout_problems("users:\n  map: m.csv\n  hotspots:\n    - {center_x: 100, extent: 5}\n",
                           cfg));
  EXPECT_NE(e.find("give users.hotspots or users.map, not both"), std::string::npos) << e;
}

}  // namespace mfswarm
