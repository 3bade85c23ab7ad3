#pragma once
// Where a sweep's results live: one HDF5 file per point in a folder (study.points/<name>.h5,
// kind "sweep_point"), plus an index (study.h5, kind "sweep") whose `points/<name>` are external
// links to the points' roots; the layout is docs/outputs.md, "Sweep index and point files".
//
// Each point costs one file written once, so a sweep's I/O is linear in its number of points.
// The folder is the truth: a point is complete when its file exists (a file appears only by an
// atomic rename). The index is rewritten atomically at the start and the end of every run, so it
// may lag behind the folder after a kill; readers that want every point list the folder
// (complete_points).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/provenance.hpp"

namespace mfswarm::io {

// What makes two sweeps the same: the effective base config and the canonical sweep text.
struct SweepIdentity {
  std::string config_yaml;
  std::string sweep_yaml;
  std::string sweep_key;
};

// The axes of a sweep, for readers that take its points as an array (xarray).
struct SweepGridAxis {
  std::string key;                  // e.g. "mfg.gamma"
  std::string units;                // the key's unit: "1" dimensionless, "none" for names
  std::vector<std::string> values;  // as written
  std::vector<double> numbers;      // the values as numbers, when every one is a number
};
struct SweepGrid {
  std::vector<std::string> variants;
  std::vector<SweepGridAxis> axes;
  std::vector<std::int64_t> point_index;  // (variant, axis 0, ...), the last fastest; -1: none
};

// The root of a file that describes a whole sweep (the index, a ceiling map): provenance of
// `kind` with `id`'s base config (prov.config_yaml is ignored), and the attributes `sweep` and
// `sweep_key`.
void write_sweep_root(const h5::File& f, const std::string& kind, const SweepIdentity& id,
                      const Provenance& prov);

// The group `grid` below `parent`: `variant` and one dimension scale per axis, and point_index
// over (variant, axis 0, ...) (docs/outputs.md).
void write_sweep_grid(const h5::Group& parent, const SweepGrid& grid);

// The points folder of the index `index_path`: "study.h5" -> "study.points" (beside it).
std::string points_folder(const std::string& index_path);

// The file of point `name`: "<folder>/<name>.h5".
std::string point_path(const std::string& index_path, const std::string& name);

// Refuses (InputError on -o) an index or points folder written by another sweep, an index that
// is not a sweep file, and a sweep file of the older single-file layout. Returns normally when
// neither exists yet or both belong to `id`. With `extend`, an index of another sweep of the same
// base config is accepted and the folder is left to stored_points() (which refuses files of
// another base config) and extend_points(), which bring it up to `id`.
void check_sweep_output(const std::string& index_path, const SweepIdentity& id,
                        bool extend = false);

// A point file in the points folder.
struct StoredPoint {
  std::string name;        // file name without ".h5"
  std::string sweep_yaml;  // the sweep that wrote it
  std::string variant;
  std::string config_yaml;  // the point's effective config
  bool matched = false;     // an equal-reliability point (it depends on its reference point)
  bool complete = false;
};

// Every point file of the folder, in name order; refuses (InputError on -o) a file of another
// base config than `config_yaml`.
std::vector<StoredPoint> stored_points(const std::string& index_path,
                                       const std::string& config_yaml);

// Brings a points folder written by an earlier sweep of the same base config up to the sweep
// `id`: every (old name, new name) of `keep` is copied to its new name with the sweep attribute
// of `id` (all copies first, then the renames, so a name that moves onto another's old name is
// safe), and every other file of another sweep is removed. A kill part way leaves files that the
// next extension sorts out again.
void extend_points(const std::string& index_path, const SweepIdentity& id,
                   const std::vector<std::pair<std::string, std::string>>& keep);

// Names of the points whose files are complete and belong to `id`, in name order. A point file of
// another sweep (another `sweep` attribute) is refused with InputError; temporary files are
// skipped.
std::vector<std::string> complete_points(const std::string& index_path, const SweepIdentity& id);

// Removes temporary point files left by a killed writer ("<name>.h5.tmp.<pid>").
void remove_stale_temporaries(const std::string& index_path);

// Atomically writes point `name`'s file: root provenance (kind "sweep_point", `prov`), the
// attribute `sweep` of `id`, whatever `writer` adds, then `complete = 1`. Creates the folder.
void write_point_file(const std::string& index_path, const std::string& name,
                      const SweepIdentity& id, const Provenance& prov,
                      const std::function<void(h5::File&)>& writer);

// Atomically (re)writes the index with links to the points named in `complete`, `grid/` when
// `grid` has axes, and the names of the points not run for memory in `not_run_memory` (when any).
void write_sweep_index(const std::string& index_path, const SweepIdentity& id,
                       const Provenance& prov, const std::vector<std::string>& all_points,
                       const std::vector<std::string>& complete, const SweepGrid& grid = {},
                       const std::vector<std::string>& not_run = {});

// True when the file at `path` is an index of the folder layout (root attribute layout = folder).
bool is_sweep_index(const h5::File& file);

}  // namespace mfswarm::io
