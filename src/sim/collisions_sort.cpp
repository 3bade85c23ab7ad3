// The line's exact count without listing pairs: a bucket sort of x each step (the paper's flock
// reorders too much for an insertion sort), then two pointers over the sorted order, with the brute
// force's predicate on the same differences, so the count, flags and minimum equal it bit for bit,
// for any thread count. The argument: docs/model.md section 9, "Collision counts that list no
// pairs".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "bucket_sort.hpp"
#include "collisions_internal.hpp"

namespace mfswarm::detail {
namespace {

// Buckets up to this size are insertion-sorted [-].
constexpr int kSmallBucket = 24;
// Candidates the pair count tests at once for each UAV, and the +inf values after the sorted
// positions that let it read them past the end [-].
constexpr int kLook = 4;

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
        xs_(static_cast<std::size_t>(n) + kLook),
        bucket_(static_cast<std::size_t>(n)),
        sorter_(n, n),
        range_(static_cast<std::size_t>(slab_count(n))),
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
  // Every pass runs in slabs: the range of x, each UAV's bucket, the counting sort by bucket
  // (SlabBucketSort), and per coarse range of buckets the keys and the sort of each bucket.
  int sort(const double* x) {
    const int slabs = slab_count(n_);
    run_slabs(pool_, slabs, [&](int s) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = s * kSlabUavs, i1 = std::min(n_, i + kSlabUavs); i < i1; ++i) {
        if (!std::isfinite(x[i])) continue;
        lo = std::min(lo, x[i]);
        hi = std::max(hi, x[i]);
      }
      range_[s] = {lo, hi};
    });
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int s = 0; s < slabs; ++s) {
      lo = std::min(lo, range_[s][0]);
      hi = std::max(hi, range_[s][1]);
    }
    const int nb = std::max(1, n_);
    double scale = hi > lo ? nb / (hi - lo) : 0.0;
    if (!std::isfinite(scale)) scale = 0.0;  // a range so small that it overflows: one bucket
    for_slabs(pool_, n_, [&](int, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        int b = -1;
        if (std::isfinite(x[i])) {
          const double v = (x[i] - lo) * scale;
          b = v < nb ? static_cast<int>(v) : nb - 1;
        }
        bucket_[i] = b;
      }
    });
    sorter_.sort(bucket_.data(), nb, pool_, [&](int b0, int b1, int k0, int k1) {
      const int* order = sorter_.order();
      for (int k = k0; k < k1; ++k) keys_[k] = {x[order[k]], order[k]};
      for (int b = b0; b < b1; ++b)
        sort_bucket(sorter_.start(b), b + 1 < b1 ? sorter_.start(b + 1) : k1);
      for (int k = k0; k < k1; ++k) xs_[k] = keys_[k].x;
    });
    const int m = sorter_.placed();
    std::fill(xs_.begin() + m, xs_.begin() + m + kLook, std::numeric_limits<double>::infinity());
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

  bool near(int a, int b) const { return collides(xs_[b] - xs_[a], 0.0, ds2_); }

  // The first b > a that does not collide with a (bisection) [-].
  int first_end(int a, int m) const {
    int lo = a + 1, hi = m;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (near(a, mid))
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  }

  void count_slab(int slab, int m, std::uint8_t* flags) {
    const int a0 = slab * kSlabUavs, a1 = std::min(m, a0 + kSlabUavs);
    SlabResult r;
    r.min_pair2 = r.min_gap2 = std::numeric_limits<double>::infinity();
    // Pairs: the two pointers as kChains independent chains over consecutive parts of the slab,
    // interleaved, so that the load-compare-advance latency of one chain overlaps the others'.
    // end(a) - end(a - 1) is ~1 in a dense flock. near(a, b) is monotone in b (true up to end(a),
    // then false), so the count of trues among the next kLook candidates, tested independently
    // of each other, is how far end advances; a loop takes the rare longer advance (the kLook
    // values of +inf after xs_[m - 1] stop both).
    constexpr int kChains = 4;
    const int per = (a1 - a0 + kChains - 1) / kChains;
    int start[kChains], stop[kChains], end[kChains];
    for (int c = 0; c < kChains; ++c) {
      start[c] = std::min(a1, a0 + c * per);
      stop[c] = std::min(a1, start[c] + per);
      end[c] = start[c] < stop[c] ? first_end(start[c], m) : 0;
    }
    for (int t = 0; t < per; ++t) {
      for (int c = 0; c < kChains; ++c) {
        const int a = start[c] + t;
        if (a >= stop[c]) continue;
        int e = std::max(end[c], a + 1);
        int ahead = 0;
        for (int j = 0; j < kLook; ++j) ahead += near(a, e + j) ? 1 : 0;
        e += ahead;
        if (ahead == kLook)
          while (near(a, e)) ++e;
        end[c] = e;
        r.pairs += e - a - 1;
      }
    }
    // Flags and minima: a collides iff a neighbour in sorted order does.
    bool left = a0 > 0 && near(a0 - 1, a0);  // a collides with its left neighbour
    for (int a = a0; a < a1; ++a) {
      bool right = false;
      if (a + 1 < m) {
        const double gap = xs_[a + 1] - xs_[a], g2 = gap * gap;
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
  std::vector<Key> keys_;                     // finite positions in increasing x (N)
  std::vector<double> xs_;                    // keys_[k].x, then +inf at k = m .. m + kLook - 1
  std::vector<int> bucket_;                   // bucket of each UAV, -1 when not finite (N)
  SlabBucketSort sorter_;                     // the counting sort by bucket
  std::vector<std::array<double, 2>> range_;  // per slab: min, max of finite x
  std::vector<SlabResult> slab_;              // per-slab partial results
};

}  // namespace

std::unique_ptr<CollisionCounter> make_sort_counter(const CollisionDomain& domain, int n) {
  return std::make_unique<SortCounter>(domain, n);
}

}  // namespace mfswarm::detail
