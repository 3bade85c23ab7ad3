#include "bucket_sort.hpp"

#include <algorithm>

namespace mfswarm::detail {

SlabBucketSort::SlabBucketSort(int n, int max_buckets)
    : n_(n),
      coarse_(static_cast<std::size_t>(slab_count(n)) * slab_count(std::max(1, max_buckets))),
      range_start_(static_cast<std::size_t>(slab_count(std::max(1, max_buckets))) + 1),
      tmp_(static_cast<std::size_t>(n)),
      tmp_bucket_(static_cast<std::size_t>(n)),
      order_(static_cast<std::size_t>(n)),
      start_(static_cast<std::size_t>(std::max(1, max_buckets)) + 1) {}

void SlabBucketSort::sort(const int* bucket, int buckets, SlabPool* pool,
                          const std::function<void(int, int, int, int)>& finish) {
  const int slabs = slab_count(n_), ranges = slab_count(std::max(1, buckets));
  for_slabs(pool, n_, [&](int s, int i0, int i1) {
    int* cnt = coarse_.data() + static_cast<std::size_t>(s) * ranges;
    std::fill(cnt, cnt + ranges, 0);
    for (int i = i0; i < i1; ++i)
      if (bucket[i] >= 0) ++cnt[bucket[i] / kSlabUavs];
  });
  int m = 0;  // coarse_[s * ranges + r] becomes slab s's first slot in range r
  for (int r = 0; r < ranges; ++r) {
    range_start_[r] = m;
    for (int s = 0; s < slabs; ++s) {
      int& c = coarse_[static_cast<std::size_t>(s) * ranges + r];
      const int k = c;
      c = m;
      m += k;
    }
  }
  range_start_[ranges] = m;
  placed_ = m;
  for_slabs(pool, n_, [&](int s, int i0, int i1) {
    int* cur = coarse_.data() + static_cast<std::size_t>(s) * ranges;
    for (int i = i0; i < i1; ++i) {
      const int b = bucket[i];
      if (b < 0) continue;
      const int k = cur[b / kSlabUavs]++;
      tmp_[k] = i;
      tmp_bucket_[k] = b;
    }
  });
  run_slabs(pool, ranges, [&](int r) {
    const int b0 = r * kSlabUavs, b1 = std::min(std::max(1, buckets), b0 + kSlabUavs);
    const int k0 = range_start_[r], k1 = range_start_[r + 1];
    int* start = start_.data();
    std::fill(start + b0, start + b1, 0);
    for (int k = k0; k < k1; ++k) ++start[tmp_bucket_[k]];
    int at = k0;
    for (int b = b0; b < b1; ++b) {
      const int c = start[b];
      start[b] = at;
      at += c;
    }
    for (int k = k0; k < k1; ++k) order_[start[tmp_bucket_[k]]++] = tmp_[k];
    for (int b = b1 - 1; b > b0; --b) start[b] = start[b - 1];  // back to first slots
    start[b0] = k0;
    if (finish) finish(b0, b1, k0, k1);
  });
  start_[std::max(1, buckets)] = m;
}

}  // namespace mfswarm::detail
