#pragma once
// Zeng, Xu and Zhang's rotary-wing airframe (Table I) with a given loiter radius, written out here
// rather than taken from the config's defaults, for the airframe layer's tests.
#include "mfswarm/airframe/spec.hpp"

namespace mfswarm::test {

inline AirframeSpec zeng(double loiter_radius = 30.0) {
  AirframeSpec a;
  a.model = AirframeModel::rotary_wing;
  a.blade_power = 79.86;
  a.induced_power = 88.63;
  a.tip_speed = 120.0;
  a.induced_velocity = 4.03;
  a.drag_ratio = 0.6;
  a.air_density = 1.225;
  a.rotor_solidity = 0.05;
  a.rotor_area = 0.503;
  a.max_airspeed = 30.0;
  a.loiter_radius = loiter_radius;
  a.max_acceleration = 5.0;
  return a;
}

}  // namespace mfswarm::test
