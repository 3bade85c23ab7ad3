#pragma once
// The energy-per-bit floor and the saving ceiling as attributes (docs/model.md section 13), each
// beside a `<name>_units` attribute: rate_best [bit/s], energy_floor [J/bit]; for a rotary
// airframe hover_floor [J/bit], and under a loiter loiter_rate_best [bit/s] and loiter_floor
// [J/bit]; where it was computed (mfswarm ceiling) energy_floor_move [J/bit]; for a w_e = 0
// baseline saving_ceiling and saving_ceiling_ci95 [1]. Shared by the policy, run, point and tune
// layouts.
#include <vector>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::io {

// The floor's attributes; a kinetic airframe's (hover_floor = energy_floor) only the first four.
std::vector<Attribute> energy_floor_attributes(const EnergyFloor& f);
void write_energy_floor(const h5::Node& n, const EnergyFloor& f);
void write_saving_ceiling(const h5::Node& n, const SavingCeiling& c);

// The ceiling on any saving against `run`, from its time-averaged swarm energy per bit and CI;
// NaN unless the run is a baseline with a known floor.
SavingCeiling run_saving_ceiling(const RunResult& run);

// The floor, the ceiling (when the run is a baseline) of a run: what a point or tune file's root
// repeats of its `run` group.
void write_run_floor(const h5::Node& n, const RunResult& run);

// Reads the floor's attributes; rate_best and energy_floor 0 when absent (files from before they
// were stored), hover_floor = energy_floor and the loiter's 0 when absent (kinetic, or older),
// energy_floor_move 0 when absent (not computed).
EnergyFloor read_energy_floor(const h5::Node& n);

}  // namespace mfswarm::io
