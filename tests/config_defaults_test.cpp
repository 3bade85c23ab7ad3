// Every default of paper_defaults(), key by key, against the paper's Section IV (and docs/model.md
// where the paper is silent); and the defaults pass validation.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace {

TEST(ConfigDefaults, EveryFieldHasThePapersValue) {
  // Enumerators and booleans by index (scenario.hpp order); the map must name every key.
  const std::map<std::string, double> expected{
      {"geometry.dims", 1},
      {"geometry.altitude", 300},
      {"geometry.x_min", 0},
      {"geometry.x_max", 300},
      {"geometry.y_min", 0},
      {"geometry.y_max", 300},
      {"geometry.num_uavs", 100},
      {"geometry.safety_distance", 2.5},
      {"users.center_x", 150},
      {"users.center_y", 150},
      {"users.extent", 60},
      {"users.height", 0},
      {"users.types", 0},
      {"users.type_count", 2},
      {"users.pairing", 0},
      {"initial.mean_x", 210},
      {"initial.mean_y", 150},
      {"initial.std", std::sqrt(30.0)},
      {"wind.model", 0},
      {"wind.mean_x", -3},
      {"wind.mean_y", 0},
      {"wind.eta", 0.1},
      {"wind.theta", 1},
      {"wind.sigma_u", 0.1},
      {"wind.common_share", 0},
      {"channel.scenario", 0},
      {"channel.carrier_ghz", 2},
      {"channel.tx_power_dbm", 23},
      {"channel.noise_dbm_per_hz", -173},
      {"channel.bandwidth_mode", 0},
      {"channel.bandwidth_total_hz", 20e6},
      {"channel.bandwidth_per_uav_hz", 200e3},
      {"channel.shadowing", 0},
      {"channel.shadow_sigma_db", 8},
      {"channel.fading", 0},
      {"channel.hermite_nodes", 20},
      {"channel.user_nodes", 16},
      {"channel.consistency", 0},
      {"costs.w_e", 1},
      {"costs.w_f", 1},
      {"costs.a_e", 0},
      {"costs.a_m", 1},
      {"costs.rate_unit", 1e6},
      {"costs.congestion", 0},
      {"costs.w_c", 1},
      {"costs.collision_width", 1.25},
      {"costs.baseline", 0},
      {"airframe.model", 0},
      {"airframe.blade_power", 79.86},
      {"airframe.induced_power", 88.63},
      {"airframe.tip_speed", 120},
      {"airframe.induced_velocity", 4.03},
      {"airframe.drag_ratio", 0.6},
      {"airframe.air_density", 1.225},
      {"airframe.rotor_solidity", 0.05},
      {"airframe.rotor_area", 0.503},
      {"airframe.max_airspeed", 30},
      {"airframe.loiter_radius", 30},
      {"airframe.max_acceleration", 5},
      {"time.horizon", 40},
      {"mfg.gamma", 10},
      {"mfg.beta", 0.5},
      {"mfg.dx", 0.5},
      {"mfg.dt", 0.05},
      {"mfg.scheme", 2},
      {"mfg.iteration", 1},
      {"mfg.tolerance", 1e-6},
      {"mfg.max_iterations", 300},
      {"mfg.damping", 0.5},
      {"mfg.anderson_window", 10},
      {"mfg.anderson_mixing", 1.0},
      {"mfg.control_tolerance", 1e-12},
      {"mfg.control_max_iterations", 500},
      {"mfg.table_every", 1},
      {"mfg.plain_mixing", 0.0},
      {"mfg.coarse_grids", 0},
      {"mfg.checkpoint_every", 0},
      {"mfg.velocity_storage", 0},
      {"sim.dt", 0.05},
      {"sim.replications", 50},
      {"sim.seed", 1},
      {"sim.control", 0},
      {"sim.local_rate", 0},
      {"sim.collision_every", 1},
      {"sim.collision_engine", 4},
      {"sim.snapshot_every", 0},
      {"sim.cs_alignment", 1},
      {"sim.cs_repulsion", 0},
      {"sim.cs_repulsion_exponent", 1.5},
      {"sim.cs_velocity_std", 0.5},
      {"sim.cs_method", 0},
      {"output.compression", 4},
      {"output.per_replication", 1},
  };
  const Scenario s = paper_defaults();
  EXPECT_EQ(expected.size(), scenario_fields().size());
  for (const Field& f : scenario_fields()) {
    const auto it = expected.find(std::string(f.key));
    ASSERT_NE(it, expected.end()) << "no expected default for " << f.key;
    EXPECT_EQ(f.get(s), it->second) << f.key;
  }
  // The enumerators named in the paper, spelled out.
  EXPECT_EQ(s.wind.model, WindModel::brownian);
  EXPECT_EQ(s.channel.shadowing, ShadowingModel::paper);
  EXPECT_EQ(s.mfg.scheme, FpkScheme::weno5);
  EXPECT_EQ(s.mfg.iteration, Iteration::anderson);
  EXPECT_DOUBLE_EQ(bandwidth_per_uav(s), 200e3);  // "B = 20/N MHz" with N = 100
}

TEST(ConfigDefaults, PassValidation) {
  const std::vector<Problem> problems = validate(paper_defaults());
  for (const Problem& p : problems) ADD_FAILURE() << p.str();
  EXPECT_TRUE(problems.empty());
}

}  // namespace
}  // namespace mfswarm
