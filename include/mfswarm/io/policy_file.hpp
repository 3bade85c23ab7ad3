#pragma once
// policy.h5: the PolicyTable on its (t, x[, y]) grid, readable without the C++ code. A policy
// group is the root of a policy file or `policy` in a run, tune or point file; its datasets,
// dimensions, units and attributes are the tables of docs/outputs.md, "Policy file", which the
// docs' test checks against written files. Its floor attributes: floor_attributes.hpp.
#include <string>

#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/policy/storage.hpp"

namespace mfswarm::io {

// Writes `table` into group `g` (which should be empty), stored as storage_for(table) says, or as
// `storage` says. Throws h5::WriteError (also for a time_stride that does not divide nt - 1).
void write_policy(const h5::Group& g, const PolicyTable& table, int compression = 0);
void write_policy(const h5::Group& g, const PolicyTable& table, int compression,
                  const PolicyStorage& storage);

// Reads a policy from group `g` (only the fields `fields` names) and validates shapes, axes and
// finiteness (check()). Throws InputError naming the file, the dataset and what to do.
PolicyTable read_policy(const h5::Group& g, PolicyFields fields = PolicyFields::all);

// What a sweep point keeps of its policy by default: the attributes and solver group of
// write_policy, `x` (and `y`), `expected_rate`, and `density` (single precision) and
// `collision_fraction` on a coarse `time` axis of at most `max_time_levels` levels (every k-th
// level of the table, the last one included when it falls on the stride). The group carries
// `overview = 1` and `time_stride = k`; read_policy refuses it (it cannot steer a simulation).
void write_policy_overview(const h5::Group& g, const PolicyTable& table, int compression,
                           int max_time_levels = 201);

// Atomically writes a policy file: provenance (kind "policy"; config from table.config_yaml) and
// the policy at the root. `provenance.config_yaml` is ignored: the table carries its own config.
void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression = 0);
void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression, const PolicyStorage& storage);

// Reads the policy of a policy file, or of a run file that embeds one in group `policy`.
// Throws InputError for a missing, non-HDF5, truncated, corrupt or incomplete file.
PolicyTable load_policy_file(const std::string& path, PolicyFields fields = PolicyFields::all);

}  // namespace mfswarm::io
