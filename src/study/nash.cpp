#include "mfswarm/study/nash.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/rng.hpp"
#include "mfswarm/mfg/best_response.hpp"
#include "mfswarm/policy/sampler.hpp"
#include "mfswarm/sim/step.hpp"
#include "mfswarm/sim/swarm_state.hpp"
#include "mfswarm/study/deviator_cost.hpp"

namespace mfswarm::study {

Estimate column_estimate(const std::vector<double>& rows, int column) {
  double sum = 0.0, sq = 0.0;
  int n = 0;
  for (size_t r = column; r < rows.size(); r += kNashRowWidth) {
    if (std::isnan(rows[r])) continue;
    sum += rows[r];
    ++n;
  }
  Estimate e;
  if (n == 0) return {NAN, NAN};
  e.mean = sum / n;
  for (size_t r = column; r < rows.size(); r += kNashRowWidth)
    if (!std::isnan(rows[r])) sq += (rows[r] - e.mean) * (rows[r] - e.mean);
  e.ci95 = n > 1 ? 1.96 * std::sqrt(sq / (n - 1) / n) : NAN;
  return e;
}

bool run_replications(int first, int last, int threads, const std::atomic<bool>* stop,
                      const std::function<void(int worker, int r, double* row)>& one,
                      std::vector<double>& rows, const std::function<void(int done)>& done) {
  std::atomic<int> next{first}, count{0};
  std::mutex report;
  auto worker = [&](int w) {
    for (int r = next++; r < last; r = next++) {
      if (stop && stop->load(std::memory_order_relaxed)) return;
      one(w, r, rows.data() + static_cast<size_t>(r) * kNashRowWidth);
      const int d = ++count;
      if (done) {
        const std::lock_guard<std::mutex> lock(report);
        done(d);
      }
    }
  };
  std::vector<std::thread> pool;
  const int used = std::min(std::max(1, threads), std::max(1, last - first));
  for (int t = 1; t < used; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (std::thread& t : pool) t.join();
  return !(stop && stop->load());
}

namespace {

// One replication of size n: the swarm `sw` flies the table, the deviators `dev` (UAVs 0 .. D-1
// of the same streams) fly the best response; writes the row's three means. Returns at the next
// step once `stop` is set (the row is then incomplete).
void replication(const Scenario& sn, const StepParams& p, const StepParams& pd,
                 const DeviatorCost& cost, const PolicySampler& rate, const Rng& rng,
                 const std::atomic<bool>* stop, SwarmState& sw, SwarmState& dev, double* row) {
  const UserLinks none;  // `table` control reads no user
  init_swarm(sn, rng, sw);
  init_swarm(sn, rng, dev);  // the first dev.n of the same draws
  std::vector<double> conform(dev.n, 0.0), deviate(dev.n, 0.0);
  for (int k = 0; k < p.steps; ++k) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return;
    control_phase(p, none, sw);
    control_phase(pd, none, dev);
    const double t = k * p.dt;
    for (int d = 0; d < dev.n; ++d) {
      const double zc[2] = {sw.x[d], sw.y[d]}, zd[2] = {dev.x[d], dev.y[d]};
      const DeviatorPoint both[2] = {
          {zc[0], zc[1], sw.vx[d], sw.vy[d], rate.sample(t, zc).expected_rate},
          {zd[0], zd[1], dev.vx[d], dev.vy[d], rate.sample(t, zd).expected_rate}};
      double j[2];
      cost.both(both, sw, d, j);
      conform[d] += j[0];
      deviate[d] += j[1];
    }
    wind_sde_phase(p, rng, sw);
    wind_sde_phase(pd, rng, dev);
  }
  double c = 0.0, v = 0.0, g = 0.0;
  for (int d = 0; d < dev.n; ++d) {
    c += conform[d] * p.dt;
    v += deviate[d] * p.dt;
    g += (conform[d] - deviate[d]) * p.dt;
  }
  row[0] = c / dev.n;
  row[1] = v / dev.n;
  row[2] = g / dev.n;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

PowerFit fit_power_law(const std::vector<double>& n, const std::vector<double>& y,
                       const std::vector<double>& ci95) {
  std::vector<double> lx, ly, w;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!(y[i] > 0.0)) continue;
    const double ci = i < ci95.size() ? ci95[i] : 0.0;
    if (ci > 0.0 && !(ci < y[i])) continue;  // not resolved from zero
    lx.push_back(std::log(n[i]));
    ly.push_back(std::log(y[i]));
    const double sd = ci > 0.0 ? ci / (1.96 * y[i]) : 1.0;
    w.push_back(1.0 / (sd * sd));
  }
  PowerFit f;
  f.points = static_cast<int>(lx.size());
  if (f.points < 2) return f;
  const bool weighted = std::any_of(ci95.begin(), ci95.end(), [](double c) { return c > 0.0; });
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (size_t i = 0; i < lx.size(); ++i) {
    sw += w[i];
    sx += w[i] * lx[i];
    sy += w[i] * ly[i];
  }
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0.0, sxy = 0.0;
  for (size_t i = 0; i < lx.size(); ++i) {
    sxx += w[i] * (lx[i] - mx) * (lx[i] - mx);
    sxy += w[i] * (lx[i] - mx) * (ly[i] - my);
  }
  f.slope = sxy / sxx;
  f.amplitude = std::exp(my - f.slope * mx);
  if (weighted) {
    f.slope_ci95 = 1.96 / std::sqrt(sxx);  // the weights are inverse variances
  } else if (f.points > 2) {               // deterministic values: the regression's residuals
    double rss = 0.0;
    for (size_t i = 0; i < lx.size(); ++i) {
      const double e = ly[i] - my - f.slope * (lx[i] - mx);
      rss += e * e;
    }
    f.slope_ci95 = 1.96 * std::sqrt(rss / (f.points - 2) / sxx);
  }
  return f;
}

void nash_statistics(NashResult& r) {
  std::vector<double> ns, mf, mc, mc_ci;
  for (NashSize& z : r.sizes) {
    z.cost_conform = column_estimate(z.rows, 0);
    z.cost_deviate = column_estimate(z.rows, 1);
    z.gain = column_estimate(z.rows, 2);
    ns.push_back(z.num_uavs);
    // A gap within 10 times the floor measures the numerics, not N.
    mf.push_back(z.gap_mf > kFloorMargin * std::abs(r.gap_floor_mf) ? z.gap_mf : NAN);
    mc.push_back(z.gain.mean);
    mc_ci.push_back(z.gain.ci95);
  }
  r.fit_mf = fit_power_law(ns, mf, {});
  r.fit_mc = fit_power_law(ns, mc, mc_ci);
}

int nash_replications(const Scenario& s, const NashOptions& o, int n) {
  if (o.uav_runs > 0) return static_cast<int>(std::max<long long>(2, (o.uav_runs + n - 1) / n));
  return o.replications > 0 ? o.replications : s.sim.replications;
}

bool nash_gap(const Scenario& s, const PolicyTable& table, const NashOptions& o, NashResult& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const int threads = std::max(1, o.threads);
  const ChannelParams channel = ChannelParams::from(s);
  out = {};
  auto stopped = [&] { return o.stop != nullptr && o.stop->load(); };
  bool every_block = true;  // this process flies every replication
  auto finish = [&](bool complete) {
    if (every_block) nash_statistics(out);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return complete;
  };
  out.gap_floor_mf = best_response(s, table, 1.0, threads).gap();
  for (size_t zi = 0; zi < o.sizes.size(); ++zi) {
    if (stopped()) return finish(false);
    const int n = o.sizes[zi];
    const int reps = nash_replications(s, o, n);
    int first = 0, count = reps;
    if (o.block) o.block(reps, first, count);
    const int last = first + count;
    every_block = every_block && first == 0 && last == reps;
    NashSize z;
    z.num_uavs = n;
    z.share = (n - 1.0) / n;
    z.replications = reps;
    z.deviators = o.deviators > 0 ? std::min(o.deviators, n) : std::min(n, kDefaultDeviators);
    const BestResponse br = best_response(s, table, z.share, threads);
    z.cost_table_mf = br.cost_table;
    z.cost_best_mf = br.cost_best;
    z.gap_mf = br.gap();
    z.value_best_mf = br.value_best;
    z.max_deviation = max_difference(br.table.velocity, table.velocity);
    if (stopped()) return finish(false);
    z.gain_mf = o.deviation
                    ? z.cost_table_mf - deviator_cost(s, table, *o.deviation, z.share, threads)
                    : z.gap_mf;
    z.rows.assign(static_cast<size_t>(reps) * kNashRowWidth, NAN);

    Scenario sn = s;
    sn.geometry.num_uavs = n;
    Scenario sd = s;
    sd.geometry.num_uavs = z.deviators;
    const PolicyTable& flown = o.deviation ? *o.deviation : br.table;
    const StepParams p = StepParams::make(sn, &table, channel);
    const StepParams pd = StepParams::make(sd, &flown, channel);
    const DeviatorCost cost(s, table, n);
    const PolicySampler rate(table);
    std::vector<SwarmState> sw(threads), dev(threads);
    for (int t = 0; t < threads; ++t) {
      sw[t].resize(n, s.geometry.dims);
      dev[t].resize(z.deviators, s.geometry.dims);
    }
    const bool complete = run_replications(
        first, last, threads, o.stop,
        [&](int w, int r, double* row) {
          // Each size draws its own streams: replication r of size i is stream r + i 2^24.
          const Rng rng(s.sim.seed, static_cast<std::uint32_t>((zi << 24) + r));
          sw[w].step = dev[w].step = 0;
          replication(sn, p, pd, cost, rate, rng, o.stop, sw[w], dev[w], row);
        },
        z.rows,
        [&](int d) {
          if (o.progress) o.progress(static_cast<int>(zi), d, last - first);
        });
    if (!complete) return finish(false);  // the size being flown is dropped
    out.sizes.push_back(std::move(z));
  }
  return finish(true);
}

}  // namespace mfswarm::study
