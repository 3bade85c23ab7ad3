// The cell list that counts without listing pairs, for the plane (and the line).
//
// Cells of side >= d_s in row-major order (row y, then x), so that a UAV's neighbours closer than
// d_s lie in three runs of contiguous slots: the cells (cx - 1 .. cx + 1) of rows cy - 1, cy and
// cy + 1. A counting sort puts the positions in cell order as a structure of arrays (sx, sy), and
// each UAV counts, in a loop over those runs that the compiler vectorises (no branch, an integer
// sum and a minimum), how many UAVs are closer than d_s. Each pair is seen from both ends: pairs
// = (sum of counts) / 2, a UAV is in collision iff its count is positive, and the smallest squared
// distance seen is the closest pair's whenever some pair collides. The work is N times the UAVs in
// 9 cells, about N (1 + 9 d_s^2 rho) for an areal density rho: linear at a fixed density, and
// growing like N^2 only when the whole swarm crowds a few cells.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include "collisions_internal.hpp"

namespace mfswarm::detail {
namespace {

struct Hits {
  int count = 0;                                            // neighbours closer than d_s [-]
  double min_d2 = std::numeric_limits<double>::infinity();  // smallest squared distance [m^2]
};

// The vectorised kernel: UAVs [b0, b1) of the sorted arrays against the point (xa, ya).
inline void scan(const double* sx, const double* sy, int b0, int b1, double xa, double ya,
                 double ds2, Hits& h) {
  int count = 0;
  double mn = h.min_d2;
#pragma omp simd reduction(+ : count) reduction(min : mn)
  for (int b = b0; b < b1; ++b) {
    const double dx = sx[b] - xa, dy = sy[b] - ya;
    const double d2 = dx * dx + dy * dy;  // as detail::collides, so all engines agree
    count += d2 < ds2 ? 1 : 0;
    mn = d2 < mn ? d2 : mn;
  }
  h.count += count;
  h.min_d2 = mn;
}

class GridCounter final : public CollisionCounter {
 public:
  GridCounter(const CollisionDomain& d, int n)
      : d_(d), n_(n), cell_(n), idx_(n), slot_cell_(n), sx_(n), sy_(n), slab_(slab_count(n)) {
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
    sort_into_cells(x, y);
    const int slabs = slab_count(n_);
    run_slabs(pool_, slabs, [&](int k) { count_slab(k, flags); });
    CollisionCount c;
    std::int64_t twice = 0;
    double mn = std::numeric_limits<double>::infinity();
    for (int k = 0; k < slabs; ++k) {
      twice += slab_[k].twice_pairs;
      c.checks += slab_[k].checks;
      c.uavs_in_collision += slab_[k].flagged;
      mn = std::min(mn, slab_[k].min_d2);
    }
    c.pairs = twice / 2;
    if (c.pairs > 0) c.min_pair_distance = std::sqrt(mn);
    return c;
  }

 private:
  struct SlabResult {
    std::int64_t twice_pairs = 0, flagged = 0, checks = 0;
    double min_d2 = 0.0;
  };

  // Cell of a scaled coordinate, clamped to [0, n); NaN goes to cell 0. Clamping a stray point
  // into an edge cell keeps the count exact (its true neighbours are in that cell or next to it).
  static int clamp_cell(double s, int n) {
    if (!(s > 0.0)) return 0;
    return s < n ? static_cast<int>(s) : n - 1;
  }

  // Counting sort by cell; start_[c] is the first slot of cell c.
  void sort_into_cells(const double* x, const double* y) {
    const bool plane = d_.dims == 2;
    std::fill(start_.begin(), start_.end(), 0);
    for (int i = 0; i < n_; ++i) {
      const int cx = clamp_cell((x[i] - d_.x_min) * inv_wx_, nx_);
      const int cy = plane ? clamp_cell((y[i] - d_.y_min) * inv_wy_, ny_) : 0;
      cell_[i] = cy * nx_ + cx;
      ++start_[cell_[i] + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    for (int i = 0; i < n_; ++i) {  // start_[c] is the fill cursor, restored below
      const int k = start_[cell_[i]]++;
      idx_[k] = i;
      slot_cell_[k] = cell_[i];
      sx_[k] = x[i];
      sy_[k] = plane ? y[i] : 0.0;
    }
    for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
  }

  void count_slab(int slab, std::uint8_t* flags) {
    const int a0 = slab * kSlabUavs, a1 = std::min(n_, a0 + kSlabUavs);
    const double ds2 = d_.safety_distance * d_.safety_distance;
    const double* sx = sx_.data();
    const double* sy = sy_.data();
    SlabResult r;
    r.min_d2 = std::numeric_limits<double>::infinity();
    for (int a = a0; a < a1; ++a) {
      const int c = slot_cell_[a], cx = c % nx_, cy = c / nx_;
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx_ - 1);
      Hits h;
      for (int row = std::max(cy - 1, 0); row <= std::min(cy + 1, ny_ - 1); ++row) {
        const int b0 = start_[row * nx_ + x0], b1 = start_[row * nx_ + x1 + 1];
        r.checks += b1 - b0 - (row == cy ? 1 : 0);
        if (row == cy) {  // a's own run: skip a itself
          scan(sx, sy, b0, a, sx[a], sy[a], ds2, h);
          scan(sx, sy, a + 1, b1, sx[a], sy[a], ds2, h);
        } else {
          scan(sx, sy, b0, b1, sx[a], sy[a], ds2, h);
        }
      }
      flags[idx_[a]] = h.count > 0 ? 1 : 0;
      r.twice_pairs += h.count;
      r.flagged += h.count > 0 ? 1 : 0;
      r.min_d2 = std::min(r.min_d2, h.min_d2);
    }
    slab_[slab] = r;
  }

  CollisionDomain d_;
  int n_;
  int nx_ = 1, ny_ = 1;             // cells per axis [-]
  double inv_wx_ = 0, inv_wy_ = 0;  // 1 / cell width [1/m]
  std::vector<int> cell_;           // cell of each UAV (N)
  std::vector<int> start_;          // first sorted slot of each cell (cells + 1)
  std::vector<int> idx_;            // UAV index of each sorted slot (N)
  std::vector<int> slot_cell_;      // cell of each sorted slot (N)
  std::vector<double> sx_, sy_;     // positions in cell order [m] (N)
  std::vector<SlabResult> slab_;    // per-slab partial results
};

}  // namespace

std::unique_ptr<CollisionCounter> make_grid_counter(const CollisionDomain& domain, int n) {
  return std::make_unique<GridCounter>(domain, n);
}

}  // namespace mfswarm::detail
