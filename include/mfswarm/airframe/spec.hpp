#pragma once
// What an airframe costs to fly: the parameters behind `airframe.*` (docs/model.md section 5,
// docs/airframes.md). Plain data; config/defaults.cpp gives the values and config/validate.cpp
// checks them (with flight_model.hpp's physical checks).
namespace mfswarm {

// kinetic: the paper's 1/2 a_m |v|^2 added to the radio's power (hovering is free).
// rotary_wing: the propulsion power of a multirotor in level flight (Zeng, Xu and Zhang, "Energy
// Minimization for Wireless Communication With Rotary-Wing UAV", IEEE Trans. Wireless Commun.
// 18(4), 2019, eq. (12)), with the load factor of a turn in its induced power.
enum class AirframeModel { kinetic, rotary_wing };

struct AirframeSpec {
  AirframeModel model{};
  double blade_power{};       // P0: blade profile power in hover [W]
  double induced_power{};     // P_i: induced power in hover [W]
  double tip_speed{};         // U_tip: rotor blade tip speed [m/s]
  double induced_velocity{};  // v0: mean rotor induced velocity in hover [m/s]
  double drag_ratio{};        // d0: fuselage drag ratio [-]
  double air_density{};       // rho [kg/m^3]
  double rotor_solidity{};    // s [-]
  double rotor_area{};        // A: rotor disc area [m^2]
  double max_airspeed{};      // the largest airspeed the airframe flies [m/s]
  // How a UAV holds its place: 0 hovers; > 0 circles at this radius around its position (the
  // game's position is the circle's centre), the whole swarm in one phase [m].
  double loiter_radius{};
  double max_acceleration{};  // the largest change of the control velocity per second [m/s^2]
};

inline constexpr double kStandardGravity = 9.80665;  // g [m/s^2]

}  // namespace mfswarm
