// The exact pair-count engines without FCL: brute force, sort-and-sweep and the uniform cell list,
// plus the closest-pair sweep used when no pair collides.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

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

using detail::add_pair;
using detail::collides;

// Sort-and-sweep on x. The order of the last call is kept: between steps UAVs move by far less
// than their spacing, so an insertion sort of the old order costs about O(N).
class SortCounter final : public CollisionCounter {
 public:
  SortCounter(const CollisionDomain& d, int n) : d_(d), n_(n), order_(n), sx_(n), sy_(n) {
    std::iota(order_.begin(), order_.end(), 0);
  }
  const char* name() const override { return "sort"; }

  CollisionCount count(const double* x, const double* y, std::uint8_t* flags) override {
    // Insertion sort of the previous order by the new x; when it would cost more than a few
    // shifts per UAV (the first layout, or a big reshuffle), std::sort instead.
    const std::int64_t budget = 8 * static_cast<std::int64_t>(n_) + 64;
    std::int64_t shifts = 0;
    for (int a = 1; a < n_ && shifts <= budget; ++a) {
      const int i = order_[a];
      const double xi = x[i];
      int b = a - 1;
      while (b >= 0 && x[order_[b]] > xi) {
        order_[b + 1] = order_[b];
        --b;
        ++shifts;
      }
      order_[b + 1] = i;
    }
    if (shifts > budget)
      std::sort(order_.begin(), order_.end(), [x](int a, int b) { return x[a] < x[b]; });
    const bool plane = d_.dims == 2;
    for (int a = 0; a < n_; ++a) {
      sx_[a] = x[order_[a]];
      sy_[a] = plane ? y[order_[a]] : 0.0;
    }
    std::memset(flags, 0, static_cast<std::size_t>(n_));
    CollisionCount c;
    const double ds = d_.safety_distance, ds2 = ds * ds;
    for (int a = 0; a < n_; ++a) {
      for (int b = a + 1; b < n_; ++b) {
        const double dx = sx_[b] - sx_[a];
        if (dx >= ds) break;  // every later UAV is at least this far in x
        const double dy = sy_[b] - sy_[a];
        if (collides(dx, dy, ds2)) add_pair(c, flags, order_[a], order_[b], dx * dx + dy * dy);
      }
    }
    detail::finish(c, flags, n_);
    return c;
  }

 private:
  CollisionDomain d_;
  int n_;
  std::vector<int> order_;       // UAV indices by increasing x (N)
  std::vector<double> sx_, sy_;  // positions in that order [m] (N)
};

// Uniform cell list: cells of side >= d_s, so a colliding pair lies in the same or in
// neighbouring cells; each cell is paired with itself and 4 of its 8 neighbours (a half stencil),
// so each pair is seen once. A counting sort by cell keeps the points of a cell contiguous.
class GridCounter final : public CollisionCounter {
 public:
  GridCounter(const CollisionDomain& d, int n) : d_(d), n_(n), cell_(n), idx_(n), sx_(n), sy_(n) {
    const double lx = std::max(d.x_max - d.x_min, d.safety_distance);
    const double ly = d.dims == 2 ? std::max(d.y_max - d.y_min, d.safety_distance) : 0.0;
    // At most about 4 cells per UAV (memory), each at least d_s wide.
    const double max_cells = 4.0 * n + 64.0;
    double side = d.safety_distance;
    auto cells_for = [&](double s) {
      return std::floor(lx / s) * (d.dims == 2 ? std::floor(ly / s) : 1.0);
    };
    while (cells_for(side) > max_cells) side *= 1.25;
    nx_ = std::max(1, static_cast<int>(std::floor(lx / side)));
    ny_ = d.dims == 2 ? std::max(1, static_cast<int>(std::floor(ly / side))) : 1;
    inv_wx_ = nx_ / lx;
    inv_wy_ = d.dims == 2 ? ny_ / ly : 0.0;
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  }
  const char* name() const override { return "grid"; }

  CollisionCount count(const double* x, const double* y, std::uint8_t* flags) override {
    const bool plane = d_.dims == 2;
    std::fill(start_.begin(), start_.end(), 0);
    for (int i = 0; i < n_; ++i) {
      const int cx = clamp_cell((x[i] - d_.x_min) * inv_wx_, nx_);
      const int cy = plane ? clamp_cell((y[i] - d_.y_min) * inv_wy_, ny_) : 0;
      cell_[i] = cx * ny_ + cy;
      ++start_[cell_[i] + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    // Counting sort into cell order; start_[c] is used as the fill cursor, then restored.
    for (int i = 0; i < n_; ++i) {
      const int k = start_[cell_[i]]++;
      idx_[k] = i;
      sx_[k] = x[i];
      sy_[k] = plane ? y[i] : 0.0;
    }
    for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;

    std::memset(flags, 0, static_cast<std::size_t>(n_));
    CollisionCount cnt;
    const double ds2 = d_.safety_distance * d_.safety_distance;
    // The half stencil: (0,+1), (+1,-1), (+1,0), (+1,+1).
    static constexpr int kOff[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    for (int cx = 0; cx < nx_; ++cx) {
      for (int cy = 0; cy < ny_; ++cy) {
        const int c = cx * ny_ + cy;
        const int a0 = start_[c], a1 = start_[c + 1];
        if (a0 == a1) continue;
        for (int a = a0; a < a1; ++a)
          for (int b = a + 1; b < a1; ++b) test(a, b, ds2, flags, cnt);
        for (const auto& o : kOff) {
          const int ox = cx + o[0], oy = cy + o[1];
          if (ox >= nx_ || oy < 0 || oy >= ny_) continue;
          const int e = ox * ny_ + oy;
          const int b0 = start_[e], b1 = start_[e + 1];
          for (int a = a0; a < a1; ++a)
            for (int b = b0; b < b1; ++b) test(a, b, ds2, flags, cnt);
        }
      }
    }
    detail::finish(cnt, flags, n_);
    return cnt;
  }

 private:
  // Cell of a scaled coordinate, clamped to [0, n); NaN goes to cell 0. Clamping a stray point
  // into an edge cell keeps the count exact (its true neighbours are in that cell or next to it).
  static int clamp_cell(double s, int n) {
    if (!(s > 0.0)) return 0;
    return s < n ? static_cast<int>(s) : n - 1;
  }
  void test(int a, int b, double ds2, std::uint8_t* flags, CollisionCount& c) const {
    const double dx = sx_[b] - sx_[a], dy = sy_[b] - sy_[a];
    if (collides(dx, dy, ds2)) add_pair(c, flags, idx_[a], idx_[b], dx * dx + dy * dy);
  }

  CollisionDomain d_;
  int n_;
  int nx_ = 1, ny_ = 1;             // cells per axis [-]
  double inv_wx_ = 0, inv_wy_ = 0;  // 1 / cell width [1/m]
  std::vector<int> cell_;           // cell of each UAV (N)
  std::vector<int> start_;          // first sorted slot of each cell (cells + 1)
  std::vector<int> idx_;            // UAV index of each sorted slot (N)
  std::vector<double> sx_, sy_;     // positions in cell order [m] (N)
};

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
      if (collides(dx, dy, ds2)) add_pair(c, flags, i, j, dx * dx + dy * dy);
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

std::unique_ptr<CollisionCounter> make_collision_counter(CollisionEngine engine,
                                                         const CollisionDomain& domain, int n) {
  switch (engine) {
    case CollisionEngine::sort:
      return std::make_unique<SortCounter>(domain, n);
    case CollisionEngine::grid:
      return std::make_unique<GridCounter>(domain, n);
    case CollisionEngine::brute:
      return std::make_unique<BruteCounter>(domain, n);
    case CollisionEngine::fcl:
      break;
  }
  return detail::make_fcl_counter(domain, n);
}

}  // namespace mfswarm
