#pragma once
// A stable counting sort of N items into buckets on the slab pool, shared by the `sort` and `grid`
// engines. (1) Per slab of items, how many fall in each "coarse range" of kSlabUavs buckets;
// (2) prefix sums in range-major, slab-minor order (the only serial pass: slabs x ranges);
// (3) each slab moves its items to its place in each range (tmp); (4) each coarse range, which
// owns a contiguous run of slots and of bucket starts, counting-sorts its items by bucket and
// then runs the caller's `finish` on its slots. Within a bucket items keep their index order, so
// the result is the serial counting sort's, for any thread count. Not part of the public API.
#include <functional>
#include <vector>

#include "mfswarm/sim/slab_pool.hpp"

namespace mfswarm::detail {

class SlabBucketSort {
 public:
  // Room for n items and up to max_buckets buckets.
  SlabBucketSort(int n, int max_buckets);

  // bucket[i] in [0, buckets) or -1 (left out), for i < n. finish(b0, b1, k0, k1), when given,
  // runs once per coarse range on the pool: buckets [b0, b1) fill slots [k0, k1), bucket b the
  // slots [start(b), b + 1 < b1 ? start(b + 1) : k1).
  void sort(const int* bucket, int buckets, SlabPool* pool,
            const std::function<void(int, int, int, int)>& finish = {});

  const int* order() const { return order_.data(); }  // the item in each slot
  int start(int b) const { return start_[b]; }        // first slot of bucket b (b <= buckets)
  const int* starts() const { return start_.data(); }
  int placed() const { return placed_; }  // items with a bucket

 private:
  int n_, placed_ = 0;
  std::vector<int> coarse_;            // per slab x coarse range: counts, then cursors
  std::vector<int> range_start_;       // first slot of each coarse range (ranges + 1)
  std::vector<int> tmp_, tmp_bucket_;  // items grouped by coarse range, their buckets (N)
  std::vector<int> order_;             // items in bucket order (N)
  std::vector<int> start_;             // first slot of each bucket (buckets + 1)
};

}  // namespace mfswarm::detail
