// The median of the per-UAV energy per bit on the slab pool: a radix-style selection on the
// values' order-preserving 64-bit keys instead of std::nth_element over all N values (serial,
// ~1 ms a step at N = 1e5). (1) per slab, the smallest and largest key; (2) per slab, a histogram
// of (key - min) >> shift over kBins bins; (3) the bins holding the middle ranks, from the
// histograms' sums; (4) each slab copies its keys of those bins to its place in a small buffer
// (offsets from the per-slab counts); (5) std::nth_element on that buffer. The result is the
// order statistic itself, so it is the same value as a selection over all N, for any thread count.
#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include "sim_internal.hpp"

namespace mfswarm {
namespace {

constexpr int kBinBits = 12;
constexpr int kBins = 1 << kBinBits;

// Keys in the order of the values: for non-negative doubles the bits with the sign set, for
// negative ones the bits inverted (so -0 sorts just below +0, NaN beyond the infinities).
inline std::uint64_t key_of(double v) {
  const auto b = std::bit_cast<std::uint64_t>(v);
  return (b >> 63) != 0 ? ~b : b | (std::uint64_t{1} << 63);
}
inline double value_of(std::uint64_t k) {
  return std::bit_cast<double>((k >> 63) != 0 ? k & ~(std::uint64_t{1} << 63) : ~k);
}

}  // namespace

void MedianScratch::allocate(int n) {
  const int slabs = slab_count(n);
  hist.assign(static_cast<std::size_t>(slabs) * kBins, 0);
  keys.assign(static_cast<std::size_t>(n), 0);
  pick.assign(static_cast<std::size_t>(n), 0);
  span.assign(static_cast<std::size_t>(slabs), {});
}

namespace detail {

double median(const double* v, int n, SlabPool* pool, MedianScratch& m) {
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  const int slabs = slab_count(n);
  for_slabs(pool, n, [&](int s, int i0, int i1) {
    std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
    for (int i = i0; i < i1; ++i) {
      const std::uint64_t k = key_of(v[i]);
      m.keys[i] = k;
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
    m.span[s] = {lo, hi};
  });
  std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
  for (int s = 0; s < slabs; ++s) {
    lo = std::min(lo, m.span[s][0]);
    hi = std::max(hi, m.span[s][1]);
  }
  const int shift = std::max(0, static_cast<int>(std::bit_width(hi - lo)) - kBinBits);
  for_slabs(pool, n, [&](int s, int i0, int i1) {
    std::uint32_t* h = m.hist.data() + static_cast<std::size_t>(s) * kBins;
    std::memset(h, 0, sizeof(std::uint32_t) * kBins);
    for (int i = i0; i < i1; ++i) ++h[(m.keys[i] - lo) >> shift];
  });
  // The ranks wanted: the middle one, and for even N also the one below it.
  const std::int64_t r_hi = n / 2, r_lo = n % 2 == 1 ? r_hi : r_hi - 1;
  int bin_lo = -1, bin_hi = -1;
  std::int64_t below = 0, seen = 0;
  for (int b = 0; b < kBins && bin_hi < 0; ++b) {
    std::int64_t c = 0;
    for (int s = 0; s < slabs; ++s) c += m.hist[static_cast<std::size_t>(s) * kBins + b];
    if (bin_lo < 0 && seen + c > r_lo) {
      bin_lo = b;
      below = seen;
    }
    if (seen + c > r_hi) bin_hi = b;
    seen += c;
  }
  // Slab s's keys in bins [bin_lo, bin_hi] go to pick[at_s ...), in slab order.
  std::int64_t at = 0;
  for (int s = 0; s < slabs; ++s) {
    const std::uint32_t* h = m.hist.data() + static_cast<std::size_t>(s) * kBins;
    std::int64_t c = 0;
    for (int b = bin_lo; b <= bin_hi; ++b) c += h[b];
    m.span[s][0] = static_cast<std::uint64_t>(at);
    at += c;
  }
  const std::uint64_t k_lo = static_cast<std::uint64_t>(bin_lo),
                      k_hi = static_cast<std::uint64_t>(bin_hi);
  // Branch-free: every key is staged and the cursor advances only for the picked ones (which
  // bins hold the middle ranks changes with the data, so a branch on it is mispredicted often).
  for_slabs(pool, n, [&](int s, int i0, int i1) {
    std::uint64_t* out = m.pick.data() + m.span[s][0];
    const std::uint64_t* keys = m.keys.data();
    constexpr int kStage = 256;
    std::uint64_t stage[kStage];
    for (int c0 = i0; c0 < i1; c0 += kStage) {
      const int c1 = std::min(i1, c0 + kStage);
      int picked = 0;
      for (int i = c0; i < c1; ++i) {
        const std::uint64_t k = keys[i];
        stage[picked] = k;
        picked += ((k - lo) >> shift) - k_lo <= k_hi - k_lo ? 1 : 0;
      }
      std::memcpy(out, stage, sizeof(std::uint64_t) * static_cast<std::size_t>(picked));
      out += picked;
    }
  });
  std::uint64_t* p = m.pick.data();
  const std::int64_t mid = r_hi - below;
  std::nth_element(p, p + mid, p + at);
  const double upper = value_of(p[mid]);
  if (r_lo == r_hi) return upper;
  return 0.5 * (value_of(*std::max_element(p, p + mid)) + upper);
}

}  // namespace detail
}  // namespace mfswarm
