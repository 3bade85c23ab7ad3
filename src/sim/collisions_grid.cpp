// The cell list that counts without listing pairs, for the plane (and the line), whatever the
// density: a grid of about one UAV a cell, side <= d_s; neighbour cells wholly within d_s are
// counted from their starts, those straddling d_s are checked pair by pair with the brute force's
// predicate, with margins so that count, flags and minimum distance equal brute force bit for bit.
// The argument (template, margins, minimum distance): docs/model.md section 9, "Collision counts
// that list no pairs".
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "bucket_sort.hpp"
#include "collisions_internal.hpp"

namespace mfswarm::detail {
namespace {

constexpr double kCellsPerUav = 4.0;  // room for cells per UAV [-]
constexpr int kMaxReach = 64;         // d_s / w at most [-]
constexpr double kCellSlack = 1e-6;   // rounding of a point's cell [cells]
constexpr double kPairSlack = 1e-9;   // relative margin on d_s^2 of the template [-]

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

// The smallest squared distance only (the 3 x 3 pass).
inline double scan_min(const double* sx, const double* sy, int b0, int b1, double xa, double ya,
                       double mn) {
#pragma omp simd reduction(min : mn)
  for (int b = b0; b < b1; ++b) {
    const double dx = sx[b] - xa, dy = sy[b] - ya;
    const double d2 = dx * dx + dy * dy;
    mn = d2 < mn ? d2 : mn;
  }
  return mn;
}

class GridCounter final : public CollisionCounter {
 public:
  GridCounter(const CollisionDomain& d, int n)
      : plane_(d.dims == 2),
        ds_(d.safety_distance),
        n_(n),
        cell_(n),
        sorter_(n, static_cast<int>(3.0 * (kCellsPerUav * n + 64.0) + 2.0)),
        slot_cell_(n),
        sx_(n),
        sy_(n),
        order_(n),
        slab_(slab_count(n)) {
    // nx ny <= (rx / w + 1)(ry / w + 1) <= 3 T + 1 for the w of layout().
    max_cells_ = static_cast<std::size_t>(3.0 * target_cells() + 2.0);
    in_.assign(2 * (kMaxReach + 2) + 1, -1);
    out_.assign(2 * (kMaxReach + 2) + 1, -1);
  }
  const char* name() const override { return "grid"; }

  CollisionCount count(const double* x, const double* y, std::uint8_t* flags) override {
    if (!layout(x, y)) {  // a bounding box too large to grid (|x| ~ 1e308): brute force
      return count_pairs_brute({plane_ ? 2 : 1, 0, 0, 0, 0, 0, ds_}, n_, x, y, flags);
    }
    if (m_ < n_) std::memset(flags, 0, static_cast<std::size_t>(n_));
    sort_into_cells(x, y);
    const int slabs = slab_count(m_);
    run_slabs(pool_, slabs, [&](int k) { count_slab(k, flags); });
    CollisionCount c;
    std::int64_t twice = 0, wholesale = 0;
    double mn = std::numeric_limits<double>::infinity();
    for (int k = 0; k < slabs; ++k) {
      twice += slab_[k].twice_pairs;
      wholesale += slab_[k].wholesale;
      c.checks += slab_[k].checks;
      c.uavs_in_collision += slab_[k].flagged;
      mn = std::min(mn, slab_[k].min_d2);
    }
    c.pairs = twice / 2;
    if (c.pairs == 0) return c;
    if (wholesale > 0) {  // the closest pair may be among the pairs nobody checked
      run_slabs(pool_, slabs, [&](int k) { min_slab(k); });
      for (int k = 0; k < slabs; ++k) mn = std::min(mn, slab_[k].min_d2);
      const double near = w_ * (1.0 - kCellSlack);
      if (!(mn < near * near)) {
        c.min_pair_distance =
            closest_pair_distance(plane_ ? 2 : 1, m_, sx_.data(), sy_.data(), order_);
        return c;
      }
    }
    c.min_pair_distance = std::sqrt(mn);
    return c;
  }

 private:
  struct SlabResult {
    std::int64_t twice_pairs = 0, wholesale = 0, flagged = 0, checks = 0;
    double min_d2 = 0.0;
  };

  double target_cells() const { return kCellsPerUav * n_ + 64.0; }

  // The grid over the finite positions and the template for its cell side; false when the box is
  // too large to grid.
  bool layout(const double* x, const double* y) {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    m_ = 0;
    for (int i = 0; i < n_; ++i) {
      const double yi = plane_ ? y[i] : 0.0;
      if (!std::isfinite(x[i]) || !std::isfinite(yi)) continue;
      ++m_;
      x0 = std::min(x0, x[i]);
      x1 = std::max(x1, x[i]);
      y0 = std::min(y0, yi);
      y1 = std::max(y1, yi);
    }
    if (m_ == 0) x0 = x1 = y0 = y1 = 0.0;
    const double rx = x1 - x0, ry = y1 - y0, t = target_cells();
    if (!(rx < 1e300 && ry < 1e300)) return false;
    // About one UAV a cell on average over the box, but no wider than d_s (3 x 3 cells of side d_s
    // suit a sparse swarm) and no narrower than the room for cells allows.
    const double per = 1.0 / std::max(1, m_);
    const double w_occ = plane_ ? std::sqrt(rx * ry * per) : rx * per;
    double w = std::max({ds_ / kMaxReach, rx / t, ry / t, std::min(ds_, w_occ)});
    if (plane_) w = std::max(w, std::sqrt(rx * ry / t));
    if (!(w > 0.0)) w = 1.0;  // d_s = 0 and every UAV at one point
    for (;; w *= 1.01) {      // (more cells than room only by rounding at the bound)
      inv_w_ = 1.0 / w;
      nx_ = static_cast<int>(std::floor(rx * inv_w_)) + 1;
      ny_ = plane_ ? static_cast<int>(std::floor(ry * inv_w_)) + 1 : 1;
      if (static_cast<double>(nx_) * ny_ <= static_cast<double>(max_cells_)) break;
    }
    w_ = w;
    x0_ = x0;
    y0_ = y0;
    make_template();
    return true;
  }

  // in_[j + reach_], out_[j + reach_]: the largest |i| inside / not outside in row offset j (-1:
  // none); reach_: the largest |j| with some offset not outside.
  void make_template() {
    const double ds2 = ds_ * ds_, e = 2.0 * kCellSlack;
    const double lo2 = ds2 * (1.0 - kPairSlack), hi2 = ds2 * (1.0 + kPairSlack);
    auto far = [&](int k) { return (k + 1 + e) * w_; };
    auto close = [&](int k) { return std::max(0.0, k - 1 - e) * w_; };
    const int max_reach = plane_ ? kMaxReach + 2 : 0;
    reach_ = 0;
    std::fill(in_.begin(), in_.end(), -1);
    std::fill(out_.begin(), out_.end(), -1);
    for (int j = 0; j <= max_reach; ++j) {
      const double fy = plane_ ? far(j) : 0.0, cy = plane_ ? close(j) : 0.0;
      if (cy * cy >= hi2) break;
      reach_ = j;
      int i_in = -1, i_out = -1;
      for (int i = 0; i <= kMaxReach + 2; ++i) {
        const double fx = far(i), cx = close(i);
        if (fx * fx + fy * fy <= lo2) i_in = i;
        if (cx * cx + cy * cy < hi2) i_out = i;
      }
      for (int s : {kMaxReach + 2 + j, kMaxReach + 2 - j}) {
        in_[s] = i_in;
        out_[s] = i_out;
      }
    }
  }

  int cell_of(double v, double v0, int cells) const {
    const double s = (v - v0) * inv_w_;
    return s < cells ? std::max(0, static_cast<int>(s)) : cells - 1;
  }

  // Counting sort of the finite positions by cell on the pool (SlabBucketSort); start_[c] is the
  // first slot of cell c.
  void sort_into_cells(const double* x, const double* y) {
    const int cells = nx_ * ny_;
    for_slabs(pool_, n_, [&](int, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const double yi = plane_ ? y[i] : 0.0;
        cell_[i] = std::isfinite(x[i]) && std::isfinite(yi)
                       ? cell_of(yi, y0_, ny_) * nx_ + cell_of(x[i], x0_, nx_)
                       : -1;
      }
    });
    sorter_.sort(cell_.data(), cells, pool_, [&](int, int, int k0, int k1) {
      const int* order = sorter_.order();
      for (int k = k0; k < k1; ++k) {
        const int i = order[k];
        slot_cell_[k] = cell_[i];
        sx_[k] = x[i];
        sy_[k] = plane_ ? y[i] : 0.0;
      }
    });
    start_ = sorter_.starts();
  }

  // The UAVs of cells [c0, c1] of row `row` (clamped to the grid) as slots [b0, b1).
  void run(int row, int c0, int c1, int& b0, int& b1) const {
    c0 = std::max(c0, 0);
    c1 = std::min(c1, nx_ - 1);
    if (c0 > c1) {
      b0 = b1 = 0;
      return;
    }
    b0 = start_[row * nx_ + c0];
    b1 = start_[row * nx_ + c1 + 1];
  }

  void count_slab(int slab, std::uint8_t* flags) {
    const int a0 = slab * kSlabUavs, a1 = std::min(m_, a0 + kSlabUavs);
    const double ds2 = ds_ * ds_;
    const double* sx = sx_.data();
    const double* sy = sy_.data();
    const int mid = kMaxReach + 2;
    SlabResult r;
    r.min_d2 = std::numeric_limits<double>::infinity();
    for (int a = a0; a < a1; ++a) {
      const int c = slot_cell_[a], cx = c % nx_, cy = c / nx_;
      const double xa = sx[a], ya = sy[a];
      Hits h;
      std::int64_t whole = 0;
      for (int row = std::max(cy - reach_, 0); row <= std::min(cy + reach_, ny_ - 1); ++row) {
        const int in = in_[mid + row - cy], out = out_[mid + row - cy];
        if (out < 0) continue;  // (d_s = 0)
        int b0, b1;
        if (in >= 0) {  // the inside run (a itself among them in its own row)
          run(row, cx - in, cx + in, b0, b1);
          whole += b1 - b0 - (row == cy ? 1 : 0);
        }
        const int gap = in >= 0 ? in + 1 : 0;
        if (in < 0 && row == cy) {  // a's own cell straddles: skip a itself
          run(row, cx - out, cx + out, b0, b1);
          r.checks += b1 - b0 - 1;
          scan(sx, sy, b0, a, xa, ya, ds2, h);
          scan(sx, sy, a + 1, b1, xa, ya, ds2, h);
          continue;
        }
        if (in < 0) {
          run(row, cx - out, cx + out, b0, b1);
          r.checks += b1 - b0;
          scan(sx, sy, b0, b1, xa, ya, ds2, h);
          continue;
        }
        run(row, cx - out, cx - gap, b0, b1);
        r.checks += b1 - b0;
        scan(sx, sy, b0, b1, xa, ya, ds2, h);
        run(row, cx + gap, cx + out, b0, b1);
        r.checks += b1 - b0;
        scan(sx, sy, b0, b1, xa, ya, ds2, h);
      }
      const std::int64_t total = whole + h.count;
      flags[sorter_.order()[a]] = total > 0 ? 1 : 0;
      r.twice_pairs += total;
      r.wholesale += whole;
      r.flagged += total > 0 ? 1 : 0;
      r.min_d2 = std::min(r.min_d2, h.min_d2);
    }
    slab_[slab] = r;
  }

  // The smallest squared distance of each UAV to the others of its 3 x 3 cells.
  void min_slab(int slab) {
    const int a0 = slab * kSlabUavs, a1 = std::min(m_, a0 + kSlabUavs);
    const double* sx = sx_.data();
    const double* sy = sy_.data();
    double mn = std::numeric_limits<double>::infinity();
    for (int a = a0; a < a1; ++a) {
      const int c = slot_cell_[a], cx = c % nx_, cy = c / nx_;
      for (int row = std::max(cy - 1, 0); row <= std::min(cy + 1, ny_ - 1); ++row) {
        int b0, b1;
        run(row, cx - 1, cx + 1, b0, b1);
        if (row == cy) {
          mn = scan_min(sx, sy, b0, a, sx[a], sy[a], mn);
          mn = scan_min(sx, sy, a + 1, b1, sx[a], sy[a], mn);
        } else {
          mn = scan_min(sx, sy, b0, b1, sx[a], sy[a], mn);
        }
      }
    }
    slab_[slab].min_d2 = mn;
  }

  bool plane_;
  double ds_;
  int n_, m_ = 0;                 // UAVs; those with finite positions
  int nx_ = 1, ny_ = 1;           // cells per axis [-]
  double w_ = 1, inv_w_ = 1;      // cell side [m], its inverse [1/m]
  double x0_ = 0, y0_ = 0;        // grid origin [m]
  int reach_ = 0;                 // row offsets of the template [-]
  std::size_t max_cells_ = 0;     // room in start_ [-]
  std::vector<int> in_, out_;     // the template per row offset (index kMaxReach + 2 + j)
  std::vector<int> cell_;         // cell of each UAV, -1 when not finite (N)
  SlabBucketSort sorter_;         // the counting sort by cell
  const int* start_ = nullptr;    // first sorted slot of each cell (cells + 1), in sorter_
  std::vector<int> slot_cell_;    // cell of each sorted slot (N)
  std::vector<double> sx_, sy_;   // positions in cell order [m] (N)
  std::vector<int> order_;        // the closest-pair sweep (N)
  std::vector<SlabResult> slab_;  // per-slab partial results
};

}  // namespace

std::unique_ptr<CollisionCounter> make_grid_counter(const CollisionDomain& domain, int n) {
  return std::make_unique<GridCounter>(domain, n);
}

}  // namespace mfswarm::detail
