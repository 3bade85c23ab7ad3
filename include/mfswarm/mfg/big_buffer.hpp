#pragma once
// An uninitialised array of doubles for the solver's space-time history (megabytes each).
// On Linux it asks for transparent huge pages: the first touch of 4 KiB pages costs a page
// fault each, which for the Anderson history alone is about 20 000 faults per solve.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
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

// v.assign(n, value) with the buffer on transparent huge pages where the kernel grants them: the
// allocation (glibc maps large blocks straight from the kernel, untouched) is advised before its
// first touch. The solver's space-time fields are gigabytes, and their first touch in 4 KiB pages
// was seconds of page faults per solve at dx = 1 m.
inline void assign_huge(std::vector<double>& v, std::size_t n, double value) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;  // 2 MiB
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t lo = (begin + kHuge - 1) / kHuge * kHuge;
  const std::uintptr_t hi = (begin + n * sizeof(double)) / kHuge * kHuge;
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // a hint
#endif
  v.assign(n, value);
}

}  // namespace mfswarm::detail
