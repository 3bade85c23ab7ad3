#pragma once
// run.h5: the Monte Carlo results, readable without the C++ code (e.g. with h5py). A run group
// is the root of a run file or `run` in a tune or point file; its layout is the tables of
// docs/outputs.md, "Run file", which the docs' test checks against written files. Its floor and
// ceiling attributes: floor_attributes.hpp.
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

// A run file's content into its empty root `root`: provenance (kind "run"), the run at the root,
// and `policy` (when not null) in group `policy`.
void write_run_file(const h5::Group& root, const RunResult& result, const Provenance& provenance,
                    const PolicyTable* policy, const StorageOptions& options);

// Atomically writes a run file (write_run_file).
void save_run_file(const std::string& path, const RunResult& result, const Provenance& provenance,
                   const PolicyTable* policy, const StorageOptions& options);

// Reads the run of a run file. Throws InputError.
RunResult load_run_file(const std::string& path);

}  // namespace mfswarm::io
