// users.types in YAML: the partition of the users into types, and every bad combination an
// InputError naming the key, the file and the line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config_problems.hpp"
#include "mfswarm/config/load.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

using test::only;

const char* kTwoHotspots =
    "users:\n"
    "  hotspots:\n"
    "    - {center_x: 75, extent: 30, share: 0.25}\n"
    "    - {center_x: 225, extent: 30, share: 0.75}\n";

TEST(ConfigTypes, HotspotTypesAreTheHotspotsWithTheirShares) {
  Scenario s = load_scenario_string(std::string(kTwoHotspots) + "  types: hotspot\n", "t.yaml");
  const TypePartition p = type_partition(s);
  ASSERT_EQ(p.count(), 2);
  EXPECT_EQ(p.mass[0], 0.25);
  EXPECT_EQ(p.mass[1], 0.75);
  EXPECT_EQ(p.type_of(1, 80.0), 1);  // a user's type is its hotspot, wherever it stands
}

TEST(ConfigTypes, BinsHoldEqualUserMassAlongX) {
  // The shorthand: users uniform on [120, 180] m; four bins of 15 m.
  Scenario s = load_scenario_string("users:\n  types: bins\n  type_count: 4\n", "t.yaml");
  const TypePartition p = type_partition(s);
  ASSERT_EQ(p.count(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(p.mass[k], 0.25, 1e-12);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(p.edges[k], 120.0 + 15.0 * k, 1e-3) << k;
  EXPECT_EQ(p.type_of(-1, 121.0), 0);
  EXPECT_EQ(p.type_of(-1, 179.0), 3);
  EXPECT_EQ(p.type_of(0, 150.5), 2);
}

TEST(ConfigTypes, HotspotWithoutHotspotsNamesUsersTypes) {
  const std::string e = only(test::problems_of("users:\n  types: hotspot\n", {}, "t.yaml"));
  EXPECT_NE(e.find("t.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("users.types: value hotspot"), std::string::npos) << e;
  EXPECT_NE(e.find("list the hotspots"), std::string::npos) << e;
}

TEST(ConfigTypes, TypeCountBelowOneIsOutOfRange) {
  const std::string e =
      only(test::problems_of("users:\n  types: bins\n  type_count: 0\n", {}, "t.yaml"));
  EXPECT_NE(e.find("t.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("users.type_count: value 0 is out of range"), std::string::npos) << e;
}

TEST(ConfigTypes, MoreBinsThanTheGridResolvesNameTheCount) {
  // 60 m of users in 200 bins: 0.3 m each, below the 0.5 m cell.
  const std::string e =
      only(test::problems_of("users:\n  types: bins\n  type_count: 200\n", {}, "t.yaml"));
  EXPECT_NE(e.find("users.type_count"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot resolve the types"), std::string::npos) << e;
}

TEST(ConfigTypes, BinsWithoutSpreadAreRefused) {
  const std::string e =
      only(test::problems_of("users:\n  extent: 0\n  types: bins\n", {}, "t.yaml"));
  EXPECT_NE(e.find("users.types: value bins"), std::string::npos) << e;
  EXPECT_NE(e.find("no spread along x"), std::string::npos) << e;
}

TEST(ConfigTypes, SortedPairingWithTypesIsRefused) {
  const std::string e = only(test::problems_of(
      std::string(kTwoHotspots) + "  types: hotspot\n  pairing: sorted\n", {}, "t.yaml"));
  EXPECT_NE(e.find("users.pairing"), std::string::npos) << e;
  EXPECT_NE(e.find("use random"), std::string::npos) << e;
}

}  // namespace
}  // namespace mfswarm
