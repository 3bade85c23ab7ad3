#pragma once
// What every mfswarm output file carries at its root: who wrote it, when, from which config.
//   software = "mfswarm", version (core/version.hpp), created (UTC ISO 8601),
//   kind ("policy", "run", "sweep"), config (the effective YAML text), command and warnings
//   (optional).
#include <string>

#include "mfswarm/io/h5.hpp"

namespace mfswarm::io {

struct Provenance {
  std::string config_yaml;  // effective config, YAML text (dump_yaml); skipped when empty
  std::string command;      // command line that wrote the file; skipped when empty
  std::string warnings{};   // root attribute `warnings`, one per line; skipped when empty
};

// How datasets are stored (scenario.output).
struct StorageOptions {
  int compression = 0;          // gzip level 0..9 [-]
  bool per_replication = true;  // run files: store per-replication series (R x nt)
};

// Current time, UTC, ISO 8601 to the second: "2026-05-01T12:00:00Z".
std::string utc_now_iso8601();

// Writes software, version, created, kind, and config / command when non-empty, on `root`.
void write_provenance(const h5::Group& root, const std::string& kind, const Provenance& p);

// Checks that `file` was written by mfswarm (root attribute software = "mfswarm") and returns
// its kind attribute. Throws InputError naming the file and what is wrong otherwise.
std::string read_kind(const h5::File& file);

}  // namespace mfswarm::io
