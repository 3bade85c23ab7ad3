// The reliability metrics of a collision-fraction series (study/reliability.hpp).
#include <gtest/gtest.h>

#include <limits>

#include "mfswarm/core/error.hpp"
#include "mfswarm/study/reliability.hpp"

namespace mfswarm {
namespace {

TEST(Reliability, MetricsOfAKnownSeries) {
  using study::Metric;
  using study::MetricSpec;
  const UniformAxis t{0.0, 1.0, 5};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double c[5] = {0.3, 0.25, nan, 0.1, 0.05};  // sample 2 not counted
  EXPECT_DOUBLE_EQ(study::metric_of_series(c, t, {Metric::time_avg_collision_fraction, 0.2}),
                   0.7 / 4);
  EXPECT_DOUBLE_EQ(study::metric_of_series(c, t, {Metric::final_collision_fraction, 0.2}), 0.05);
  // Last down-crossing of 0.2 between t = 1 (0.25) and the next counted sample t = 3 (0.1).
  EXPECT_DOUBLE_EQ(study::metric_of_series(c, t, {Metric::time_below, 0.2}), 1.0 + 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(study::metric_of_series(c, t, {Metric::time_below, 0.5}), 0.0);   // below at 0
  EXPECT_DOUBLE_EQ(study::metric_of_series(c, t, {Metric::time_below, 0.01}), 4.0);  // capped at T
  EXPECT_THROW(study::parse_metric("--target", "nope"), InputError);
}

}  // namespace
}  // namespace mfswarm
