// The value-list parser of --values, --height and --d2d: comma lists and start:stop:step ranges.
#include <gtest/gtest.h>

#include "mfswarm/core/error.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm {
namespace {

TEST(ValueList, RangesIncludeTheirStopAndPrintCleanly) {
  const std::vector<std::string> v = study::expand_values("--values", {"0:1:0.1"});
  ASSERT_EQ(v.size(), 11u);
  EXPECT_EQ(v[3], "0.3");
  EXPECT_EQ(v.back(), "1");
  EXPECT_EQ(study::expand_values("--values", {"0:0.3:0.1"}).size(), 4u);
  EXPECT_EQ(study::expand_values("--values", {"1, 2:4:1"}),
            (std::vector<std::string>{"1", "2", "3", "4"}));
}

// Found by fuzz_value_list: a step that vanishes against start (2 + 1e-62 == 2) looped for ever.
TEST(ValueList, AStepBelowTheResolutionOfStartEnds) {
  EXPECT_EQ(study::expand_values("--values", {"2:2:1e-62"}), (std::vector<std::string>{"2"}));
  EXPECT_THROW(study::expand_values("--values", {"2:3:1e-62"}), InputError);  // too many values
}

}  // namespace
}  // namespace mfswarm
