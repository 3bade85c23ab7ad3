#pragma once
// A sweep: block with an equal-reliability (`match:`) variant, for the sweep spec and sweep tests.
#include <string>

namespace mfswarm::test {

// A sweep block with a matched baseline variant; `extra` ends its last variant.
inline std::string match_block(const std::string& extra) {
  return "sweep:\n"
         "  key: mfg.gamma\n"
         "  values: [1, 10]\n"
         "  variants:\n"
         "    - name: gust\n"
         "    - name: gust_matched\n"
         "      set: {costs.w_e: 0}\n"
         "      match: gust\n" +
         extra;
}

}  // namespace mfswarm::test
