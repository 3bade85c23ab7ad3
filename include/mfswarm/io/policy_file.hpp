#pragma once
// policy.h5: the PolicyTable on its (t, x[, y]) grid, readable without the C++ code. A policy
// group is the root of a policy file or `policy` in a run, tune or point file; its datasets,
// dimensions, units and attributes are the tables of docs/outputs.md, "Policy file", which the
// docs' test checks against written files. Its floor attributes: floor_attributes.hpp.
#include <string>

#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/policy/storage.hpp"

namespace mfswarm::io {

// The policy layout as data: what write_policy writes, and what the Python module's
// Policy.to_xarray() shows over the table's own memory, names and attributes alike.
struct PolicyAxis {
  std::string name;    // time, x, y (uniform: origin and step attributes) or component
  UniformAxis axis;    // the points; component: 0, 1, .. (index = true)
  bool index = false;  // an int64 index axis without coordinates (write_index_axis)
  std::string units, description;
};
struct PolicyArray {
  std::string name;
  std::vector<std::string> dims;                // dimension (axis) names, outermost first
  const std::vector<double>* values = nullptr;  // the table's own, row-major over `dims` (every
                                                // time level; the file keeps every k-th)
  std::string units, description;
};
struct PolicyLayout {
  std::vector<Attribute> attributes;  // of the policy group
  std::vector<PolicyAxis> axes;       // time on the table's kept levels (time_stride)
  std::vector<PolicyArray> arrays;    // per-level fields, then expected_rate, collision_fraction
};
// The layout of `table` stored on every `time_stride`-th level (1: every level).
PolicyLayout policy_layout(const PolicyTable& table, int time_stride = 1);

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

// A policy file's content into its empty root `root`: provenance (kind "policy"; config from
// table.config_yaml) and the policy at the root. `provenance.config_yaml` is ignored: the table
// carries its own config.
void write_policy_file(const h5::Group& root, const PolicyTable& table,
                       const Provenance& provenance, int compression, const PolicyStorage& storage);

// Atomically writes a policy file (write_policy_file), stored as storage_for(table) says unless
// `storage` is given.
void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression = 0);
void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression, const PolicyStorage& storage);

// Reads the policy of a policy file, or of a run file that embeds one in group `policy`.
// Throws InputError for a missing, non-HDF5, truncated, corrupt or incomplete file.
PolicyTable load_policy_file(const std::string& path, PolicyFields fields = PolicyFields::all);

}  // namespace mfswarm::io
