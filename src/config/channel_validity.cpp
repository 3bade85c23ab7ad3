// The validity ranges of the channel models and the largest UAV-user distance they are checked
// against (scenario.hpp).
#include <array>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {
namespace {

// In ChannelScenario's order. Table B-2 (path loss; Table B-1's LOS probability covers the same
// heights): UMi-AV and UMa-AV 22.5 m < h <= 300 m, d2D <= 4 km; RMa-AV 10 m < h <= 300 m,
// d2D <= 10 km.
constexpr std::array<ChannelValidity, 3> kValidity{{
    {"UMi-AV", 22.5, 300.0, 4000.0},
    {"UMa-AV", 22.5, 300.0, 4000.0},
    {"RMa-AV", 10.0, 300.0, 10000.0},
}};

}  // namespace

const ChannelValidity& channel_validity(ChannelScenario scenario) {
  const auto i = static_cast<std::size_t>(scenario);
  return kValidity[i < kValidity.size() ? i : 0];
}

double max_d2d(const Scenario& s) { return farthest_link(s).d2d; }

}  // namespace mfswarm
