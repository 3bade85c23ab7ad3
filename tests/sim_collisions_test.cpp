// Every collision engine against the O(N^2) brute-force twin on many layouts: dense, sparse,
// exactly at d_s, partly outside the domain, on the line and in the plane, over several moves (the
// FCL manager and the sort order persist across calls).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "mfswarm/sim/collisions.hpp"

namespace mfswarm {
namespace {

// The fast engines of `dims` dimensions (sort counts on the line only); FCL lists every pair, so
// the large crowds leave it out.
std::vector<CollisionEngine> engines_for(int dims, bool with_fcl = true) {
  std::vector<CollisionEngine> e;
  if (with_fcl) e.push_back(CollisionEngine::fcl);
  if (dims == 1) e.push_back(CollisionEngine::sort);
  e.push_back(CollisionEngine::grid);
  return e;
}

CollisionDomain domain(int dims, double lx, double ly) {
  CollisionDomain d;
  d.dims = dims;
  d.x_min = 0.0;
  d.x_max = lx;
  d.y_min = 0.0;
  d.y_max = ly;
  d.altitude = 300.0;
  d.safety_distance = 2.5;
  return d;
}

// Checks every engine against brute force on `moves` successive layouts: the first is uniform
// in [lo, hi] per axis, each next one moves every UAV by a normal step of std `jitter`.
void check_engines(const CollisionDomain& d, int n, double lo, double hi, double jitter, int moves,
                   unsigned seed, SlabPool* pool = nullptr, bool with_fcl = true) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> ux(lo, hi);
  std::normal_distribution<double> step(0.0, jitter);
  std::vector<double> x(n), y(n, 0.0);
  for (int i = 0; i < n; ++i) {
    x[i] = ux(gen);
    if (d.dims == 2) y[i] = ux(gen);
  }
  std::vector<std::unique_ptr<CollisionCounter>> engines;
  for (CollisionEngine e : engines_for(d.dims, with_fcl)) {
    engines.push_back(make_collision_counter(e, d, n));
    engines.back()->set_pool(pool);
  }
  std::vector<std::uint8_t> want(n), got(n);
  std::vector<int> order(n);
  for (int m = 0; m < moves; ++m) {
    const CollisionCount ref = count_pairs_brute(d, n, x.data(), y.data(), want.data());
    for (auto& e : engines) {
      const CollisionCount c = e->count(x.data(), y.data(), got.data());
      ASSERT_EQ(c.pairs, ref.pairs) << e->name() << " move " << m;
      ASSERT_EQ(c.uavs_in_collision, ref.uavs_in_collision) << e->name();
      ASSERT_EQ(got, want) << e->name();
      ASSERT_EQ(c.min_pair_distance, ref.min_pair_distance) << e->name();
      if (!std::isnan(c.min_distance)) {
        ASSERT_EQ(c.min_distance, closest_pair_distance(d.dims, n, x.data(), y.data(), order))
            << e->name();
      }
    }
    // The closest-pair sweep against the brute-force minimum over all pairs.
    double best = INFINITY;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        best = std::min(best, std::hypot(x[j] - x[i], d.dims == 2 ? y[j] - y[i] : 0.0));
    ASSERT_NEAR(closest_pair_distance(d.dims, n, x.data(), y.data(), order), best, 1e-12 * best);
    if (ref.pairs > 0) {
      ASSERT_NEAR(ref.min_pair_distance, best, 1e-12 * best);
    }
    for (int i = 0; i < n; ++i) {
      x[i] += step(gen);
      if (d.dims == 2) y[i] += step(gen);
    }
  }
}

TEST(SimCollisions, LineDenseAndSparse) {
  check_engines(domain(1, 300, 0), 300, 0, 300, 0.3, 6, 1);      // about 2.5 neighbours per UAV
  check_engines(domain(1, 30000, 0), 400, 0, 30000, 5.0, 6, 2);  // a few pairs
  check_engines(domain(1, 100, 0), 500, 40, 60, 0.1, 4, 3);      // everyone in one crowd
}

TEST(SimCollisions, PlaneDenseAndSparse) {
  check_engines(domain(2, 60, 60), 600, 0, 60, 0.3, 6, 4);
  check_engines(domain(2, 3000, 3000), 500, 0, 3000, 2.0, 6, 5);
  check_engines(domain(2, 100, 100), 400, 45, 55, 0.05, 4, 6);
}

TEST(SimCollisions, PositionsOutsideTheDomainStayExact) {
  // UAVs spilling over every edge: the cell list clamps them into edge cells.
  check_engines(domain(2, 50, 50), 400, -10, 60, 0.5, 4, 7);
  check_engines(domain(1, 50, 0), 200, -20, 70, 0.5, 4, 8);
}

// Checks every engine of the layout's dimension against brute force on one fixed layout.
void check_layout(const CollisionDomain& d, const std::vector<double>& x,
                  const std::vector<double>& y, bool with_fcl = true) {
  const int n = static_cast<int>(x.size());
  std::vector<std::uint8_t> want(n), got(n);
  const CollisionCount ref = count_pairs_brute(d, n, x.data(), y.data(), want.data());
  for (CollisionEngine e : engines_for(d.dims, with_fcl)) {
    auto c = make_collision_counter(e, d, n);
    const CollisionCount k = c->count(x.data(), y.data(), got.data());
    EXPECT_EQ(k.pairs, ref.pairs) << c->name();
    EXPECT_EQ(k.uavs_in_collision, ref.uavs_in_collision) << c->name();
    EXPECT_EQ(got, want) << c->name();
    EXPECT_EQ(k.min_pair_distance, ref.min_pair_distance) << c->name();
  }
}

TEST(SimCollisions, AllUavsAtOnePoint) {
  // N (N - 1) / 2 pairs at distance 0, every UAV flagged; also at a domain corner.
  for (int dims : {1, 2}) {
    const CollisionDomain d = domain(dims, 100, 100);
    for (double at : {37.25, 0.0, 100.0}) {
      const std::vector<double> x(300, at), y(300, dims == 2 ? at : 0.0);
      check_layout(d, x, y);
      std::vector<std::uint8_t> f(300);
      auto c = make_collision_counter(CollisionEngine::automatic, d, 300);
      const CollisionCount k = c->count(x.data(), y.data(), f.data());
      EXPECT_EQ(k.pairs, 300 * 299 / 2);
      EXPECT_EQ(k.min_pair_distance, 0.0);
    }
  }
}

TEST(SimCollisions, TiesAndDomainEdges) {
  // Clusters of equal positions, UAVs exactly on x_min / x_max (and y), spacing d_s among them.
  for (int dims : {1, 2}) {
    const CollisionDomain d = domain(dims, 50, 50);
    std::vector<double> x, y;
    for (double v : {0.0, 0.0, 2.5, 5.0, 5.0, 5.0, 25.0, 47.5, 50.0, 50.0, 49.0}) {
      x.push_back(v);
      y.push_back(dims == 2 ? 50.0 - v : 0.0);
      x.push_back(v);
      y.push_back(dims == 2 ? v : 0.0);
    }
    check_layout(d, x, y);
  }
}

TEST(SimCollisions, SlabsOnTwoThreadsCountAsOne) {
  // More UAVs than one slab, counted on a pool of two threads: a crowd as dense as the paper's
  // flock (~20% of the others within d_s) on the line, and a crowd in the plane.
  SlabPool pool(2);
  check_engines(domain(1, 300, 0), kSlabUavs + 17, 200, 225, 0.05, 2, 11, &pool, false);
  check_engines(domain(2, 300, 300), kSlabUavs + 5, 100, 200, 0.1, 2, 12, &pool, false);
}

TEST(SimCollisions, NonFinitePositionsCollideWithNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // (FCL's tree does not take them: the simulator counts them in `nonfinite`.)
  check_layout(domain(1, 100, 0), {1.0, nan, 2.0, inf, inf, 50.0, -inf, nan},
               std::vector<double>(8), false);
  check_layout(domain(2, 100, 100), {1.0, nan, 2.0, 3.0}, {1.0, 1.0, nan, 1.5}, false);
}

TEST(SimCollisions, AutoKeepsFclForSmallSwarms) {
  EXPECT_EQ(resolve_collision_engine(CollisionEngine::automatic, 1, 100), CollisionEngine::fcl);
  EXPECT_EQ(resolve_collision_engine(CollisionEngine::automatic, 1, kAutoFclMaxUavs + 1),
            CollisionEngine::sort);
  EXPECT_EQ(resolve_collision_engine(CollisionEngine::automatic, 2, kAutoFclMaxUavs + 1),
            CollisionEngine::grid);
  EXPECT_EQ(resolve_collision_engine(CollisionEngine::brute, 2, 5), CollisionEngine::brute);
  const CollisionDomain d = domain(2, 10, 10);
  EXPECT_THROW(make_collision_counter(CollisionEngine::sort, d, 3), std::invalid_argument);
}

TEST(SimCollisions, PairsExactlyAtSafetyDistanceDoNotCollide) {
  // A lattice with spacing exactly d_s = 2.5 (exact in binary), on the line and in the plane, and
  // 3-4-5 triangles of hypotenuse exactly 2.5: no pair collides.
  for (int dims : {1, 2}) {
    const CollisionDomain d = domain(dims, 200, 200);
    std::vector<double> x, y;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < (dims == 2 ? 40 : 1); ++j) {
        x.push_back(2.5 * i);
        y.push_back(dims == 2 ? 2.5 * j : 0.0);
      }
    if (dims == 2) {  // (150, 150) and (151.5, 152): distance sqrt(2.25 + 4) = 2.5
      x.insert(x.end(), {150.0, 151.5});
      y.insert(y.end(), {150.0, 152.0});
    }
    const int n = static_cast<int>(x.size());
    std::vector<std::uint8_t> f(n);
    EXPECT_EQ(count_pairs_brute(d, n, x.data(), y.data(), f.data()).pairs, 0);
    for (CollisionEngine e : engines_for(d.dims)) {
      auto c = make_collision_counter(e, d, n);
      EXPECT_EQ(c->count(x.data(), y.data(), f.data()).pairs, 0) << c->name();
    }
    // Shrunk by one part in 1e12: the lattice neighbours collide.
    for (int k = 0; k < n; ++k) {
      x[k] *= 1.0 - 1e-12;
      y[k] *= 1.0 - 1e-12;
    }
    const CollisionCount ref = count_pairs_brute(d, n, x.data(), y.data(), f.data());
    EXPECT_GE(ref.pairs, dims == 1 ? 39 : 2 * 40 * 39);
    for (CollisionEngine e : engines_for(d.dims)) {
      auto c = make_collision_counter(e, d, n);
      EXPECT_EQ(c->count(x.data(), y.data(), f.data()).pairs, ref.pairs) << c->name();
    }
  }
  // One ulp inside d_s collides: 102.5 - ulp minus 100 is exact (Sterbenz) and below 2.5.
  const CollisionDomain d = domain(1, 200, 0);
  const double x[2] = {100.0, std::nextafter(102.5, 0.0)}, y[2] = {0.0, 0.0};
  std::uint8_t f[2];
  for (CollisionEngine e : engines_for(d.dims)) {
    auto c = make_collision_counter(e, d, 2);
    EXPECT_EQ(c->count(x, y, f).pairs, 1) << c->name();
  }
}

// A Gaussian crowd of n UAVs with std `sd` around (150, 150) (the line: around 150).
std::vector<double> crowd(int n, double sd, unsigned seed, std::vector<double>& y, int dims) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(150.0, sd);
  std::vector<double> x(n);
  y.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    x[i] = g(gen);
    if (dims == 2) y[i] = g(gen);
  }
  return x;
}

TEST(SimCollisions, DenseCrowdsEqualBruteForce) {
  // Crowds where most pairs are taken wholesale by the grid (cells far smaller than d_s), over
  // moves on two threads; lattices spaced d_s / 2 and d_s / 4 (many pairs exactly at d_s, exact
  // in binary); clusters of identical points; and a lattice spaced 1 m, where pairs are taken
  // wholesale but the closest pair is farther apart than a cell (the closest-pair sweep).
  SlabPool pool(2);
  check_engines(domain(2, 300, 300), 3000, 148, 152, 0.05, 3, 21, &pool, false);
  check_engines(domain(2, 300, 300), kSlabUavs + 9, 140, 160, 0.2, 2, 22, &pool, false);
  check_engines(domain(1, 300, 0), 3000, 149, 151, 0.01, 3, 23, &pool, false);
  for (int dims : {1, 2}) {
    const CollisionDomain d = domain(dims, 300, 300);
    for (double spacing : {1.25, 0.625, 1.0}) {
      std::vector<double> x, y;
      const int side = dims == 2 ? 30 : 600;
      for (int i = 0; i < side; ++i)
        for (int j = 0; j < (dims == 2 ? side : 1); ++j) {
          x.push_back(100.0 + spacing * i);
          y.push_back(dims == 2 ? 100.0 + spacing * j : 0.0);
        }
      check_layout(d, x, y, false);
    }
    std::vector<double> x, y;
    for (int c = 0; c < 50; ++c)
      for (int k = 0; k < 40; ++k) {
        x.push_back(150.0 + 0.1 * c);
        y.push_back(dims == 2 ? 150.0 - 0.07 * c : 0.0);
      }
    check_layout(d, x, y, false);
  }
}

TEST(SimCollisions, GridChecksFewPairsInADenseCrowd) {
  // The paper plane's spread with 2e4 UAVs: ~1000 neighbours closer than d_s each. The grid
  // takes most pairs wholesale: it tests fewer UAVs than each UAV's colliding neighbours (~0.6 of
  // them), where brute force tests every pair and 3 x 3 cells of side d_s ~3 times the colliding
  // ones.
  std::vector<double> y;
  const int n = 20000;
  const std::vector<double> x = crowd(n, std::sqrt(30.0), 31, y, 2);
  const CollisionDomain d = domain(2, 300, 300);
  std::vector<std::uint8_t> f(n);
  auto grid = make_collision_counter(CollisionEngine::grid, d, n);
  const CollisionCount c = grid->count(x.data(), y.data(), f.data());
  EXPECT_GT(c.pairs, static_cast<std::int64_t>(n) * 300);
  EXPECT_LT(c.checks, 2 * c.pairs) << "checks " << c.checks << " pairs " << c.pairs;
}

TEST(SimCollisions, KnownCountsOnTheLine) {
  // Spacing 2 m < d_s: each UAV collides with its neighbours only (4 m > d_s): N - 1 pairs.
  const CollisionDomain d = domain(1, 1000, 0);
  const int n = 100;
  std::vector<double> x(n), y(n, 0.0);
  for (int i = 0; i < n; ++i) x[i] = 10.0 + 2.0 * i;
  std::vector<std::uint8_t> f(n);
  for (CollisionEngine e : engines_for(d.dims)) {
    auto c = make_collision_counter(e, d, n);
    const CollisionCount k = c->count(x.data(), y.data(), f.data());
    EXPECT_EQ(k.pairs, n - 1) << c->name();
    EXPECT_EQ(k.uavs_in_collision, n) << c->name();
    EXPECT_DOUBLE_EQ(k.min_pair_distance, 2.0) << c->name();
  }
}

}  // namespace
}  // namespace mfswarm
