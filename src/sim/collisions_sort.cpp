// The line's exact count without listing pairs: sort x, then two pointers.
//
// Sort. An insertion sort of the previous order is linear only while UAVs pass few others per
// step; in the paper's flock (1e5 UAVs within ~20 m, each moving ~0.1 m a step) every UAV passes
// thousands, so the order is rebuilt each step by a bucket sort instead: N buckets over
// [min x, max x], bucket(x) = floor((x - min) * N / (max - min)), which is monotone in x, then each
// bucket sorted on its own (insertion below kSmallBucket, std::sort above, so that all UAVs at one
// point cost N log N, not N^2). A Gaussian flock puts ~3 UAVs in its fullest buckets: O(N).
//
// Count. In sorted order, for the pair (a, b > a) the rounded difference x_b - x_a grows with b
// and shrinks with a (rounding is monotone), so the first b that no longer collides with a,
// end(a), never decreases with a: pairs = sum_a (end(a) - a - 1), two pointers in O(N). A UAV
// collides iff its nearer sorted neighbour does, and the closest pair is adjacent in sorted order.
// Every predicate is detail::collides on the same difference as brute force (x_j - x_i, whose
// negation is exact), so the count, flags and minimum equal the brute-force twin's bit for bit.
//
// Both loops after the scatter run in slabs over the pool; the slabs' integer sums and minima do
// not depend on the order they are combined in.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "collisions_internal.hpp"

namespace mfswarm::detail {
namespace {

// Buckets up to this size are insertion-sorted [-].
constexpr int kSmallBucket = 24;

struct Key {
  double x;  // position [m]
  int i;     // UAV index
};

class SortCounter final : public CollisionCounter {
 public:
  SortCounter(const CollisionDomain& d, int n)
      : ds2_(d.safety_distance * d.safety_distance),
        n_(n),
        keys_(static_cast<std::size_t>(n)),
        bucket_(static_cast<std::size_t>(n)),
        end_(static_cast<std::size_t>(n) + 1),
        slab_(static_cast<std::size_t>(slab_count(n))) {}
  const char* name() const override { return "sort"; }

  CollisionCount count(const double* x, const double*, std::uint8_t* flags) override {
    const int m = sort(x);
    if (m < n_) std::memset(flags, 0, static_cast<std::size_t>(n_));  // non-finite: no pair
    const int slabs = slab_count(m);
    run_slabs(pool_, slabs, [&](int k) { count_slab(k, m, flags); });
    CollisionCount c;
    double min_pair2 = std::numeric_limits<double>::infinity();
    double min_gap = std::numeric_limits<double>::infinity();
    for (int k = 0; k < slabs; ++k) {
      c.pairs += slab_[k].pairs;
      c.uavs_in_collision += slab_[k].flagged;
      min_pair2 = std::min(min_pair2, slab_[k].min_pair2);
      min_gap = std::min(min_gap, slab_[k].min_gap2);
    }
    c.min_pair_distance = std::sqrt(min_pair2);
    c.min_distance = std::sqrt(min_gap);
    return c;
  }

 private:
  struct SlabResult {
    std::int64_t pairs = 0, flagged = 0;
    double min_pair2 = 0.0, min_gap2 = 0.0;  // squared [m^2]
  };

  // Sorts the finite positions into keys_[0, m); returns m (non-finite ones collide with nothing).
  int sort(const double* x) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(x[i])) continue;
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
    const int nb = std::max(1, n_);
    double scale = hi > lo ? nb / (hi - lo) : 0.0;
    if (!std::isfinite(scale)) scale = 0.0;  // a range so small that it overflows: one bucket
    std::fill(end_.begin(), end_.end(), 0);
    int m = 0;
    for (int i = 0; i < n_; ++i) {
      int b = -1;
      if (std::isfinite(x[i])) {
        const double s = (x[i] - lo) * scale;
        b = s < nb ? static_cast<int>(s) : nb - 1;
        ++end_[b + 1];
        ++m;
      }
      bucket_[i] = b;
    }
    for (int b = 0; b < nb; ++b) end_[b + 1] += end_[b];  // end_[b]: first slot of bucket b
    for (int i = 0; i < n_; ++i)
      if (bucket_[i] >= 0) keys_[end_[bucket_[i]]++] = {x[i], i};
    // Now end_[b] is one past bucket b's last slot; bucket b is [end_[b - 1], end_[b]).
    const int tasks = slab_count(nb);
    run_slabs(pool_, tasks, [&](int k) {
      const int b1 = std::min(nb, (k + 1) * kSlabUavs);
      for (int b = k * kSlabUavs; b < b1; ++b) sort_bucket(b == 0 ? 0 : end_[b - 1], end_[b]);
    });
    return m;
  }

  void sort_bucket(int a0, int a1) {
    Key* k = keys_.data();
    if (a1 - a0 > kSmallBucket) {
      std::sort(k + a0, k + a1, [](const Key& p, const Key& q) { return p.x < q.x; });
      return;
    }
    for (int a = a0 + 1; a < a1; ++a) {
      const Key v = k[a];
      int b = a - 1;
      while (b >= a0 && k[b].x > v.x) {
        k[b + 1] = k[b];
        --b;
      }
      k[b + 1] = v;
    }
  }

  bool near(int a, int b) const { return collides(keys_[b].x - keys_[a].x, 0.0, ds2_); }

  void count_slab(int slab, int m, std::uint8_t* flags) {
    const int a0 = slab * kSlabUavs, a1 = std::min(m, a0 + kSlabUavs);
    // end(a0) by bisection: the first b > a0 that does not collide with a0.
    int lo = a0 + 1, hi = m;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (near(a0, mid))
        lo = mid + 1;
      else
        hi = mid;
    }
    SlabResult r;
    r.min_pair2 = r.min_gap2 = std::numeric_limits<double>::infinity();
    int end = lo;
    bool left = a0 > 0 && near(a0 - 1, a0);  // a collides with its left neighbour
    for (int a = a0; a < a1; ++a) {
      if (end <= a) end = a + 1;
      while (end < m && near(a, end)) ++end;
      r.pairs += end - a - 1;
      bool right = false;
      if (a + 1 < m) {
        const double gap = keys_[a + 1].x - keys_[a].x, g2 = gap * gap;
        right = collides(gap, 0.0, ds2_);
        r.min_gap2 = std::min(r.min_gap2, g2);
        if (right) r.min_pair2 = std::min(r.min_pair2, g2);
      }
      const bool hit = left || right;
      flags[keys_[a].i] = hit ? 1 : 0;
      r.flagged += hit ? 1 : 0;
      left = right;
    }
    slab_[slab] = r;
  }

  double ds2_;
  int n_;
  std::vector<Key> keys_;         // finite positions in increasing x (N)
  std::vector<int> bucket_;       // bucket of each UAV, -1 when not finite (N)
  std::vector<int> end_;          // bucket boundaries (N + 1)
  std::vector<SlabResult> slab_;  // per-slab partial results
};

}  // namespace

std::unique_ptr<CollisionCounter> make_sort_counter(const CollisionDomain& domain, int n) {
  return std::make_unique<SortCounter>(domain, n);
}

}  // namespace mfswarm::detail
