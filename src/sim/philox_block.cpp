// The dispatch of philox_block.hpp and its scalar tail (Random123's own Philox4x32).
#include "philox_block.hpp"

#include <Random123/philox.h>

namespace mfswarm::detail {

void philox_block(const PhiloxBlock& b, int count, std::uint32_t* w0, std::uint32_t* w1,
                  std::uint32_t* w2, std::uint32_t* w3, bool wide) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  int q = wide && avx2 ? philox_avx2(b, count, w0, w1, w2, w3) : 0;
  const r123::Philox4x32::key_type key = {{b.k0, b.k1}};
  for (; q < count; ++q) {
    const r123::Philox4x32::ctr_type ctr = {
        {b.first + static_cast<std::uint32_t>(q), b.c1, b.c2, b.c3}};
    const r123::Philox4x32::ctr_type w = r123::Philox4x32()(ctr, key);
    w0[q] = w[0];
    w1[q] = w[1];
    w2[q] = w[2];
    w3[q] = w[3];
  }
}

}  // namespace mfswarm::detail
