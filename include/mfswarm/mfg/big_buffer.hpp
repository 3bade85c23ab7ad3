#pragma once
// An uninitialised array of doubles for the solver's space-time history (megabytes each).
// On Linux it asks for transparent huge pages: the first touch of 4 KiB pages costs a page
// fault each, which for the Anderson history alone is about 20 000 faults per solve.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#include "mfswarm/core/thread_team.hpp"
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mfswarm::detail {

class BigBuffer {
 public:
  BigBuffer() = default;
  explicit BigBuffer(std::size_t n) { resize(n); }
  ~BigBuffer() { std::free(data_); }
  BigBuffer(const BigBuffer&) = delete;
  BigBuffer& operator=(const BigBuffer&) = delete;

  // The bytes a buffer of n doubles takes: whole huge pages.
  static std::size_t bytes(std::size_t n) {
    return (n * sizeof(double) + kHuge - 1) / kHuge * kHuge;
  }

  void resize(std::size_t n) {
    std::free(data_);
    data_ = static_cast<double*>(std::aligned_alloc(kHuge, bytes(n)));
    if (!data_) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(data_, bytes(n), MADV_HUGEPAGE);  // a hint; without it the buffer works the same
#endif
    size_ = n;
  }
  double* data() { return data_; }
  const double* data() const { return data_; }
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

 private:
  static constexpr std::size_t kHuge = std::size_t{2} << 20;  // 2 MiB
  double* data_ = nullptr;
  std::size_t size_ = 0;
};

// Asks for transparent huge pages on the whole 2 MiB pages of `bytes` from p where the kernel
// grants them (a hint; without it the memory works the same).
inline void advise_huge([[maybe_unused]] const void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;  // 2 MiB
  const auto begin = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (begin + kHuge - 1) / kHuge * kHuge;
  const std::uintptr_t hi = (begin + bytes) / kHuge * kHuge;
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

// v emptied, with room for n values on transparent huge pages where the kernel grants them: the
// allocation (glibc maps large blocks straight from the kernel, untouched) is advised before its
// first touch. The solver's space-time fields are gigabytes, and their first touch in 4 KiB pages
// was seconds of page faults per solve at dx = 1 m.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(n);
  advise_huge(v.data(), n * sizeof(T));
}

// v.assign(n, value) on huge pages (reserve_huge). With a team of more than one thread the
// first touch of the new pages, where the kernel zeroes each one (in a virtual machine about a
// second per 2 GB, most of a fine plane's setup), is split over its members before the assign
// runs over the resident pages; the reserved storage is plain memory of numbers, so writing
// zeros there first changes nothing the assign does not overwrite.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, T value, ThreadTeam* team = nullptr) {
  reserve_huge(v, n);
  if (team && team->size() > 1 && n > 0) {
    auto* bytes = reinterpret_cast<unsigned char*>(v.data());
    const std::size_t total = n * sizeof(T), parts = static_cast<std::size_t>(team->size());
    team->each([&](int t) {
      const std::size_t lo = total * static_cast<std::size_t>(t) / parts;
      const std::size_t hi = total * static_cast<std::size_t>(t + 1) / parts;
      std::memset(bytes + lo, 0, hi - lo);
    });
  }
  v.assign(n, value);
}

// Hands the whole pages inside the addresses [lo, hi) back to the kernel (they read as zero
// afterwards); returns where the released pages start, hi rounded down when none is whole.
// Without Linux's madvise it releases nothing.
inline std::uintptr_t drop_pages(std::uintptr_t lo, std::uintptr_t hi) {
#if defined(__linux__) && defined(MADV_DONTNEED)
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  lo = (lo + page - 1) / page * page;
  hi = hi / page * page;
  if (hi <= lo) return hi;
  madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
  return lo;
#else
  (void)lo;
  return hi;
#endif
}

// v.assign(n, 0.0) on huge pages that are handed back to the kernel as soon as they are zeroed, so
// only the pages written later become resident. The final pass fills the table from its last
// level down while it releases the fields it has consumed (TailRelease), so the two never need to
// be resident in full at once.
inline void assign_zero_untouched(std::vector<double>& v, std::size_t n) {
  reserve_huge(v, n);
  constexpr std::size_t kChunk = std::size_t{1} << 21;  // values zeroed before each release
  while (v.size() < n) {
    const std::size_t from = v.size(), count = std::min(kChunk, n - from);
    v.insert(v.end(), count, 0.0);
    drop_pages(reinterpret_cast<std::uintptr_t>(v.data() + from),
               reinterpret_cast<std::uintptr_t>(v.data() + from + count));
  }
}

// Hands the consumed tail of a space-time field back to the kernel, level by level from the end:
// from(i) releases the whole pages of v[i ..] not yet released (they read as zero afterwards, and
// nothing reads them again).
template <class T>
class TailRelease {
 public:
  explicit TailRelease(std::vector<T>& v)
      : begin_(reinterpret_cast<std::uintptr_t>(v.data())),
        released_(reinterpret_cast<std::uintptr_t>(v.data() + v.size())) {}
  void from(std::size_t i) { released_ = drop_pages(begin_ + i * sizeof(T), released_); }

 private:
  std::uintptr_t begin_;
  std::uintptr_t released_;  // the released pages start here (the end before any)
};

}  // namespace mfswarm::detail
