#pragma once
// An uninitialised array of doubles for the solver's space-time history (megabytes each).
// On Linux it asks for transparent huge pages: the first touch of 4 KiB pages costs a page
// fault each, which for the Anderson history alone is about 20 000 faults per solve.
#include <cstddef>
#include <cstdlib>
#include <new>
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

  void resize(std::size_t n) {
    std::free(data_);
    constexpr std::size_t kHuge = std::size_t{2} << 20;  // 2 MiB
    const std::size_t bytes = (n * sizeof(double) + kHuge - 1) / kHuge * kHuge;
    data_ = static_cast<double*>(std::aligned_alloc(kHuge, bytes));
    if (!data_) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(data_, bytes, MADV_HUGEPAGE);  // a hint; without it the buffer works the same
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
  double* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace mfswarm::detail
