// mfswarm._core's channel: the CLI's `channel` figures (study/channel_table.hpp) over NumPy arrays
// of distances, the energy-per-bit floor and R_best (channel/energy_floor.hpp), and the
// user-averaged expected rate R-bar at UAV positions (channel/channel.hpp).
#include "mfswarm/channel/channel.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/channel_table.hpp"

namespace mfswarm::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> values_of(const Doubles& a) { return {a.data(), a.data() + a.size()}; }

// The CLI's --csv columns over (model, height, distance), each an array of that shape, with
// the model names and heights: {"scenario": [...], "height": [...], "d2d_m": array, ...}.
py::dict channel_table(const ConfigHandle& c, const Doubles& d2d, const py::object& heights,
                       const std::vector<std::string>& scenarios) {
  const Scenario& s = *c.scenario;
  const std::vector<double> h = heights.is_none() ? std::vector<double>{s.geometry.altitude}
                                                  : heights.cast<std::vector<double>>();
  const std::vector<ChannelScenario> models =
      study::parse_channel_scenarios(scenarios, s.channel.scenario, "scenario");
  const std::vector<double> d = values_of(d2d);
  std::vector<study::ChannelTable> tables;
  {
    py::gil_scoped_release released;
    tables = study::channel_tables(s, models, h, d, "d2d", "height");
  }
  const py::ssize_t nm = static_cast<py::ssize_t>(models.size());
  const py::ssize_t nh = static_cast<py::ssize_t>(h.size());
  const py::ssize_t nd = static_cast<py::ssize_t>(d.size());
  struct Column {
    const char* name;
    double (*get)(const study::ChannelRow&);
  };
  static const Column columns[] = {
      {"d3d_m", [](const study::ChannelRow& r) { return r.budget.d3d; }},
      {"pl_los_db", [](const study::ChannelRow& r) { return r.budget.pl_los_db; }},
      {"pl_nlos_db", [](const study::ChannelRow& r) { return r.budget.pl_nlos_db; }},
      {"p_los", [](const study::ChannelRow& r) { return r.budget.p_los; }},
      {"sigma_los_db", [](const study::ChannelRow& r) { return r.budget.sigma_los_db; }},
      {"sigma_nlos_db", [](const study::ChannelRow& r) { return r.budget.sigma_nlos_db; }},
      {"rate_los_bps", [](const study::ChannelRow& r) { return r.rate_los; }},
      {"rate_nlos_bps", [](const study::ChannelRow& r) { return r.rate_nlos; }},
      {"expected_rate_bps", [](const study::ChannelRow& r) { return r.expected; }},
  };
  py::dict out;
  py::list names;
  for (ChannelScenario m : models)
    names.append(std::string(study::channel_scenario_names()[static_cast<std::size_t>(m)]));
  out["scenario"] = names;
  out["h_m"] = h;
  for (const Column& col : columns) {
    py::array_t<double> a({nm, nh, nd});
    double* w = a.mutable_data();
    for (const study::ChannelTable& t : tables)  // tables are model-major, then height
      for (const study::ChannelRow& r : t.rows) *w++ = col.get(r);
    out[col.name] = a;
  }
  return out;
}

py::dict floor_of(const ConfigHandle& c) {
  const EnergyFloor f = energy_floor(*c.scenario);
  py::dict d;
  d["rate_best"] = f.rate_best;
  d["best_d2d"] = f.best_d2d;
  d["power_w"] = f.power_w;
  d["energy_floor"] = f.energy_floor;
  return d;
}

// R-bar at the positions (x[k], y[k]) (y ignored on the line) [bit/s].
py::array_t<double> user_averaged_rate(const ConfigHandle& c, const Doubles& x, const Doubles& y) {
  if (x.size() != y.size())
    throw InputError("y", "holds " + std::to_string(y.size()) + " positions, x holds " +
                              std::to_string(x.size()));
  const UserAveragedRate rbar(*c.scenario);
  py::array_t<double> out(x.size());
  double* w = out.mutable_data();
  const double *px = x.data(), *py_ = y.data();
  const py::ssize_t n = x.size();
  {
    py::gil_scoped_release released;
    for (py::ssize_t k = 0; k < n; ++k) w[k] = rbar.at(px[k], py_[k]);
  }
  return out;
}

}  // namespace

void bind_channel(py::module_& m) {
  m.def("channel_table", &channel_table, py::arg("config"), py::arg("d2d"),
        py::arg("heights") = py::none(), py::arg("scenarios") = std::vector<std::string>{});
  m.def("energy_floor", &floor_of, py::arg("config"));
  m.def("user_averaged_rate", &user_averaged_rate, py::arg("config"), py::arg("x"), py::arg("y"));
  m.def("channel_scenario_names", [] {
    std::vector<std::string> names;
    for (std::string_view n : study::channel_scenario_names()) names.emplace_back(n);
    return names;
  });
}

}  // namespace mfswarm::python
