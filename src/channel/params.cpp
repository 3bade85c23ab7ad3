// ChannelParams from a Scenario: unit conversion and the validity checks of the channel model.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

void check_nodes(std::vector<Problem>& out, const std::string& key, int n) {
  if (n < 1 || n > kMaxQuadratureNodes)
    out.push_back({key,
                   "is " + std::to_string(n) + "; allowed 1.." +
                       std::to_string(kMaxQuadratureNodes) + " nodes",
                   {}});
}

}  // namespace

ChannelParams ChannelParams::from(const Scenario& s) {
  const Channel& ch = s.channel;
  ChannelParams c;
  c.scenario = ch.scenario;
  c.carrier_ghz = ch.carrier_ghz;
  c.tx_power_w = dbm_to_watt(ch.tx_power_dbm);
  c.noise_w_per_hz = dbm_to_watt(ch.noise_dbm_per_hz);  // dBm/Hz -> W/Hz
  c.bandwidth_hz = bandwidth_per_uav(s);
  c.altitude = s.geometry.altitude;
  c.user_height = s.users.height;
  c.shadowing = ch.shadowing;
  c.shadow_sigma_db = ch.shadow_sigma_db;
  c.fading = ch.fading;
  c.hermite_nodes = ch.hermite_nodes;

  std::vector<Problem> problems;
  const ChannelValidity& v = channel_validity(c.scenario);
  const std::string model = std::string("the 3GPP ") + v.name + " model";
  const double h = c.altitude;
  const bool altitude_ok = h > v.altitude_min && h <= v.altitude_max;
  if (!altitude_ok)
    problems.push_back({"geometry.altitude",
                        "UAV altitude " + num(h) + " m is outside " + model + "'s range " +
                            num(v.altitude_min) + " m < h <= " + num(v.altitude_max) + " m",
                        {}});
  if (!(c.user_height >= 0.0) || (altitude_ok && !(c.user_height < h)))
    problems.push_back({"users.height",
                        "user height " + num(c.user_height) +
                            " m must be >= 0 and below the UAV "
                            "altitude " +
                            num(h) + " m",
                        {}});
  const FarthestLink far = farthest_link(s);
  if (!(far.d2d <= v.d2d_max))
    problems.push_back({far.key,
                        "the largest horizontal UAV-user distance over the domain and the user "
                        "area is " +
                            num(far.d2d) + " m; " + model + " holds for d2D <= " + num(v.d2d_max) +
                            " m",
                        {}});
  if (!(c.carrier_ghz > 0.0))
    problems.push_back(
        {"channel.carrier_ghz", "carrier " + num(c.carrier_ghz) + " GHz must be > 0", {}});
  if (!(c.bandwidth_hz > 0.0) || !std::isfinite(c.bandwidth_hz))
    problems.push_back({ch.bandwidth_mode == BandwidthMode::shared ? "channel.bandwidth_total_hz"
                                                                   : "channel.bandwidth_per_uav_hz",
                        "per-UAV bandwidth " + num(c.bandwidth_hz) + " Hz must be > 0",
                        {}});
  if (c.shadowing == ShadowingModel::paper && !(c.shadow_sigma_db >= 0.0))
    problems.push_back({"channel.shadow_sigma_db",
                        "shadowing std " + num(c.shadow_sigma_db) + " dB must be >= 0",
                        {}});
  check_nodes(problems, "channel.hermite_nodes", ch.hermite_nodes);
  check_nodes(problems, "channel.user_nodes", ch.user_nodes);
  if (!problems.empty()) throw InputError(std::move(problems));
  return c;
}

}  // namespace mfswarm
