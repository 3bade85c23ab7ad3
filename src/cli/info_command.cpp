// `mfswarm info FILE`: what an mfswarm output file holds, in a few lines.
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/sweep_store.hpp"
#include "mfswarm/io/verify.hpp"

namespace mfswarm::cli {
namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A short printable form of an attribute: numbers, and strings of one short line.
std::string attribute_text(const h5::Node& n, const std::string& name) {
  switch (n.attribute_kind(name)) {
    case h5::Kind::integer:
      return std::to_string(n.get_int(name));
    case h5::Kind::floating:
      return fmt("%.6g", n.get_double(name));
    case h5::Kind::string: {
      const std::string s = n.get_string(name);
      return s.find('\n') == std::string::npos && s.size() <= 80
                 ? s
                 : "(" + std::to_string(s.size()) + " characters)";
    }
    case h5::Kind::other:
      break;
  }
  return "(unprintable)";
}

// The scalar at section.key of a config, or `absent` where it has none.
std::string config_scalar(const YAML::Node& c, const char* section, const char* key,
                          const char* absent = "?") {
  const YAML::Node part = c[section];
  if (!part || !part.IsMap()) return absent;
  const YAML::Node v = part[key];
  return v && v.IsScalar() ? v.Scalar() : std::string(absent);
}

// The user layout from the config text: the shorthand, the hotspots or the map.
std::string users_line(const YAML::Node& c) {
  const YAML::Node u = c["users"];
  if (!u || !u.IsMap()) return "?";
  const bool plane = config_scalar(c, "geometry", "dims") == "2";
  auto text = [](const YAML::Node& n, const char* key) {
    if (!n.IsMap()) return std::string("?");
    const YAML::Node v = n[key];
    return v && v.IsScalar() ? v.Scalar() : std::string("?");
  };
  if (u["map"]) return "map '" + text(u, "map") + "'";
  auto where = [&](const YAML::Node& n) {
    return plane ? "(" + text(n, "center_x") + ", " + text(n, "center_y") + ") m"
                 : text(n, "center_x") + " m";
  };
  if (u["hotspots"] && u["hotspots"].IsSequence()) {
    std::string out = std::to_string(u["hotspots"].size()) + " hotspots:";
    for (const YAML::Node& h : u["hotspots"]) {
      const bool g = text(h, "shape") == "gaussian";
      out += std::string(out.back() == ':' ? " " : "; ") +
             (g ? "gaussian std " + text(h, "std") : "uniform " + text(h, "extent")) + " m at " +
             where(h) + ", share " + text(h, "share");
    }
    return out;
  }
  return "uniform " + std::string(plane ? "disc " : "segment ") + text(u, "extent") + " m at " +
         where(u);
}

// The airframe of a file's config (flight_model.hpp: hover power, best endurance and range, the
// loiter); nothing when the config no longer loads.
std::string airframe_lines(const std::string& yaml) {
  try {
    const Scenario s = load_scenario_string(yaml, "(config attribute)");
    return FlightModel(s.airframe, s.costs.a_m).describe();
  } catch (const InputError&) {
    return "";
  }
}

// "N = 100, gamma = 10 1/m^2, ...", "umi_av at h = 300.0 m, shadowing paper, ..." and the user
// layout from the effective config text, on three lines (scenario, channel, users).
std::string scenario_lines(const std::string& yaml) {
  try {
    const YAML::Node c = YAML::Load(yaml);
    auto get = [&](const char* section, const char* key) { return config_scalar(c, section, key); };
    return "scenario:  N = " + get("geometry", "num_uavs") + ", gamma = " + get("mfg", "gamma") +
           " 1/m^2, congestion = " + get("costs", "congestion") + ", w_e = " + get("costs", "w_e") +
           ", horizon = " + get("time", "horizon") +
           " s\nchannel:   " + get("channel", "scenario") +
           " at h = " + get("geometry", "altitude") + " m, shadowing " +
           get("channel", "shadowing") + ", fading " + get("channel", "fading") + ", bandwidth " +
           get("channel", "bandwidth_mode") +
           // files from before channel.consistency drew every step afresh
           ", consistency " + config_scalar(c, "channel", "consistency", "independent") +
           "\nusers:     " + users_line(c) + '\n' + airframe_lines(yaml);
  } catch (const YAML::Exception& e) {
    return std::string("scenario:  (config attribute is not readable YAML: ") + e.what() + ")\n";
  }
}

double last_value(const h5::Group& g, const std::string& name) {
  if (!g.has_dataset(name)) return 0.0;
  const std::vector<double> v = g.open_dataset(name).read_double();
  return v.empty() ? 0.0 : v.back();
}

void print_policy(const h5::Group& g, std::ostream& out) {
  const h5::Dataset v = g.open_dataset("density");
  std::string grid;
  for (hsize_t n : v.shape()) grid += (grid.empty() ? "" : " x ") + std::to_string(n);
  const char* axes = v.shape().size() == 3 ? "t x x x y" : "t x x";
  std::string residuals;
  double seconds = 0.0;
  if (g.has_group("solver")) {
    const h5::Group s = g.open_group("solver");
    residuals = ", residuals m " + fmt("%.2e", last_value(s, "residual_density")) + " v " +
                fmt("%.2e", last_value(s, "residual_velocity"));
    if (s.has_attribute("seconds")) seconds = s.get_double("seconds");
  }
  out << "policy:    " << g.get_string("status") << ", " << g.get_int("iterations") << " iterations"
      << residuals << ", grid " << grid << " (" << axes << "), " << fmt("%.3g", seconds) << " s\n";
  // How the per-level fields are stored (policy_file.hpp): precision and the kept time levels.
  const h5::Id type(H5Dget_type(g.open_dataset("velocity").id()), H5Tclose);
  out << "stored:    " << (H5Tget_size(type.get()) == 4 ? "float32" : "float64");
  if (g.has_attribute("time_stride")) {
    const std::int64_t k = g.get_int("time_stride");
    const double dt = g.get_double("solver_time_step");
    out << (k == 1 ? ", every time level" : ", one in " + std::to_string(k) + " time levels")
        << " (" << fmt("%.3g", k * dt) << " s; the table's step is " << fmt("%.3g", dt) << " s)";
  }
  out << '\n';
  if (!g.has_dataset("type")) return;  // several user types (policy_file.cpp, write_types)
  const std::vector<std::string> names = g.open_dataset("type_name").read_strings();
  const std::vector<std::string> users = g.open_dataset("type_users").read_strings();
  const std::vector<double> mass = g.open_dataset("type_mass").read_double();
  out << "types:     " << names.size() << " (users.types), each with its own table:\n";
  for (size_t k = 0; k < names.size(); ++k)
    out << "           " << names[k] << ", mass " << fmt("%.4g", mass[k]) << ": " << users[k]
        << '\n';
}

// The energy-per-bit floor, and the saving ceiling of a baseline (io/floor_attributes.hpp).
void print_floor(const h5::Node& g, std::ostream& out) {
  if (!g.has_attribute("energy_floor")) return;
  const bool rotary = g.has_attribute("hover_floor");
  out << "floor:     energy per bit >= " << fmt("%.5g", g.get_double("energy_floor"))
      << " J/bit for any policy (" << (rotary ? "P_u + a_e + the least flight power" : "P_u + a_e")
      << " over R_best = " << fmt("%.5g", g.get_double("rate_best")) << " bit/s)\n";
  if (rotary)
    out << "           hovering above its user: " << fmt("%.5g", g.get_double("hover_floor"))
        << " J/bit\n";
  if (g.has_attribute("loiter_floor"))
    out << "           loitering over the best centre: "
        << fmt("%.5g", g.get_double("loiter_floor")) << " J/bit (orbit-averaged R_best "
        << fmt("%.5g", g.get_double("loiter_rate_best")) << " bit/s)\n";
  if (g.has_attribute("saving_ceiling"))
    out << "ceiling:   no policy saves more than "
        << fmt("%.3g", 100.0 * g.get_double("saving_ceiling")) << "% +- "
        << fmt("%.2g", 100.0 * g.get_double("saving_ceiling_ci95"))
        << "% against this w_e = 0 baseline\n";
}

void print_run(const h5::Group& g, std::ostream& out) {
  const std::int64_t reps = g.get_int("replications");
  out << "run:       " << reps << " replications of " << g.get_int("num_uavs") << " UAVs, seed "
      << g.get_int("seed") << ", " << fmt("%.3g", g.get_double("seconds")) << " s\n";
  print_floor(g, out);
  if (g.has_attribute("collision_engine"))
    out << "collisions: " << g.get_string("collision_engine") << " engine\n";
  if (!g.has_group("summaries")) return;
  const h5::Group all = g.open_group("summaries");
  for (const std::string& name : all.children()) {
    const h5::Dataset d = all.open_dataset(name);
    char buf[256];
    if (d.get_int("defined") == 0)
      std::snprintf(buf, sizeof buf, "  %-32s undefined in all %lld replications", name.c_str(),
                    static_cast<long long>(reps));
    else
      std::snprintf(buf, sizeof buf, "  %-32s %.6g +- %.2g %s (%lld of %lld replications)",
                    name.c_str(), d.get_double("mean"), d.get_double("ci95"),
                    d.get_string("units").c_str(), static_cast<long long>(d.get_int("defined")),
                    static_cast<long long>(reps));
    out << buf << '\n';
  }
}

// "a=1 b=2" from the newline- or space-separated overrides of a sweep point.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// "name=mean" for every run summary of a sweep point.
std::string point_summaries(const h5::Group& p) {
  if (!p.has_group("run/summaries")) return "";
  const h5::Group all = p.open_group("run/summaries");
  std::string out;
  for (const std::string& name : all.children())
    out += "  " + name + "=" + fmt("%.4g", all.open_dataset(name).get_double("mean"));
  return out;
}

// One line of a sweep listing: a point's name, state and what it is.
struct PointLine {
  std::string name, state, what;
};

// "overrides  summary=mean ..." of a point group (or a point file's root).
std::string point_text(const h5::Group& p, bool done) {
  std::string what;
  if (p.has_attribute("overrides"))
    what = one_line(p.get_string("overrides"));
  else
    for (const std::string& a : p.attribute_names())
      if (a != "complete" && a != "config") what += a + "=" + attribute_text(p, a) + " ";
  if (p.has_attribute("matched_to"))  // a matched point (sweep_point.hpp)
    what += (what.empty() || what.back() == ' ' ? "" : " ") + std::string("matched to ") +
            p.get_string("matched_to") + " (" + p.get_string("match_status") + ") ";
  return what + (done ? point_summaries(p) : "");
}

void print_point_lines(const std::string& key, const std::vector<PointLine>& lines, int complete,
                       std::ostream& out) {
  std::size_t width = 0;
  for (const PointLine& l : lines) width = std::max(width, l.name.size());
  out << "sweep:     key " << key << ", " << lines.size() << " points (" << complete
      << " complete)\n";
  for (const PointLine& l : lines)
    out << "  " << l.name << std::string(width - l.name.size() + 2, ' ') << l.state
        << std::string(10 - std::min<std::size_t>(l.state.size(), 9), ' ') << l.what << '\n';
}

// "grid:      mfg.gamma (2 values) x channel.scenario (2 values)": the axes of a grid sweep.
void print_grid(const h5::File& f, std::ostream& out) {
  if (!f.has_group("grid") || !f.has_attribute("sweep_key")) return;
  const std::string keys = f.get_string("sweep_key");
  if (keys.find(',') == std::string::npos) return;  // one key: the sweep line says it
  const h5::Group g = f.open_group("grid");
  out << "grid:     ";
  std::size_t begin = 0;
  while (begin <= keys.size()) {
    const std::size_t comma = std::min(keys.find(',', begin), keys.size());
    const std::string key = keys.substr(begin, comma - begin);
    out << (begin ? " x " : " ") << key << " ("
        << (g.has_dataset(key) ? g.open_dataset(key).size() : 0) << " values)";
    begin = comma + 1;
  }
  out << '\n';
}

// The folder layout (io/sweep_store.hpp): every point of the sweep, complete when its file is.
void print_sweep_folder(const std::string& path, const h5::File& f, std::ostream& out) {
  const std::string key = f.has_attribute("sweep_key") ? f.get_string("sweep_key") : "?";
  out << "points:    " << io::points_folder(path) << '\n';
  print_grid(f, out);
  std::vector<std::string> names;
  if (f.has_dataset("point_names")) names = f.open_dataset("point_names").read_strings();
  std::vector<PointLine> lines;
  int complete = 0;
  for (const std::string& name : names) {
    const std::string file = io::point_path(path, name);
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      lines.push_back({name, "pending", ""});
      continue;
    }
    const h5::File p = h5::File::open_read(file);
    const bool done = p.has_attribute("complete") && p.get_int("complete") == 1;
    complete += done;
    lines.push_back({name, done ? "complete" : "partial", point_text(p, done)});
  }
  print_point_lines(key, lines, complete, out);
}

// The older single-file layout: points/<name> groups marked complete.
void print_sweep(const h5::File& f, std::ostream& out) {
  const std::string key = f.has_attribute("sweep_key") ? f.get_string("sweep_key") : "?";
  if (!f.has_group("points")) {
    out << "sweep:     key " << key << ", no points yet\n";
    return;
  }
  const h5::Group points = f.open_group("points");
  std::vector<PointLine> lines;
  int complete = 0;
  for (const std::string& name : points.children()) {
    if (!points.has_group(name)) continue;
    const h5::Group p = points.open_group(name);
    const bool done = p.has_attribute("complete") &&
                      p.attribute_kind("complete") == h5::Kind::integer &&
                      p.get_int("complete") == 1;
    complete += done;
    lines.push_back({name, done ? "complete" : "partial", point_text(p, done)});
  }
  print_point_lines(key, lines, complete, out);
}

void print_tune(const h5::File& f, std::ostream& out) {
  const std::string metric = f.get_string("metric");
  out << "tune:      " << f.get_string("key") << " = " << f.get_string("value_text") << ": MF "
      << metric << " " << fmt("%.6g", f.get_double("mf_metric")) << " (target "
      << fmt("%.6g", f.get_double("target")) << "), simulated "
      << fmt("%.6g", f.get_double("sim_metric")) << " +- "
      << fmt("%.2g", f.get_double("sim_metric_ci95")) << ", "
      << (f.get_int("verified") == 1 ? "within" : "OUTSIDE") << " its 95% CI; "
      << f.open_dataset("history/value").size() << " solves\n";
  print_policy(f.open_group("policy"), out);
  print_run(f.open_group("run"), out);
}

// A ceiling map: its cells, how many have a ceiling, and the largest (the drift ceiling's, and
// the movement-aware one's where the map has it).
void print_ceiling(const h5::File& f, std::ostream& out) {
  const h5::Group g = f.open_group("cells");
  const std::vector<std::string> names = g.open_dataset("cell").read_strings();
  auto largest = [&](const char* column, std::size_t& with) {
    const std::vector<double> c = g.open_dataset(column).read_double();
    std::size_t top = 0;
    with = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!std::isfinite(c[i])) continue;
      if (with == 0 || c[i] > c[top]) top = i;
      ++with;
    }
    return with > 0 ? fmt("%.3f", 100.0 * c[top]) + "% (" + names[top] + ")" : std::string();
  };
  std::size_t with = 0;
  const std::string top = largest("saving_ceiling", with);
  out << "ceiling:   " << names.size() << " cells of " << f.get_string("sweep_key") << ", " << with
      << " with a ceiling";
  if (with > 0) out << "; the largest is " << top;
  if (g.has_dataset("move_ceiling")) {
    const std::string move = largest("move_ceiling", with);
    if (with > 0) out << "; the largest movement-aware ceiling is " << move;
  }
  out << '\n';
}

void print_nash(const h5::File& f, std::ostream& out) {
  const std::vector<std::int64_t> n = f.open_dataset("size").read_int();
  const std::vector<double> gap = f.open_dataset("gap_mf").read_double(),
                            gain = f.open_dataset("gain").read_double(),
                            ci = f.open_dataset("gain_ci95").read_double();
  out << "nash:      " << n.size() << " sizes; the mean-field floor (N -> infinity) "
      << fmt("%.3g", f.get_double("gap_floor_mf")) << " cost*s\n";
  if (f.has_attribute("complete") && f.get_int("complete") == 0)  // interrupted (Ctrl-C)
    out << "  interrupted: the sizes requested were " << f.get_string("sizes_requested") << '\n';
  for (std::size_t i = 0; i < n.size(); ++i)
    out << "  N = " << n[i] << ": gap " << fmt("%.4g", gap[i]) << ", gain " << fmt("%.4g", gain[i])
        << " +- " << fmt("%.2g", ci[i]) << " cost*s\n";
  for (const char* w : {"mf", "mc"}) {
    const std::string p = std::string("fit_") + w;
    if (f.get_double(p + "_points") >= 2)
      out << "  " << (w[1] == 'f' ? "mean-field gap" : "Monte Carlo gain") << " ~ N^("
          << fmt("%.3f", f.get_double(p + "_slope")) << " +- "
          << fmt("%.3f", f.get_double(p + "_slope_ci95")) << ")\n";
  }
}

int run_info(const std::string& path) {
  const h5::File f = h5::File::open_read(path);
  const std::string kind = io::read_kind(f);
  const bool embedded = kind == "run" && f.has_group("policy");
  std::ostream& out = std::cout;
  out << "file:      " << path << '\n';
  out << "kind:      " << (embedded ? "run+policy" : kind) << '\n';
  out << "software:  " << f.get_string("software") << ' '
      << (f.has_attribute("version") ? f.get_string("version") : "?") << ", created "
      << (f.has_attribute("created") ? f.get_string("created") : "?") << '\n';
  if (f.has_attribute("config")) out << scenario_lines(f.get_string("config"));
  if (kind == "policy") {
    print_policy(f, out);
    print_floor(f, out);
  }
  if (embedded) print_policy(f.open_group("policy"), out);
  if (kind == "run") print_run(f, out);
  if (kind == "sweep" && io::is_sweep_index(f)) print_sweep_folder(path, f, out);
  if (kind == "sweep" && !io::is_sweep_index(f)) print_sweep(f, out);
  if (kind == "sweep_point") {
    print_point_lines(
        f.has_attribute("sweep_key") ? f.get_string("sweep_key") : "?",
        {{std::filesystem::path(path).stem().string(), "complete", point_text(f, true)}}, 1, out);
    if (f.has_group("policy") && f.open_group("policy").has_attribute("overview"))
      out << "policy:    density overview only (the sweep ran without --keep-policies)\n";
    else if (f.has_group("policy"))
      print_policy(f.open_group("policy"), out);
    if (f.has_group("run")) print_floor(f.open_group("run"), out);
  }
  if (kind == "tune") print_tune(f, out);
  if (kind == "ceiling") print_ceiling(f, out);
  if (kind == "nash") print_nash(f, out);
  if (kind != "policy" && kind != "run" && kind != "sweep" && kind != "sweep_point" &&
      kind != "tune" && kind != "ceiling" && kind != "nash")
    throw InputError("/",
                     "has an unknown kind '" + kind +
                         "'; this mfswarm reads policy, run, "
                         "sweep, sweep point, tune, ceiling and nash files",
                     SourceLocation{path, 0, 0});
  return kOk;
}

// The point files of a sweep index's folder (none when `path` is not a readable index).
std::vector<std::string> point_files(const std::string& path) {
  std::vector<std::string> files;
  try {
    const h5::File f = h5::File::open_read(path);
    if (io::read_kind(f) != "sweep" || !io::is_sweep_index(f)) return files;
  } catch (const InputError&) {
    return files;  // verify_file reported why
  }
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(io::points_folder(path), ec))
    if (e.path().extension() == ".h5") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// One line per file: what was read and whether it is whole; every damaged dataset and object
// becomes a problem (exit 2).
void report(const io::FileCheck& c, std::vector<Problem>& problems, std::ostream& out) {
  using State = io::DatasetCheck::State;
  std::uint64_t bytes = 0;
  for (const io::DatasetCheck& d : c.datasets) bytes += d.bytes;
  const int n = static_cast<int>(c.datasets.size()), damaged = c.count(State::damaged);
  const int unchecked = c.count(State::unchecked), checked = c.count(State::whole);
  out << "verify:    " << c.file << ": " << n << " datasets, " << fmt("%.3g", 1e-6 * bytes)
      << " MB read: ";
  if (!c.whole())
    out << damaged << " damaged" << (c.problems.empty() ? "" : ", and ")
        << (c.problems.empty() ? "" : std::to_string(c.problems.size()) + " other objects")
        << " (listed below)\n";
  else if (unchecked == 0)
    out << "whole (every checksum matched)\n";
  else if (checked == 0)
    out << "read, but the file carries no checksums (written by an mfswarm from before them): "
           "damage cannot be told from data\n";
  else
    out << "no damage found; " << unchecked << " of them carry no checksum\n";
  const SourceLocation where{c.file, 0, 0};
  for (const io::DatasetCheck& d : c.datasets)
    if (d.state == State::damaged) problems.push_back({d.path, "damaged: " + d.problem, where});
  for (const std::string& p : c.problems) problems.push_back({"", "damaged: " + p, where});
}

// `info --verify`: the file, and a sweep index's point files; exit 0 when nothing is damaged.
int run_verify(const std::string& path) {
  std::vector<Problem> problems;
  report(io::verify_file(path), problems, std::cout);
  const std::vector<std::string> points = point_files(path);
  for (const std::string& p : points) {
    try {
      report(io::verify_file(p), problems, std::cout);
    } catch (const InputError& e) {  // a point that cannot be opened at all
      for (const Problem& q : e.problems()) problems.push_back(q);
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return kOk;
}

}  // namespace

void register_info(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  auto verify = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "info", "Summarise an mfswarm output file (policy, run, sweep, tune, ceiling)");
  cmd->add_option("file", *path, "HDF5 file written by mfswarm")->required();
  cmd->add_flag("--verify", *verify,
                "Read every dataset and attribute (and a sweep's point files) against their "
                "checksums and say whether the file is whole; exit 2 naming each damaged dataset");
  cmd->footer(
      "Examples:\n"
      "  mfswarm info run.h5\n"
      "  mfswarm info --verify policy.h5\n"
      "--verify reads every dataset chunk by chunk against its checksum (HDF5's Fletcher-32),\n"
      "and every attribute; files written before checksums are read and said to carry none.\n"
      "Exit codes: 0 nothing damaged, 2 damaged (each dataset named) or not an HDF5 file.");
  cmd->callback(
      [path, verify, &exit_code] { exit_code = *verify ? run_verify(*path) : run_info(*path); });
}

}  // namespace mfswarm::cli
