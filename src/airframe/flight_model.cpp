#include "mfswarm/airframe/flight_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mfswarm {
namespace {

constexpr int kCurveIntervals = 2048;  // nodes of the game's curve, 0.01 m/s apart at 20 m/s [-]
constexpr double kMinCap = 1e-3;       // the curve's span when nothing is left for moving [m/s]

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char text[512];
  const int n = std::snprintf(text, sizeof text, f, a, b, c);
  return n < 0 ? std::string() : std::string(text, std::min<size_t>(n, sizeof text - 1));
}

// The curve of a rotary airframe's position speed for a loiter (or hover when l is inactive).
PowerCurve rotary_curve(const RotorPower& rotor, const Loiter& l, double cap) {
  if (l.active())
    return PowerCurve([&](double u) { return orbit_power(rotor, l, u); }, cap, kCurveIntervals);
  return PowerCurve([&](double u) { return rotor.value(u); }, cap, kCurveIntervals);
}

double loiter_cap(const AirframeSpec& a, const Loiter& l) {
  return std::max(kMinCap, a.max_airspeed - (l.active() ? l.speed : 0.0));
}

}  // namespace

FlightModel::FlightModel(const AirframeSpec& a, double a_m) : spec_(a), a_m_(a_m), rotor_(a) {
  if (kinetic()) return;
  speeds_ = rotor_speeds(rotor_, a.max_airspeed);
  if (a.loiter_radius > 0.0) loiter_ = best_loiter(rotor_, a.loiter_radius, a.max_airspeed);
  curve_ = rotary_curve(rotor_, loiter_, loiter_cap(a, loiter_));
}

double FlightModel::speed_cap() const {
  return kinetic() ? std::numeric_limits<double>::infinity() : curve_.cap();
}

double FlightModel::flight_power(double vx, double vy) const {
  const double v2 = vx * vx + vy * vy;
  if (kinetic()) return 0.5 * a_m_ * v2;
  return rotor_.power(std::sqrt(v2), loiter_.load);
}

std::vector<AirframeProblem> FlightModel::problems() const {
  std::vector<AirframeProblem> out;
  if (kinetic()) return out;
  const AirframeSpec& a = spec_;
  if (loiter_.active()) {
    if (!(loiter_.speed < a.max_airspeed))
      out.push_back({"airframe.loiter_radius",
                     fmt("value %g m: its cheapest loiter flies at %.4g m/s, which leaves no "
                         "airspeed for moving under airframe.max_airspeed = %g m/s; raise "
                         "airframe.max_airspeed",
                         a.loiter_radius, loiter_.speed, a.max_airspeed)});
    if (!(loiter_.acceleration < a.max_acceleration))
      out.push_back(
          {"airframe.max_acceleration",
           fmt("value %g m/s^2 is below the loiter's centripetal acceleration V_l^2 / r = "
               "%.4g m/s^2 (airframe.loiter_radius = %g m): the airframe cannot fly its own "
               "loiter; raise airframe.loiter_radius or airframe.max_acceleration",
               a.max_acceleration, loiter_.acceleration, a.loiter_radius)});
    if (out.empty() && (curve_.concave_end() > 0.0 || !curve_.shape_problem().empty())) {
      // The smallest radius whose orbit average is convex, by bisection on the radius.
      double lo = a.loiter_radius, hi = 4.0 * a.loiter_radius;
      auto convex = [&](double r) {
        const Loiter l = best_loiter(rotor_, r, a.max_airspeed);
        const PowerCurve c = rotary_curve(rotor_, l, loiter_cap(a, l));
        return c.concave_end() == 0.0 && c.shape_problem().empty();
      };
      while (!convex(hi) && hi < 1e5) hi *= 2.0;
      for (int it = 0; it < 12; ++it) {
        const double m = 0.5 * (lo + hi);
        (convex(m) ? hi : lo) = m;
      }
      out.push_back({"airframe.loiter_radius",
                     fmt("value %g m: the turn load of so tight a loiter makes its orbit-averaged "
                         "power non-convex in the speed of its centre, so the game's optimum "
                         "would dither between two speeds, which no airframe flies; use a radius "
                         "of at least %.3g m (or 0 to hover)",
                         a.loiter_radius, std::ceil(hi * 10.0) / 10.0)});
    }
  } else if (!curve_.shape_problem().empty()) {
    out.push_back({"airframe.induced_power",
                   "the rotary-wing parameters give a power curve mfswarm cannot minimise "
                   "globally: " +
                       curve_.shape_problem() +
                       "; mfswarm needs P concave near hover with a rising curvature, then "
                       "convex"});
  }
  return out;
}

std::string FlightModel::describe() const {
  if (kinetic())
    return fmt("airframe:  kinetic, 1/2 a_m v^2 with a_m = %g kg (hovering costs nothing)\n",
               a_m_);
  const RotorSpeeds& s = speeds_;
  std::string out = "airframe:  rotary_wing (Zeng, Xu and Zhang 2019)\n";
  out += fmt("  hover:          %.5g W\n", s.hover_power);
  out += fmt("  best endurance: %.4g m/s at %.5g W (the least power)\n", s.endurance_speed,
             s.endurance_power);
  out += fmt("  best range:     %.4g m/s at %.5g J/m (the least energy per metre)\n",
             s.range_speed, s.range_energy);
  if (loiter_.active())
    out += fmt("  loiter:         radius %g m at %.4g m/s", loiter_.radius, loiter_.speed) +
           fmt(", %.4g W, turn %.3g m/s^2", loiter_.power, loiter_.acceleration) +
           fmt(" (load factor %.4f)\n", loiter_.load);
  else
    out += "  loiter:         none: a UAV hovers to hold its place (a relaxed control where\n"
           "                  flying beats hovering; docs/airframes.md)\n";
  out += fmt("  speed bound:    %.4g m/s for the position (max airspeed %g m/s)\n", speed_cap(),
             spec_.max_airspeed);
  out += fmt("  acceleration:   at most %g m/s^2\n", spec_.max_acceleration);
  return out;
}

}  // namespace mfswarm
