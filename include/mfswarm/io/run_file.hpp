#pragma once
// run.h5: the Monte Carlo results, readable without the C++ code (e.g. with h5py).
//
// Layout of a run group (the root of a run file):
//   attributes  seed, replications, num_uavs, dims, seconds; rate_best [bit/s], energy_floor
//               [J/bit] and, for a w_e = 0 run, saving_ceiling and saving_ceiling_ci95 [1], each
//               with a *_units attribute (floor_attributes.hpp)
//   time (nt) [s], replication (R) [1]                                    dimension scales
//   series/<name>/  mean (nt), ci95 (nt), per_replication (R, nt) when stored; the group and each
//                   dataset carry units and description
//   collision_fraction_mf (nt) [1]                                        when a policy was used
//   summaries/<name> (R)  attributes mean, ci95, defined, units, description
//   counters/<name> (R)   int64, units "1"
//   snapshots/time (ns) [s], snapshots/positions (R, ns, N, dims) float [m]   when stored
//   profile/ phase, seconds, calls
// A run file adds the root provenance (kind "run"), and may embed the policy in group `policy`.
#include <string>

#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::io {

// Writes `result` into group `g`; per-replication series only when options.per_replication.
void write_run(const h5::Group& g, const RunResult& result, const StorageOptions& options);

// Reads a run group back (per-replication series stay empty when they were not stored).
// Throws InputError naming the file, the dataset and what is wrong.
RunResult read_run(const h5::Group& g);

// Atomically writes a run file: provenance (kind "run"), the run at the root, and `policy` (when
// not null) in group `policy`.
void save_run_file(const std::string& path, const RunResult& result, const Provenance& provenance,
                   const PolicyTable* policy, const StorageOptions& options);

// Reads the run of a run file. Throws InputError.
RunResult load_run_file(const std::string& path);

}  // namespace mfswarm::io
