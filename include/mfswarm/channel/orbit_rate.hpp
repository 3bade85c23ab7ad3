#pragma once
// The expected rate of a loitering UAV's link (airframe/loiter.hpp), averaged over its orbit:
// a UAV that circles at radius r about a centre at horizontal distance d from its user sees
// d2D(theta) = sqrt(d^2 + r^2 + 2 d r cos theta), so over a whole orbit
//   E_orbit[R](d) = (1/pi) int_0^pi E[R](sqrt(d^2 + r^2 + 2 d r cos theta)) dtheta.
// The game prices a loitering UAV's energy against this rate at its centre, the position it
// controls (docs/model.md section 5); the agents see the rate of their actual position.
// Tabulated once: E[R] on fine d2D nodes, then the orbit average of that table by the midpoint
// rule in theta (smooth and periodic, so spectral), linear in d between the table's nodes.
#include <vector>

#include "mfswarm/channel/channel.hpp"

namespace mfswarm {

class OrbitRate {
 public:
  OrbitRate() = default;
  // For centres up to d2D = top [m] and a loiter of radius r > 0 [m].
  OrbitRate(const ChannelParams& c, double radius, double top);
  double at(double d2d) const;  // E_orbit[R] at the centre's d2D [bit/s]
  double radius() const { return radius_; }

 private:
  double radius_ = 0.0, step_ = 1.0;
  std::vector<double> table_;  // E_orbit[R] at d = k step_ [bit/s]
};

// Midpoints of (0, pi) in the orbit average [-].
inline constexpr int kOrbitRateNodes = 64;

// The same by direct evaluation of E[R] at every node (the reference of the table) [bit/s].
double orbit_expected_rate(const ChannelParams& c, double d2d, double radius,
                           int nodes = kOrbitRateNodes);

}  // namespace mfswarm
