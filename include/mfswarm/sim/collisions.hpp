#pragma once
// Exact pair counts of a swarm at one altitude: every unordered pair (i, j) with centre distance
// |z_i - z_j| < d_s (strict: a pair exactly at d_s does not collide). Spheres of radius d_s / 2
// overlap exactly when their centres are closer than d_s (docs/model.md section 9).
//
// Engines (CollisionEngine in scenario.hpp):
//   fcl   — FCL's DynamicAABBTree broadphase, kept across steps (move, computeAABB, update); the
//           design card's engine and the default.
//   sort  — sort-and-sweep on x (insertion sort of the previous order: positions barely move
//           between steps, so the sort is nearly linear); exact on the line and in the plane.
//   grid  — uniform cell list with cells of side >= d_s and a half 3 x 3 stencil; exact.
//   brute — the O(N^2) twin of all of them.
// No engine allocates after construction; none is thread-safe (one per worker).
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

struct CollisionCount {
  std::int64_t pairs = 0;              // unordered pairs closer than d_s [-]
  std::int64_t uavs_in_collision = 0;  // UAVs with at least one neighbour closer than d_s [-]
  // Smallest centre distance among the counted pairs [m]; +inf when there is none. When pairs > 0
  // it is the swarm's minimum inter-UAV distance (the closest pair is a colliding one).
  double min_pair_distance = std::numeric_limits<double>::infinity();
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
};

// Builds the engine for n UAVs in `domain`; everything is allocated here.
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
