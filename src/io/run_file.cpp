// Writer and reader of the run layout (run_file.hpp).
#include "mfswarm/io/run_file.hpp"

#include <numeric>

#include "mfswarm/core/error.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/floor_attributes.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/io/policy_file.hpp"

namespace mfswarm::io {
namespace {

InputError bad(const h5::Group& g, const std::string& what) {
  return InputError(g.path(), what, SourceLocation{g.file(), 0, 0});
}

}  // namespace

void write_run(const h5::Group& g, const RunResult& r, const StorageOptions& opt) {
  const int z = opt.compression;
  const hsize_t nt = static_cast<hsize_t>(r.time.size);
  const hsize_t reps = static_cast<hsize_t>(r.replications);
  g.set_int("seed", r.seed);
  g.set_int("replications", r.replications);
  g.set_int("num_uavs", r.num_uavs);
  g.set_int("dims", r.dims);
  g.set_double("seconds", r.seconds);
  if (!r.collision_engine.empty()) g.set_string("collision_engine", r.collision_engine);
  g.set_double("messages_per_uav_step", r.messages_per_uav_step);
  g.set_string("messages_per_uav_step_units", "1");
  write_run_floor(g, r);

  const h5::Dataset time = write_axis(g, "time", r.time, "s", "sample times of the series");
  std::vector<std::int64_t> ids(reps);
  std::iota(ids.begin(), ids.end(), std::int64_t{0});
  const h5::Dataset rep =
      g.write("replication", {reps}, ids, {"1", "replication index (Philox stream key word 2)", 0});
  rep.make_scale("replication");

  for (const Series& s : r.series) {
    const h5::Group sg = g.create_group("series/" + s.name);
    sg.set_string("units", s.units);
    sg.set_string("description", s.description);
    sg.write("mean", {nt}, s.mean, {s.units, "mean over replications: " + s.description, z})
        .attach_scale(time, 0);
    sg.write("ci95", {nt}, s.ci95,
             {s.units, "half-width of the 95% confidence interval of the mean", z})
        .attach_scale(time, 0);
    if (opt.per_replication) {
      // A series that already says where it is NaN (e.g. "NaN where not counted") keeps that.
      const bool says_nan = s.description.find("NaN where") != std::string::npos;
      const h5::Dataset d =
          sg.write("per_replication", {reps, nt}, s.per_replication,
                   {s.units, s.description + (says_nan ? "" : "; NaN where not sampled"), z});
      d.attach_scale(rep, 0);
      d.attach_scale(time, 1);
    }
  }
  if (!r.collision_fraction_mf.empty()) {
    const h5::Dataset mf =
        g.write("collision_fraction_mf", {nt}, r.collision_fraction_mf,
                {"1",
                 "mean-field prediction of the collision fraction int int m m 1(|z - z'| < d_s); "
                 "times finite_n_factor it is the expectation of the simulated "
                 "(1/N^2) sum_i sum_{j != i} for i.i.d. positions",
                 z});
    mf.attach_scale(time, 0);
    mf.set_double("finite_n_factor", (r.num_uavs - 1.0) / r.num_uavs);
  }

  for (const Summary& s : r.summaries) {
    const h5::Dataset d =
        g.write("summaries/" + s.name, {reps}, s.per_replication, {s.units, s.description, z});
    d.attach_scale(rep, 0);
    d.set_string("note", "mean and ci95 over the replications where it is defined (not NaN)");
    d.set_double("mean", s.mean);
    d.set_double("ci95", s.ci95);
    d.set_int("defined", s.defined);
  }
  for (const Counter& c : r.counters)
    g.write("counters/" + c.name, {reps}, c.per_replication, {"1", c.description, z})
        .attach_scale(rep, 0);

  if (!r.snapshot_times.empty()) {
    const hsize_t ns = r.snapshot_times.size();
    const h5::Dataset st = g.write("snapshots/time", {ns}, r.snapshot_times,
                                   {"s", "times of the position snapshots", 0});
    st.make_scale("snapshot time");
    const h5::Dataset pos =
        g.write("snapshots/positions",
                {reps, ns, static_cast<hsize_t>(r.num_uavs), static_cast<hsize_t>(r.dims)},
                r.snapshots, {"m", "UAV positions (replication, snapshot, UAV, axis)", z});
    pos.attach_scale(rep, 0);
    pos.attach_scale(st, 1);
    pos.attach_scale(
        write_index_axis(g, "snapshots/uav", static_cast<std::size_t>(r.num_uavs), 0, "UAV index"),
        2);
    pos.attach_scale(write_component_axis(g.open_group("snapshots"), r.dims), 3);
  }
  write_profile(g, r.profile, z);
}

RunResult read_run(const h5::Group& g) {
  RunResult r;
  r.seed = static_cast<std::uint32_t>(g.get_int("seed"));
  r.replications = static_cast<int>(g.get_int("replications"));
  r.num_uavs = static_cast<int>(g.get_int("num_uavs"));
  r.dims = static_cast<int>(g.get_int("dims"));
  r.seconds = g.get_double("seconds");
  if (g.has_attribute("collision_engine")) r.collision_engine = g.get_string("collision_engine");
  if (g.has_attribute("messages_per_uav_step"))  // absent from files before it was stored
    r.messages_per_uav_step = g.get_double("messages_per_uav_step");
  r.floor = read_energy_floor(g);
  r.baseline = g.has_attribute("saving_ceiling");
  if (r.replications < 1 || r.num_uavs < 1 || (r.dims != 1 && r.dims != 2))
    throw bad(g,
              "replications, num_uavs and dims must be positive (dims 1 or 2); the file is "
              "corrupt, simulate again");
  r.time = read_axis(g, "time");
  const hsize_t nt = static_cast<hsize_t>(r.time.size);
  const hsize_t reps = static_cast<hsize_t>(r.replications);
  read_ints(g, "replication", {reps});

  if (g.has_group("series")) {
    const h5::Group all = g.open_group("series");
    for (const std::string& name : all.children()) {
      const h5::Group sg = all.open_group(name);
      Series s;
      s.name = name;
      s.units = sg.get_string("units");
      s.description = sg.get_string("description");
      s.mean = read_doubles(sg, "mean", {nt});
      s.ci95 = read_doubles(sg, "ci95", {nt});
      if (sg.has_dataset("per_replication"))
        s.per_replication = read_doubles(sg, "per_replication", {reps, nt});
      r.series.push_back(std::move(s));
    }
  }
  if (g.has_dataset("collision_fraction_mf"))
    r.collision_fraction_mf = read_doubles(g, "collision_fraction_mf", {nt});

  if (g.has_group("summaries")) {
    const h5::Group all = g.open_group("summaries");
    for (const std::string& name : all.children()) {
      Summary s;
      s.name = name;
      s.per_replication = read_doubles(all, name, {reps});
      const h5::Dataset d = all.open_dataset(name);
      s.units = d.get_string("units");
      s.description = d.has_attribute("description") ? d.get_string("description") : "";
      s.mean = d.get_double("mean");
      s.ci95 = d.get_double("ci95");
      s.defined = static_cast<int>(d.get_int("defined"));
      r.summaries.push_back(std::move(s));
    }
  }
  if (g.has_group("counters")) {
    const h5::Group all = g.open_group("counters");
    for (const std::string& name : all.children()) {
      Counter c;
      c.name = name;
      c.per_replication = read_ints(all, name, {reps});
      const h5::Dataset d = all.open_dataset(name);
      c.description = d.has_attribute("description") ? d.get_string("description") : "";
      r.counters.push_back(std::move(c));
    }
  }
  if (g.has_group("snapshots")) {
    const h5::Group sg = g.open_group("snapshots");
    const h5::Dataset st = sg.open_dataset("time");
    r.snapshot_times = read_doubles(sg, "time", {st.size()});
    const hsize_t ns = r.snapshot_times.size();
    r.snapshots =
        read_floats(sg, "positions",
                    {reps, ns, static_cast<hsize_t>(r.num_uavs), static_cast<hsize_t>(r.dims)});
  }
  r.profile = read_profile(g);
  return r;
}

void write_run_file(const h5::Group& root, const RunResult& result, const Provenance& provenance,
                    const PolicyTable* policy, const StorageOptions& options) {
  write_provenance(root, "run", provenance);
  write_run(root, result, options);
  if (policy != nullptr) write_policy(root.create_group("policy"), *policy, options.compression);
}

void save_run_file(const std::string& path, const RunResult& result, const Provenance& provenance,
                   const PolicyTable* policy, const StorageOptions& options) {
  write_file_atomically(
      path, [&](h5::File& f) { write_run_file(f, result, provenance, policy, options); });
}

RunResult load_run_file(const std::string& path) {
  const h5::File f = h5::File::open_read(path);
  const std::string kind = read_kind(f);
  if (kind != "run")
    throw InputError("/",
                     "is an mfswarm " + kind +
                         " file, not a run file; give a file written by "
                         "`mfswarm simulate` or `mfswarm run`",
                     SourceLocation{path, 0, 0});
  return read_run(f);
}

}  // namespace mfswarm::io
