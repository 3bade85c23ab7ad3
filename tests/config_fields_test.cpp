// The field table: complete (one row per struct member), consistent, and its accessors distinct.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace {

// Number of members of an aggregate: the most initialisers T{...} accepts. Each struct of
// scenario.hpp holds only scalars (Users also its layout: a vector and a struct), so there is no
// brace elision to confuse the count.
struct AnyValue {
  template <class T>
  operator T() const;  // declared only: used in unevaluated requires-expressions
};
template <class T, class... A>
constexpr std::size_t member_count() {
  if constexpr (requires { T{std::declval<A>()..., AnyValue{}}; })
    return member_count<T, A..., AnyValue>();
  else
    return sizeof...(A);
}

std::size_t rows_of(std::string_view section) {
  std::size_t n = 0;
  for (const Field& f : scenario_fields()) n += f.section() == section;
  return n;
}

TEST(ConfigFields, EveryMemberHasExactlyOneRow) {
  EXPECT_EQ(rows_of("geometry"), member_count<Geometry>());
  // users.hotspots and users.map are the layout, read apart from the table (config/users.cpp).
  EXPECT_EQ(rows_of("users") + 2, member_count<Users>());
  EXPECT_EQ(rows_of("initial"), member_count<InitialDensity>());
  EXPECT_EQ(rows_of("wind"), member_count<Wind>());
  EXPECT_EQ(rows_of("channel"), member_count<Channel>());
  EXPECT_EQ(rows_of("costs"), member_count<Costs>());
  EXPECT_EQ(rows_of("airframe"), member_count<AirframeSpec>());
  EXPECT_EQ(rows_of("time"), 1u);  // Scenario::horizon
  EXPECT_EQ(rows_of("mfg"), member_count<Mfg>());
  EXPECT_EQ(rows_of("sim"), member_count<Sim>());
  EXPECT_EQ(rows_of("output"), member_count<Output>());
  EXPECT_EQ(scenario_fields().size(), 93u);
}

TEST(ConfigFields, KeysAreUniqueAndSectionsComeInCanonicalOrder) {
  std::set<std::string_view> keys;
  for (const Field& f : scenario_fields()) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    EXPECT_EQ(find_field(f.key), &f);
    EXPECT_FALSE(f.unit.empty()) << f.key;
    EXPECT_FALSE(f.description.empty()) << f.key;
  }
  const std::vector<std::string_view> expected{"geometry", "users", "initial",  "wind",
                                               "channel",  "costs", "airframe", "time",
                                               "mfg",      "sim",   "output"};
  EXPECT_EQ(scenario_sections(), expected);  // each section once: its rows are contiguous
  EXPECT_EQ(find_field("mfg.gama"), nullptr);
}

TEST(ConfigFields, EnumerationsAreSpelledAsInScenarioHpp) {
  auto names = [](std::string_view key) {
    std::vector<std::string> out;
    for (std::string_view n : find_field(key)->names) out.emplace_back(n);
    return out;
  };
  EXPECT_EQ(names("channel.shadowing"), (std::vector<std::string>{"paper", "3gpp"}));
  EXPECT_EQ(names("sim.collision_engine"),
            (std::vector<std::string>{"fcl", "sort", "brute", "grid", "auto"}));
  EXPECT_EQ(names("mfg.scheme"), (std::vector<std::string>{"upwind", "muscl", "weno5"}));
  EXPECT_EQ(names("channel.consistency"), (std::vector<std::string>{"independent", "spatial"}));
  Scenario s = paper_defaults();
  find_field("channel.shadowing")->set(s, 1.0);
  EXPECT_EQ(s.channel.shadowing, ShadowingModel::tgpp);
  find_field("sim.local_rate")->set(s, 2.0);
  EXPECT_EQ(s.sim.local_rate, LocalRate::instantaneous);
  EXPECT_EQ(find_field("output.per_replication")->type, FieldType::boolean);
  EXPECT_EQ(find_field("sim.seed")->type, FieldType::uint32);
}

// Changing one row's value changes that key only: no two rows reach the same member, and get
// reads what set wrote.
TEST(ConfigFields, EachAccessorReachesItsOwnMember) {
  const Scenario base = paper_defaults();
  for (const Field& f : scenario_fields()) {
    Scenario s = base;
    const double v = f.get(base);
    double changed = v + 1.5;
    if (f.is_integral()) changed = v + 1.0;
    if (f.type == FieldType::enumeration || f.type == FieldType::boolean) {
      if (f.names.size() < 2) continue;  // channel.scenario has one enumerator so far
      changed = std::fmod(v + 1.0, static_cast<double>(f.names.size()));
    }
    f.set(s, changed);
    EXPECT_EQ(f.get(s), changed) << f.key;
    EXPECT_EQ(differing_keys(base, s), std::vector<std::string>{std::string(f.key)});
  }
}

TEST(ConfigFields, ValuesPrintInCanonicalForm) {
  const Field& h = *find_field("geometry.altitude");
  EXPECT_EQ(format_value(h, 300.0), "300.0");
  EXPECT_EQ(format_value(h, 2e7), "2.0e+07");
  EXPECT_EQ(format_value(h, 0.1), "0.1");
  EXPECT_EQ(format_value(h, -3.0), "-3.0");
  EXPECT_EQ(format_value(h, 1e-6), "1.0e-06");
  EXPECT_EQ(format_value(h, std::sqrt(30.0)), "5.477225575051661");
  EXPECT_EQ(format_value(h, 0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_value(*find_field("sim.seed"), 4294967295.0), "4294967295");
  EXPECT_EQ(format_value(*find_field("channel.shadowing"), 1.0), "3gpp");
  EXPECT_EQ(format_value(*find_field("output.per_replication"), 0.0), "false");
}

TEST(ConfigFields, RangesDescribeThemselves) {
  EXPECT_EQ(find_field("mfg.beta")->range.str(false), "(0, 0.5]");
  EXPECT_EQ(find_field("mfg.gamma")->range.str(false), "> 0");
  EXPECT_EQ(find_field("users.extent")->range.str(false), ">= 0");
  EXPECT_EQ(find_field("geometry.x_min")->range.str(false), "any finite number");
  EXPECT_EQ(find_field("geometry.dims")->range.str(true), "1..2");
  EXPECT_TRUE(find_field("mfg.beta")->range.contains(0.5));
  EXPECT_FALSE(find_field("mfg.beta")->range.contains(0.0));
  EXPECT_FALSE(find_field("geometry.x_min")->range.contains(NAN));
}

}  // namespace
}  // namespace mfswarm
