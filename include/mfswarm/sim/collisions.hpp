#pragma once
// Exact pair counts of a swarm at one altitude: every unordered pair (i, j) with centre distance
// |z_i - z_j| < d_s (strict: a pair exactly at d_s does not collide). Spheres of radius d_s / 2
// overlap exactly when their centres are closer than d_s (docs/model.md section 9).
//
// Engines (CollisionEngine in scenario.hpp). None lists the colliding pairs except FCL and brute:
//   fcl   — FCL's DynamicAABBTree broadphase, kept across steps (move, computeAABB, update); the
//           design card's engine and the reference. It visits every colliding pair, so its cost
//           grows like N^2 in a dense flock.
//   sort  — the line only: a bucket sort of x, then two pointers: the number of pairs, each UAV's
//           flag (its nearest neighbour in x is closer than d_s) and the minimum distance in
//           O(N) after the sort, whatever the density.
//   grid  — a uniform cell list over the swarm's box (about one UAV a cell, side <= d_s, structure
//           of arrays in cell order): cells wholly within d_s of a UAV's cell are counted from
//           their starts, only those straddling d_s are checked pair by pair with a vectorised
//           loop; pairs are never listed. Linear at a fixed density, ~N^1.5 in a dense crowd.
//   brute — the O(N^2) twin of all of them.
//   auto  — resolve_collision_engine(): FCL up to kAutoFclMaxUavs UAVs, sort (line) or grid
//           (plane) above.
// No engine allocates after construction; none is thread-safe (one per replication), but an
// engine may split its own work over a SlabPool (set_pool) with results independent of it.
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/sim/slab_pool.hpp"

namespace mfswarm {

struct CollisionCount {
  std::int64_t pairs = 0;              // unordered pairs closer than d_s [-]
  std::int64_t uavs_in_collision = 0;  // UAVs with at least one neighbour closer than d_s [-]
  // Smallest centre distance among the counted pairs [m]; +inf when there is none. When pairs > 0
  // it is the swarm's minimum inter-UAV distance (the closest pair is a colliding one).
  double min_pair_distance = std::numeric_limits<double>::infinity();
  // The smallest centre distance over all pairs [m] when the engine knows it without extra work
  // (sort: +inf for fewer than 2 UAVs); NaN when it does not (then use closest_pair_distance).
  double min_distance = std::numeric_limits<double>::quiet_NaN();
  std::int64_t checks = 0;  // distance tests made (grid: the UAVs of straddling cells) [-]
};

// The region the engines may assume positions lie in (the reflecting domain) [m].
struct CollisionDomain {
  int dims = 1;  // 1: y is ignored (may be null); 2: the plane
  double x_min = 0.0, x_max = 0.0;
  double y_min = 0.0, y_max = 0.0;
  double altitude = 0.0;         // every UAV's height [m]
  double safety_distance = 0.0;  // d_s [m]
};
CollisionDomain collision_domain(const Scenario& s);

class CollisionCounter {
 public:
  virtual ~CollisionCounter() = default;
  // Counts the pairs of the n UAVs at (x[i], y[i]) (y unused on the line); sets in_collision[i]
  // to 1 for a UAV in some pair and 0 otherwise (n entries). n must equal the constructed size.
  virtual CollisionCount count(const double* x, const double* y, std::uint8_t* in_collision) = 0;
  virtual const char* name() const = 0;
  // Slabs of the count may run on `pool` (null: the caller's thread only); the count is the same.
  void set_pool(SlabPool* pool) { pool_ = pool; }

 protected:
  SlabPool* pool_ = nullptr;
};

// Swarms up to this size keep FCL under `auto` (the paper's N = 100 among them); above it the
// exact engines that do not list pairs run, since FCL's step grows like N^2 in the paper's flock
// (measurements: docs/performance.md, "Massive swarms") [-].
inline constexpr int kAutoFclMaxUavs = 200;

// The engine that runs for `engine` with n UAVs in `dims` dimensions (auto resolved; others kept).
CollisionEngine resolve_collision_engine(CollisionEngine engine, int dims, int n);
// "fcl", "sort", "grid", "brute" or "auto" (as in the config).
const char* collision_engine_name(CollisionEngine engine);

// Builds the engine for n UAVs in `domain` (auto resolved); everything is allocated here. Throws
// std::invalid_argument for sort in the plane (validation refuses it before).
std::unique_ptr<CollisionCounter> make_collision_counter(CollisionEngine engine,
                                                         const CollisionDomain& domain, int n);

// The O(N^2) twin. Its min_pair_distance is as for the engines (inf without pairs).
CollisionCount count_pairs_brute(const CollisionDomain& domain, int n, const double* x,
                                 const double* y, std::uint8_t* in_collision);

// The exact minimum centre distance over all pairs [m] (+inf for n < 2), by a sweep on x with
// pruning. `order` is scratch of n entries.
double closest_pair_distance(int dims, int n, const double* x, const double* y,
                             std::vector<int>& order);

}  // namespace mfswarm
