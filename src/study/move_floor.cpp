// The movement-aware floor on the line (move_floor.hpp): one UAV's offset HJB per lambda and
// Dinkelbach's iteration over lambda.
#include "mfswarm/study/move_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/channel/orbit_rate.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/study/drift_ceiling.hpp"

namespace mfswarm::study {
namespace {

constexpr int kGaussianSegments = 256;  // uniform pieces of a Gaussian hotspot's +-4 std [-]
constexpr double kLawReach = 6.0;       // the initial offset law's support: +-6 std of the UAVs [-]
constexpr double kNoiseReach = 6.0;     // the noise's reach over the horizon [std]
constexpr double kGustReach = 5.0;      // the gust grid: +-5 stationary std [-]
constexpr double kMinSteps = 400.0;     // time steps of the HJB at least [-]
constexpr double kMinStep = 1e-8;       // the shortest step, as a share of the horizon [-]

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// int_-inf^z Phi: z Phi(z) + phi(z) [-].
double normal_cdf_integral(double z) {
  return z * normal_cdf(z) + std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
}

// A piece of the user layout on the line: users uniform on [a, b] with this share [-].
struct Segment {
  double a = 0.0, b = 0.0, share = 0.0;
};

// The line's layout as uniform segments: a uniform hotspot is one, a Gaussian one
// kGaussianSegments of equal width with their truncated-normal masses, a map's cells one each.
std::vector<Segment> user_segments(const Scenario& s) {
  std::vector<Segment> out;
  if (!s.users.map.weight.empty()) {
    const int rows = s.users.map.rows;
    const double w = (s.geometry.x_max - s.geometry.x_min) / rows;
    for (int i = 0; i < rows; ++i)
      if (s.users.map.weight[static_cast<std::size_t>(i)] > 0.0)
        out.push_back({s.geometry.x_min + i * w, s.geometry.x_min + (i + 1) * w,
                       s.users.map.weight[static_cast<std::size_t>(i)]});
    return out;
  }
  for (const Hotspot& h : user_hotspots(s.users)) {
    if (h.shape == HotspotShape::uniform) {
      out.push_back({h.center_x - 0.5 * h.size, h.center_x + 0.5 * h.size, h.share});
      continue;
    }
    const double r = kGaussianCut * h.size, w = 2.0 * r / kGaussianSegments;
    const double total = normal_cdf(kGaussianCut) - normal_cdf(-kGaussianCut);
    for (int k = 0; k < kGaussianSegments; ++k) {
      const double a = -r + k * w;
      const double m = normal_cdf((a + w) / h.size) - normal_cdf(a / h.size);
      out.push_back({h.center_x + a, h.center_x + a + w, h.share * m / total});
    }
  }
  return out;
}

// P(x - u <= t) for x ~ N(mu, sd^2) and u uniform on the segment (share included) [-].
double offset_cdf(const Segment& g, double mu, double sd, double t) {
  const double width = g.b - g.a;
  if (width <= 1e-9 * sd) return g.share * normal_cdf((t + 0.5 * (g.a + g.b) - mu) / sd);
  return g.share * sd / width *
         (normal_cdf_integral((t + g.b - mu) / sd) - normal_cdf_integral((t + g.a - mu) / sd));
}

// The tridiagonal factors of (I - dt L_g) for the gust's generator
// L_g psi = -theta g psi_g (upwind) + sigma_u^2 / 2 psi_gg, zero flux at both ends; Thomas's
// forward sweep is kept in `upper` (c'_j) and `diag` (1 / (b_j - a_j c'_(j-1))).
void gust_factors(const OffsetProblem& p, double dt, std::vector<double>& lower,
                  std::vector<double>& diag, std::vector<double>& upper) {
  const int m = static_cast<int>(p.gust_mass.size());
  const double h = p.gust_step, d = 0.5 * p.sigma_u * p.sigma_u / (h * h);
  const double g0 = -0.5 * (m - 1) * h;
  for (int j = 0; j < m; ++j) {
    const double beta = -p.theta * (g0 + j * h);
    double lo = std::max(-beta, 0.0) / h + d, up = std::max(beta, 0.0) / h + d;
    if (j == 0) lo = 0.0;
    if (j == m - 1) up = 0.0;
    lower[j] = -dt * lo;
    upper[j] = -dt * up;
    diag[j] = 1.0 + dt * (lo + up);
  }
  for (int j = 0; j < m; ++j) {
    const double b = diag[j] - (j > 0 ? lower[j] * upper[j - 1] : 0.0);
    diag[j] = 1.0 / b;
    upper[j] *= diag[j];
  }
}

// Solves the factored system in place for the column v[j * stride] (j < m).
void gust_solve(const std::vector<double>& lower, const std::vector<double>& diag,
                const std::vector<double>& upper, double* v, int m, int stride) {
  for (int j = 0; j < m; ++j) {
    const double prev = j > 0 ? v[(j - 1) * stride] : 0.0;
    v[j * stride] = (v[j * stride] - (j > 0 ? lower[j] * prev : 0.0)) * diag[j];
  }
  for (int j = m - 2; j >= 0; --j) v[j * stride] -= upper[j] * v[(j + 1) * stride];
}

}  // namespace

OffsetControl::OffsetControl(OffsetProblem p) : p_(std::move(p)) {
  const std::size_t n = static_cast<std::size_t>(p_.nodes), m = p_.gust_mass.size();
  now_.assign(n, 0.0);
  for (auto* v : {&psi_, &bits_, &acc_, &acc_bits_}) v->assign(n * m, 0.0);
  for (auto* v : {&lower_, &diag_, &upper_}) v->assign(m, 0.0);
  work_.assign(n * m, -1.0);  // each node's last V*, the seam's starting guess
}

double OffsetControl::rate_at(double y) const {
  const double u = std::abs(y) / p_.rate_step;
  const std::size_t last = p_.rate.size() - 1;
  if (!(u < static_cast<double>(last))) return p_.rate[last];
  const std::size_t k = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * p_.rate[k] + f * p_.rate[k + 1];
}

// In the grid's frame z = y - A t and backward time tau = T - t:
//   psi_tau = H(psi_y) + nu psi_yy (+ L_g psi under ou),
// H(p) = c + g_j p + h(|p|), c = power - lambda R(z + A t), h the seam's minimum of
// k dPi + 1/2 q V^2 - |p| V and g_j the gust (0 under brownian): the UAV's airspeed v costs e(v)
// while the grid carries the mean wind.
// Godunov's flux for the concave H as in the game's HJB (mfg/hjb.cpp): the backward difference
// where the drift g_j + u* is negative, the forward one where positive, the hold point between.
// The bits B of the same feedback solve B_tau = b B_y (upwind) + nu B_yy + R (+ L_g B).
OffsetValue OffsetControl::evaluate(double lambda) {
  const OffsetProblem& p = p_;
  const int n = p.nodes, m = static_cast<int>(p.gust_mass.size());
  const double h = p.dy, inv = 1.0 / h, nu = 0.5 * p.eta * p.eta;
  const Hamiltonian& ham = *p.ham;
  // The end samples' half weights: at T the terminal value, at 0 added to the result below.
  const double half = 0.5 * p.sample_dt;
  const double least = p.power + ham.speed(p.k, p.q, 0.0).value;  // e_min [W]
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double r = rate_at(p.y0 + i * p.dy + p.wind * p.horizon);
      psi_[static_cast<std::size_t>(j) * n + i] = half * (least - lambda * r);
      bits_[static_cast<std::size_t>(j) * n + i] = half * r;
    }
  std::fill(work_.begin(), work_.end(), -1.0);
  std::vector<HoldPoint> holds(static_cast<std::size_t>(m));
  const double g0 = -0.5 * (m - 1) * p.gust_step;
  for (int j = 0; j < m; ++j)
    holds[static_cast<std::size_t>(j)] =
        ham.hold(ham.hold_speed(std::abs(g0 + j * p.gust_step)), p.k, p.q);
  OffsetValue out;
  out.lambda = lambda;
  double tau = 0.0;
  // The explicit step's limit is taken over every gust row before any row moves; the gust's own
  // step is implicit and has none.
  double* acc = acc_.data();
  double* acc_bits = acc_bits_.data();
  const double wind_reach = std::abs(g0);  // the largest |g| [m/s]
  while (tau < p.horizon) {
    const double t = p.horizon - tau;  // the step's known level, forward time [s]
    for (int i = 0; i < n; ++i)
      now_[static_cast<std::size_t>(i)] = rate_at(p.y0 + i * p.dy + p.wind * t);
    double slope = 0.0;   // max |psi_y| over the nodes [J/m]
    double growth = 0.0;  // max |d acc / dy| over the nodes [W/m]
    for (int j = 0; j < m; ++j) {
      const double a = g0 + j * p.gust_step;
      const HoldPoint& hold = holds[static_cast<std::size_t>(j)];
      const double* psi = psi_.data() + static_cast<std::size_t>(j) * n;
      const double* bits = bits_.data() + static_cast<std::size_t>(j) * n;
      const std::size_t row = static_cast<std::size_t>(j) * n;
      for (int i = 0; i < n; ++i) {
        const double left = i > 0 ? psi[i - 1] : psi[i], right = i + 1 < n ? psi[i + 1] : psi[i];
        const double pm = (psi[i] - left) * inv, pp = (right - psi[i]) * inv;
        const double c = p.power - lambda * now_[static_cast<std::size_t>(i)];
        double& guess = work_[row + i];
        double speed = 0.0;
        auto hc = [&](double pv, double& v) {
          const SpeedMin s = ham.speed(p.k, p.q, std::abs(pv), guess);
          guess = v = s.speed;
          return -c - a * pv - s.value;
        };
        double hg, b;
        if (!hold.exists) {
          const double sel = a < 0.0 ? pm : pp;
          hg = hc(sel, speed);
          b = a - (sel > 0.0 ? speed : (sel < 0.0 ? -speed : 0.0));
        } else {
          const double pbar = a > 0.0 ? hold.slope : (a < 0.0 ? -hold.slope : 0.0);
          const double hbar = -c - a * pbar - hold.value;
          const double pl = std::max(pm, pbar), pr = std::min(pp, pbar);
          double vl = 0.0, vr = 0.0;
          const double hl = pl == pbar ? hbar : hc(pl, vl);
          const double hr = pr == pbar ? hbar : hc(pr, vr);
          const double sel = hl >= hr ? pl : pr;
          speed = hl >= hr ? vl : vr;
          hg = hl >= hr ? hl : hr;
          b = sel == pbar ? 0.0 : a - (sel > 0.0 ? speed : -speed);
        }
        const double lap = (right - 2.0 * psi[i] + left) * inv * inv;
        acc[row + i] = nu * lap - hg;
        const double bl = i > 0 ? bits[i - 1] : bits[i], br = i + 1 < n ? bits[i + 1] : bits[i];
        const double transport = b > 0.0 ? b * (br - bits[i]) * inv : b * (bits[i] - bl) * inv;
        acc_bits[row + i] = transport + nu * (br - 2.0 * bits[i] + bl) * inv * inv +
                            now_[static_cast<std::size_t>(i)];
        slope = std::max(slope, std::max(std::abs(pm), std::abs(pp)));
        if (i > 0) growth = std::max(growth, std::abs(acc[row + i] - acc[row + i - 1]) * inv);
      }
    }
    // The step must stay stable for the gradients it makes: |psi_y| grows by at most
    // dt max|d acc / dy| (acc's slope), so the speed bound is taken there; halved until it holds.
    double dt = std::min(p.horizon / kMinSteps, p.horizon - tau);
    for (;;) {
      const double reach = wind_reach + ham.speed_bound(p.k, p.q, slope + dt * growth);
      if (dt * (reach * inv + 2.0 * nu * inv * inv) <= p.cfl) break;
      dt *= 0.5;
      if (dt < p.horizon * kMinStep)
        throw InputError("costs.a_m",
                         "the movement-aware floor's explicit HJB would need more than 1e8 time "
                         "steps here (moving is almost free, so its UAVs fly too fast for the "
                         "offset grid); raise costs.a_m");
    }
    if (tau + dt >= p.horizon * (1.0 - 1e-12)) dt = p.horizon - tau;
    for (std::size_t k = 0; k < psi_.size(); ++k) {
      psi_[k] += dt * acc[k];
      bits_[k] += dt * acc_bits[k];
    }
    if (m > 1) {
      gust_factors(p, dt, lower_, diag_, upper_);
      for (int i = 0; i < n; ++i) {
        gust_solve(lower_, diag_, upper_, psi_.data() + i, m, n);
        gust_solve(lower_, diag_, upper_, bits_.data() + i, m, n);
      }
    }
    tau += dt;
    ++out.steps;
  }
  double value = 0.0, bits = 0.0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double w =
          p.gust_mass[static_cast<std::size_t>(j)] * p.mass[static_cast<std::size_t>(i)];
      const double r = rate_at(p.y0 + i * p.dy);
      value += w * (psi_[static_cast<std::size_t>(j) * n + i] + half * (least - lambda * r));
      bits += w * (bits_[static_cast<std::size_t>(j) * n + i] + half * r);
    }
  out.value = value;
  out.bits = bits;
  out.energy = value + lambda * bits;
  return out;
}

DinkelbachResult dinkelbach(OffsetControl& control, double lo, const DinkelbachOptions& o) {
  const OffsetProblem& p = control.problem();
  const double scale = std::max(p.power, 1e-300) * (p.horizon + p.sample_dt);  // [J]
  DinkelbachResult r;
  auto eval = [&](double lambda) {
    ++r.evaluations;
    return control.evaluate(lambda);
  };
  OffsetValue low = eval(lo);
  while (low.value < 0.0 && r.evaluations < o.max_evaluations) low = eval(lo *= 0.5);
  OffsetValue high = eval(2.0 * lo);
  while (high.value > 0.0 && r.evaluations < o.max_evaluations) {
    low = high;
    high = eval(2.0 * high.lambda);
  }
  OffsetValue best = std::abs(low.value) <= std::abs(high.value) ? low : high;
  OffsetValue last = high;
  while (r.evaluations < o.max_evaluations) {
    if (std::abs(best.value) <= o.tolerance * scale ||
        high.lambda - low.lambda <= o.tolerance * high.lambda) {
      r.converged = true;
      break;
    }
    // Dinkelbach's step: the root of F's tangent at the last lambda, F' = -bits.
    double next = last.bits > 0.0 ? last.energy / last.bits : 0.5 * (low.lambda + high.lambda);
    if (!(next > low.lambda && next < high.lambda)) next = 0.5 * (low.lambda + high.lambda);
    last = eval(next);
    (last.value >= 0.0 ? low : high) = last;
    if (std::abs(last.value) < std::abs(best.value)) best = last;
  }
  if (!r.converged)
    r.converged = std::abs(best.value) <= o.tolerance * scale ||
                  high.lambda - low.lambda <= o.tolerance * high.lambda;
  r.lambda = best.lambda;
  r.at = best;
  r.lo = low.lambda;
  r.hi = high.lambda;
  return r;
}

OffsetProblem offset_problem(const Scenario& s, const Hamiltonian& ham, const MoveFloorOptions& o) {
  if (s.geometry.dims != 1)
    throw InputError("geometry.dims",
                     "value " + std::to_string(s.geometry.dims) +
                         ": the movement-aware floor is built for the line only (geometry.dims: "
                         "1); the plane's needs a 2-D offset HJB, which mfswarm does not have yet");
  if (s.users.pairing != Pairing::random)
    throw InputError("users.pairing",
                     "value sorted: the movement-aware floor takes the initial offset law of a "
                     "random pairing (the UAV density convolved with the users'); set "
                     "users.pairing: random");
  const ChannelParams c = ChannelParams::from(s);
  const FlightModel fm(s.airframe, s.costs.a_m);
  const double top = std::max(max_d2d(s), 0.0);
  const double dh = std::max(c.altitude - c.user_height, 1e-3);
  const std::vector<Segment> users = user_segments(s);
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo;
  for (const Segment& g : users) {
    u_lo = std::min(u_lo, g.a);
    u_hi = std::max(u_hi, g.b);
  }
  const double mu = s.initial.mean_x, sd = std::max(s.initial.std, 1e-9);
  // The narrowest bump of the initial offset law: the UAVs' Gaussian widened by one hotspot (or
  // one map cell) of users, whose scale the grid must resolve [m].
  double narrow = std::numeric_limits<double>::infinity();
  if (!s.users.map.weight.empty())
    narrow = (s.geometry.x_max - s.geometry.x_min) / s.users.map.rows / std::sqrt(12.0);
  for (const Hotspot& h : user_hotspots(s.users))
    narrow = std::min(narrow, h.shape == HotspotShape::uniform ? h.size / std::sqrt(12.0) : h.size);
  const double law_sd = std::sqrt(sd * sd + narrow * narrow);
  const double noise = std::sqrt(wind_variance(s.wind, s.horizon));
  const double A = s.wind.mean_x;
  // The grid (z = y - A t): the initial law, the user's track z = -A t and the noise's reach.
  const double lo =
      std::min({mu - kLawReach * sd - u_hi, 0.0, -A * s.horizon}) - dh - kNoiseReach * noise;
  const double hi =
      std::max({mu + kLawReach * sd - u_lo, 0.0, -A * s.horizon}) + dh + kNoiseReach * noise;
  double dy = o.dy > 0.0 ? o.dy : std::min(dh / 64.0, law_sd / 8.0);
  dy = std::max(dy, (hi - lo) / (o.max_nodes - 1));
  const int n = static_cast<int>(std::ceil((hi - lo) / dy)) + 1;
  OffsetProblem p;
  p.y0 = lo;
  p.dy = dy;
  p.nodes = n;
  // The rate of the offset, held at its value at the farthest link of the domain beyond it (no
  // UAV of the domain is farther from its user); a loiter's the orbit average (orbit_rate.hpp).
  // Tabulated on |y| a quarter step apart (linear between: relative error ~ (dy / 4h)^2 / 8).
  std::unique_ptr<OrbitRate> orbit;
  if (fm.loiter().active()) orbit = std::make_unique<OrbitRate>(c, fm.loiter().radius, top);
  p.rate_step = std::min(0.25 * dy, std::max(top, dy) / 4.0);
  const int table = static_cast<int>(std::ceil(top / p.rate_step)) + 1;
  for (int k = 0; k < table; ++k) {
    const double d = std::min(k * p.rate_step, top);
    p.rate.push_back(orbit ? orbit->at(d) : expected_rate(c, d));
  }
  p.mass.resize(static_cast<std::size_t>(n));
  auto cdf = [&](double t) {
    double f = 0.0;
    for (const Segment& g : users) f += offset_cdf(g, mu, sd, t);
    return f;
  };
  double below = cdf(lo - 0.5 * dy), total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double above = cdf(lo + i * dy + 0.5 * dy);
    p.mass[static_cast<std::size_t>(i)] = std::max(above - below, 0.0);
    total += p.mass[static_cast<std::size_t>(i)];
    below = above;
  }
  for (double& w : p.mass) w /= total;
  p.ham = &ham;
  p.k = 1.0;
  p.q = fm.kinetic() ? s.costs.a_m : 0.0;
  p.power = c.tx_power_w + s.costs.a_e + ham.hold_power();
  p.wind = A;
  p.horizon = s.horizon;
  p.sample_dt = s.sim.dt;
  if (s.wind.model == WindModel::brownian) {
    p.eta = s.wind.eta;
  } else {
    const int m = std::max(3, o.gust_nodes | 1);
    const double sg = s.wind.sigma_u / std::sqrt(2.0 * s.wind.theta);
    p.gust_step = 2.0 * kGustReach * sg / (m - 1);
    p.theta = s.wind.theta;
    p.sigma_u = s.wind.sigma_u;
    p.gust_mass.assign(static_cast<std::size_t>(m), 0.0);
    double sum = 0.0;
    for (int j = 0; j < m; ++j) {
      const double g = -kGustReach * sg + j * p.gust_step;
      const double w =
          normal_cdf((g + 0.5 * p.gust_step) / sg) - normal_cdf((g - 0.5 * p.gust_step) / sg);
      p.gust_mass[static_cast<std::size_t>(j)] = w;
      sum += w;
    }
    for (double& w : p.gust_mass) w /= sum;
  }
  return p;
}

MoveFloor move_floor(const Scenario& s, const MoveFloorOptions& o) {
  const FlightModel fm(s.airframe, s.costs.a_m);
  const std::unique_ptr<Hamiltonian> ham = make_hamiltonian(fm);
  OffsetProblem p = offset_problem(s, *ham, o);
  MoveFloor f;
  f.nodes = p.nodes;
  f.gust_nodes = static_cast<int>(p.gust_mass.size());
  f.y_min = p.y0;
  f.dy = p.dy;
  f.y_max = p.y0 + (f.nodes - 1) * p.dy;
  {
    // The share of the initial offset law beyond the grid, before offset_problem normalised it.
    const std::vector<Segment> users = user_segments(s);
    const double sd = std::max(s.initial.std, 1e-9);
    double inside = 0.0;
    for (const Segment& g : users)
      inside += offset_cdf(g, s.initial.mean_x, sd, f.y_max + 0.5 * p.dy) -
                offset_cdf(g, s.initial.mean_x, sd, f.y_min - 0.5 * p.dy);
    f.mass_outside = std::max(1.0 - inside, 0.0);
  }
  OffsetControl control(std::move(p));
  const DinkelbachResult r = dinkelbach(control, energy_floor(s).energy_floor, o.dinkelbach);
  f.energy_floor_move = r.lambda;
  f.energy = r.at.energy;
  f.bits = r.at.bits;
  f.residual = r.at.value / (control.problem().power * (s.horizon + s.sim.dt));
  f.evaluations = r.evaluations;
  f.steps = r.at.steps;
  return f;
}

}  // namespace mfswarm::study
