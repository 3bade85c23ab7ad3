// Agents of a typed game (users.types, docs/types.md): a UAV's type is its user's, and the types'
// counts follow their shares within binomial bands.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/rng.hpp"
#include "mfswarm/sim/swarm_state.hpp"
#include "support/test_support.hpp"
#include "types_fixture.hpp"

namespace mfswarm {
namespace {

using test::light_two_hotspots;

TEST(SimTypes, EachUavHasItsUsersTypeInItsShare) {
  Scenario s =
      light_two_hotspots({"users.hotspots=[{center_x: 75, extent: 30, share: 0.3}, "
                          "{center_x: 225, extent: 30, share: 0.7}]"});
  const int n = 20000;
  s.geometry.num_uavs = n;
  SwarmState st;
  st.resize(n, 1);
  const Rng rng(5, 0);
  init_swarm(s, rng, st);
  UserLinks users;
  init_users(s, rng, st, users);
  ASSERT_EQ(users.type.size(), static_cast<size_t>(n));
  int ones = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(users.type[i], users.x[i] < 150.0 ? 0 : 1) << i;  // the hotspot the user is in
    ones += users.type[i];
  }
  const double p = 0.7, band = 4.0 * std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(static_cast<double>(ones) / n, p, band);
}

}  // namespace
}  // namespace mfswarm
