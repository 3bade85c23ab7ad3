// `mfswarm channel`: the channel model's figures for given UAV heights and horizontal distances.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli/common.hpp"
#include "mfswarm/channel/channel.hpp"
#include "mfswarm/study/channel_table.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::cli {
using study::parse_numbers;

namespace {

struct ChannelOptions {
  CommonOptions common;
  std::vector<std::string> scenarios;        // --scenario items; empty: channel.scenario
  std::vector<std::string> heights;          // --height items; empty: geometry.altitude
  std::vector<std::string> d2d{"0:300:50"};  // --d2d items
  bool csv = false;                          // --csv
};

using Table = study::ChannelTable;

const char* shadowing_name(ShadowingModel m) {
  return m == ShadowingModel::tgpp ? "3gpp" : "paper";
}
const char* fading_name(FadingModel m) { return m == FadingModel::none ? "none" : "rayleigh"; }

const char* model_name(ChannelScenario m) { return channel_validity(m).name; }

std::span<const std::string_view> scenario_names() { return study::channel_scenario_names(); }

void print_text(const Scenario& s, const std::vector<ChannelScenario>& models,
                const std::vector<Table>& tables) {
  const Channel& ch = s.channel;
  std::string names;
  for (ChannelScenario m : models) names += std::string(names.empty() ? "" : ", ") + model_name(m);
  std::printf(
      "# 3GPP TR 36.777 Annex B %s: fc = %g GHz, Pu = %g dBm, N0 = %g dBm/Hz, B = %g kHz "
      "per UAV, user height %g m\n",
      names.c_str(), ch.carrier_ghz, ch.tx_power_dbm, ch.noise_dbm_per_hz,
      bandwidth_per_uav(s) / 1e3, s.users.height);
  std::printf(
      "# R_LOS, R_NLOS: gain g = 1, no shadowing. E[R]: mean over LOS/NLOS, shadowing (%s) and "
      "fading (%s)\n",
      shadowing_name(ch.shadowing), fading_name(ch.fading));
  for (const Table& t : tables) {
    const LinkBudget b0 = link_budget(t.params, 0.0);
    std::printf("\n%s, h = %g m (shadowing std: LOS %g dB, NLOS %g dB)\n", model_name(t.scenario),
                t.height, b0.sigma_los_db, b0.sigma_nlos_db);
    std::printf("%10s %10s %11s %12s %9s %14s %15s %13s\n", "d2D[m]", "d3D[m]", "PL_LOS[dB]",
                "PL_NLOS[dB]", "P_LOS[-]", "R_LOS[Mbit/s]", "R_NLOS[Mbit/s]", "E[R][Mbit/s]");
    for (const study::ChannelRow& r : t.rows)
      std::printf("%10.3f %10.3f %11.4f %12.4f %9.6f %14.6f %15.6f %13.6f\n", r.budget.d2d,
                  r.budget.d3d, r.budget.pl_los_db, r.budget.pl_nlos_db, r.budget.p_los,
                  r.rate_los / 1e6, r.rate_nlos / 1e6, r.expected / 1e6);
  }
}

// The scenario's YAML name first, so that several models' rows share one set of columns.
void print_csv(const std::vector<Table>& tables) {
  std::printf(
      "scenario,h_m,d2d_m,d3d_m,pl_los_db,pl_nlos_db,p_los,rate_los_bps,rate_nlos_bps,"
      "expected_rate_bps\n");
  for (const Table& t : tables) {
    const std::string name(scenario_names()[static_cast<std::size_t>(t.scenario)]);
    for (const study::ChannelRow& r : t.rows)
      std::printf("%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", name.c_str(),
                  t.height, r.budget.d2d, r.budget.d3d, r.budget.pl_los_db, r.budget.pl_nlos_db,
                  r.budget.p_los, r.rate_los, r.rate_nlos, r.expected);
  }
}

int run_channel(const ChannelOptions& o) {
  const Scenario s = load_scenario(o.common);
  const std::vector<double> heights = o.heights.empty() ? std::vector<double>{s.geometry.altitude}
                                                        : parse_numbers("--height", o.heights);
  const std::vector<double> d2d = parse_numbers("--d2d", o.d2d);

  const std::vector<ChannelScenario> models =
      study::parse_channel_scenarios(o.scenarios, s.channel.scenario, "--scenario");
  const std::vector<Table> tables = study::channel_tables(s, models, heights, d2d);
  if (o.csv)
    print_csv(tables);
  else
    print_text(s, models, tables);
  std::fflush(stdout);
  return kOk;
}

}  // namespace

void register_channel(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ChannelOptions>();
  CLI::App* cmd = app.add_subcommand(
      "channel",
      "Print the channel model's path losses, LOS probability and rates for given UAV heights "
      "and horizontal UAV-user distances");
  add_common_options(*cmd, opts->common, "");
  cmd->add_option("--scenario", opts->scenarios,
                  "Channel models: umi_av, uma_av, rma_av, comma separated, or all (default: the "
                  "config's channel.scenario)");
  cmd->add_option("--height", opts->heights,
                  "UAV altitudes [m]: numbers and start:stop:step ranges, comma separated, "
                  "within each model's range (UMi-AV, UMa-AV 22.5 < h <= 300; RMa-AV "
                  "10 < h <= 300; default: the config's geometry.altitude)");
  cmd->add_option("--d2d", opts->d2d,
                  "Horizontal UAV-user distances [m]: numbers and start:stop:step ranges, comma "
                  "separated, within 0..4000 (RMa-AV 0..10000)")
      ->capture_default_str();
  cmd->add_flag("--csv", opts->csv,
                "CSV output, one row per scenario, height and distance; rates in bit/s, 17 "
                "significant digits");
  cmd->footer(
      "Examples:\n"
      "  mfswarm channel --height 300 --d2d 0:300:50\n"
      "  mfswarm channel --height 100,300 --d2d 0,50,300 --csv\n"
      "  mfswarm channel --set channel.shadowing=3gpp --height 50:300:50 --d2d 150\n"
      "  mfswarm channel --scenario all --height 50 --d2d 0:300:50\n");
  cmd->callback([opts, &exit_code] { exit_code = run_channel(*opts); });
}

}  // namespace mfswarm::cli
