// The batch sampler of `table` control (PolicySampler::velocities) against the per-UAV one
// (PolicySampler::velocity), bit for bit, on the line and in the plane, at times and positions
// inside, on the edges of, and outside the table (clamped), NaN included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mfswarm/policy/sampler.hpp"

namespace mfswarm {
namespace {

PolicyTable random_table(int dims, std::mt19937_64& gen) {
  PolicyTable t;
  t.dims = dims;
  t.time = {0.0, 0.05, 41};
  t.space[0] = {0.25, 0.5, 37};
  if (dims == 2) t.space[1] = {1.0, 2.0, 23};
  std::normal_distribution<double> v(0.0, 1.0);
  t.velocity.resize(static_cast<std::size_t>(t.time.size) * t.cells() * dims);
  for (double& x : t.velocity) x = v(gen);
  return t;
}

}  // namespace

TEST(PolicySampler, BatchVelocitiesEqualThePerUavOnesBitForBit) {
  std::mt19937_64 gen(7);
  for (int dims : {1, 2}) {
    const PolicyTable table = random_table(dims, gen);
    const PolicySampler sampler(table);
    std::uniform_real_distribution<double> pos(-5.0, 55.0);  // beyond both edges
    const int n = 1000;
    std::vector<double> x(n), y(n), vx(n), vy(n);
    for (int i = 0; i < n; ++i) x[i] = pos(gen), y[i] = pos(gen);
    x[0] = table.space[0].front(), x[1] = table.space[0].back(), x[2] = NAN;
    y[3] = table.space[1].back(), y[4] = NAN;
    for (double t : {0.0, 0.0123, 1.0, 1.999, 2.0, 2.5, -1.0}) {
      sampler.velocities(t, x.data(), y.data(), n, vx.data(), vy.data());
      for (int i = 0; i < n; ++i) {
        const double z[2] = {x[i], y[i]};
        double v[2] = {0.0, 0.0};
        sampler.velocity(t, z, v);
        // EXPECT_EQ on doubles: the same bits (both NaN-free: NaN positions clamp to the edge).
        ASSERT_EQ(vx[i], v[0]) << "dims " << dims << " t " << t << " i " << i;
        if (dims == 2) {
          ASSERT_EQ(vy[i], v[1]) << "dims " << dims << " t " << t << " i " << i;
        }
      }
    }
  }
}

// A typed table: the batch sampler with each UAV's type equals that type's per-UAV sampler.
TEST(PolicySampler, TypedBatchVelocitiesEqualEachTypesSamplerBitForBit) {
  std::mt19937_64 gen(11);
  for (int dims : {1, 2}) {
    PolicyTable table = random_table(dims, gen);
    for (int k = 0; k < 3; ++k)
      table.types.push_back({"", "", 1.0 / 3.0, random_table(dims, gen).velocity, {}, {}, {}, {}});
    const PolicySampler sampler(table);
    std::uniform_real_distribution<double> pos(-5.0, 55.0);
    const int n = 500;
    std::vector<double> x(n), y(n), vx(n), vy(n);
    std::vector<int> type(n);
    for (int i = 0; i < n; ++i)
      x[i] = pos(gen), y[i] = pos(gen), type[i] = static_cast<int>(gen() % 3);
    for (double t : {0.0, 0.7, 2.0}) {
      sampler.velocities(t, x.data(), y.data(), n, vx.data(), vy.data(), type.data());
      for (int i = 0; i < n; ++i) {
        const double z[2] = {x[i], y[i]};
        double v[2] = {0.0, 0.0};
        PolicySampler(table, type[i]).velocity(t, z, v);
        ASSERT_EQ(vx[i], v[0]) << "dims " << dims << " i " << i;
        if (dims == 2) {
          ASSERT_EQ(vy[i], v[1]) << "dims " << dims << " i " << i;
        }
      }
    }
  }
}

}  // namespace mfswarm
