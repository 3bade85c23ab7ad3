// mfswarm ceiling: the energy floor and the drift baseline's saving ceiling of every cell of a
// sweep (or of one scenario), from the channel alone (study/ceiling_map.hpp): the cheap first
// stage of a regime study, which says where a full study can find a saving at all.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "cli/sweep_axes.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/ceiling_file.hpp"
#include "mfswarm/study/ceiling_map.hpp"
#include "mfswarm/study/ceiling_table.hpp"
#include "mfswarm/study/sweep_grid.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {
namespace {

struct CeilingOptions {
  CommonOptions common;
  SweepAxesOptions axes;
};

int run_ceiling(const CeilingOptions& o) {
  Scenario base;
  study::SweepSpec spec;
  load_sweep(o.common, o.axes, base, spec, false);
  check_writable(o.common.output, "-o");
  const io::OutputLock lock = lock_output(o.common.output, "-o", "mfswarm ceiling");
  const std::vector<study::CeilingCell> cells = study::ceiling_map(spec, base);
  io::write_ceiling_file(o.common.output, {dump_yaml(base), spec.yaml(), spec.sweep_key()},
                         {"", "mfswarm ceiling"}, study::ceiling_table(spec, cells));
  if (o.common.quiet) return kOk;
  std::printf("%-44s %12s %12s %12s %9s %12s %9s\n", "cell", "R_best", "E_floor", "E_drift",
              "ceiling", "E_move", "move");
  std::printf("%-44s %12s %12s %12s %9s %12s %9s\n", "", "[bit/s]", "[J/bit]", "[J/bit]", "[%]",
              "[J/bit]", "[%]");
  const study::CeilingCell* top = nullptr;
  const study::CeilingCell* top_move = nullptr;
  for (const study::CeilingCell& c : cells) {
    if (!c.problem.empty()) {
      std::printf("%-44s %s\n", c.point.name.c_str(), c.problem.c_str());
      continue;
    }
    const study::DriftCeiling& d = c.ceiling;
    std::printf("%-44s %12.5g %12.5g %12.5g %9.3f", c.point.name.c_str(), d.floor.rate_best,
                d.floor.energy_floor, d.energy_drift, 100.0 * d.saving_ceiling);
    if (c.has_move())
      std::printf(" %12.5g %9.3f\n", c.move.energy_floor_move, 100.0 * c.move_ceiling);
    else
      std::printf(" %12s %9s\n", "-", "-");
    if (top == nullptr || d.saving_ceiling > top->ceiling.saving_ceiling) top = &c;
    if (c.has_move() && (top_move == nullptr || c.move_ceiling > top_move->move_ceiling))
      top_move = &c;
  }
  const long without = std::count_if(
      cells.begin(), cells.end(), [](const study::CeilingCell& c) { return !c.problem.empty(); });
  std::cout << "ceiling: " << cells.size() << " cells" << (without ? ", " : "")
            << (without ? std::to_string(without) + " without a ceiling" : "");
  if (top != nullptr)
    std::printf("; the largest ceiling is %.3f%% (%s)", 100.0 * top->ceiling.saving_ceiling,
                top->point.name.c_str());
  if (top_move != nullptr)
    std::printf("; the largest movement-aware ceiling is %.3f%% (%s)",
                100.0 * top_move->move_ceiling, top_move->point.name.c_str());
  std::cout << " -> " << o.common.output << "\n";
  return kOk;
}

}  // namespace

void register_ceiling(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CeilingOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ceiling",
      "Energy floor and saving ceiling of every cell of a sweep, from the channel alone");
  add_common_options(*cmd, opts->common, "Ceiling map to write (HDF5), e.g. map.h5");
  add_sweep_axes_options(*cmd, opts->axes);
  cmd->footer(
      "Examples:\n"
      "  mfswarm ceiling --config configs/study_regimes.yaml -o map.h5\n"
      "  mfswarm ceiling --config configs/paper.yaml --key geometry.altitude --values "
      "25,50,100,300 \\\n"
      "      --key channel.bandwidth_per_uav_hz --values 2e5,2e7 \\\n"
      "      --set channel.bandwidth_mode=per_uav -o altitude.h5\n"
      "Each cell gets R_best and the floor E_floor = (P_u + a_e) / R_best, and the ceiling\n"
      "1 - E_floor / E_drift on any saving against the literal model's w_e = 0 baseline, which\n"
      "flies no control and drifts with the wind (docs/model.md section 13). On the line each\n"
      "cell also gets the movement-aware floor E_move, the least whole-horizon energy per bit\n"
      "when every UAV knows its user and pays for its moves (Dinkelbach over one UAV's offset\n"
      "HJB, about a second per cell), and its ceiling 1 - E_move / E_drift,horizon against the\n"
      "same baseline's total energy over its total bits; the plane gets neither (-). No "
      "mean-field\n"
      "solve, no run. A cell outside its channel model's range is listed,\n"
      "not refused. --set applies to every cell; the config's sweep: block (or --key/--values and\n"
      "--variant, as for sweep) gives the cells.");
  cmd->callback([opts, &exit_code] { exit_code = run_ceiling(*opts); });
}

}  // namespace mfswarm::cli
