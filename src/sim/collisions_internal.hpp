#pragma once
// Pieces shared by the collision engines (not part of the public API).
#include <cstdint>
#include <memory>

#include "mfswarm/sim/collisions.hpp"

namespace mfswarm::detail {

// The one pair predicate every engine uses, so that all engines agree bit for bit:
// dx^2 + dy^2 < d_s^2 (strict). A pair exactly at d_s is not a collision. (The sim layer is built
// with -ffp-contract=off, so no engine's loop fuses this into an FMA that would round otherwise.)
inline bool collides(double dx, double dy, double ds2) { return dx * dx + dy * dy < ds2; }

// Adds one colliding pair to a count (the engines that list pairs: brute force and FCL).
inline void add_pair(CollisionCount& c, std::uint8_t* flags, int i, int j, double d2) {
  ++c.pairs;
  flags[i] = 1;
  flags[j] = 1;
  if (d2 < c.min_pair_distance) c.min_pair_distance = d2;  // squared until finish()
}

// Turns the accumulated squared minimum into a distance and counts the flagged UAVs.
void finish(CollisionCount& c, const std::uint8_t* flags, int n);

std::unique_ptr<CollisionCounter> make_fcl_counter(const CollisionDomain& domain, int n);
std::unique_ptr<CollisionCounter> make_sort_counter(const CollisionDomain& domain, int n);
std::unique_ptr<CollisionCounter> make_grid_counter(const CollisionDomain& domain, int n);

}  // namespace mfswarm::detail
