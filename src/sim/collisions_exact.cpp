// Brute force, the closest-pair sweep used when no pair collides, and the engine factory.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "collisions_internal.hpp"

namespace mfswarm {
namespace detail {

void finish(CollisionCount& c, const std::uint8_t* flags, int n) {
  std::int64_t k = 0;
  for (int i = 0; i < n; ++i) k += flags[i];
  c.uavs_in_collision = k;
  c.min_pair_distance = std::sqrt(c.min_pair_distance);  // sqrt(inf) = inf
}

}  // namespace detail

namespace {

class BruteCounter final : public CollisionCounter {
 public:
  BruteCounter(const CollisionDomain& d, int n) : d_(d), n_(n) {}
  const char* name() const override { return "brute"; }
  CollisionCount count(const double* x, const double* y, std::uint8_t* flags) override {
    return count_pairs_brute(d_, n_, x, y, flags);
  }

 private:
  CollisionDomain d_;
  int n_;
};

}  // namespace

CollisionDomain collision_domain(const Scenario& s) {
  const Geometry& g = s.geometry;
  return {g.dims, g.x_min, g.x_max, g.y_min, g.y_max, g.altitude, g.safety_distance};
}

CollisionCount count_pairs_brute(const CollisionDomain& d, int n, const double* x, const double* y,
                                 std::uint8_t* flags) {
  std::memset(flags, 0, static_cast<std::size_t>(n));
  CollisionCount c;
  const double ds2 = d.safety_distance * d.safety_distance;
  const bool plane = d.dims == 2;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx = x[j] - x[i], dy = plane ? y[j] - y[i] : 0.0;
      if (detail::collides(dx, dy, ds2)) detail::add_pair(c, flags, i, j, dx * dx + dy * dy);
    }
  detail::finish(c, flags, n);
  return c;
}

double closest_pair_distance(int dims, int n, const double* x, const double* y,
                             std::vector<int>& order) {
  order.resize(static_cast<std::size_t>(n));  // no-op when the scratch has its size
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [x](int a, int b) { return x[a] < x[b]; });
  double best2 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n; ++a) {
    const int i = order[a];
    for (int b = a + 1; b < n; ++b) {
      const int j = order[b];
      const double dx = x[j] - x[i];
      if (dx * dx >= best2) break;  // sorted by x: no later UAV can be closer
      const double dy = dims == 2 ? y[j] - y[i] : 0.0;
      best2 = std::min(best2, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best2);
}

CollisionEngine resolve_collision_engine(CollisionEngine engine, int dims, int n) {
  if (engine != CollisionEngine::automatic) return engine;
  if (n <= kAutoFclMaxUavs) return CollisionEngine::fcl;
  return dims == 2 ? CollisionEngine::grid : CollisionEngine::sort;
}

const char* collision_engine_name(CollisionEngine engine) {
  switch (engine) {
    case CollisionEngine::fcl:
      return "fcl";
    case CollisionEngine::sort:
      return "sort";
    case CollisionEngine::brute:
      return "brute";
    case CollisionEngine::grid:
      return "grid";
    case CollisionEngine::automatic:
      break;
  }
  return "auto";
}

std::unique_ptr<CollisionCounter> make_collision_counter(CollisionEngine engine,
                                                         const CollisionDomain& domain, int n) {
  switch (resolve_collision_engine(engine, domain.dims, n)) {
    case CollisionEngine::sort:
      if (domain.dims != 1)
        throw std::invalid_argument("the sort collision engine counts on the line only");
      return detail::make_sort_counter(domain, n);
    case CollisionEngine::grid:
      return detail::make_grid_counter(domain, n);
    case CollisionEngine::brute:
      return std::make_unique<BruteCounter>(domain, n);
    case CollisionEngine::fcl:
    case CollisionEngine::automatic:
      break;
  }
  return detail::make_fcl_counter(domain, n);
}

}  // namespace mfswarm
