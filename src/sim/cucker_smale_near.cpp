// `cucker_smale` with repulsion: the step's flow of the close pairs in adaptive sub-steps
// (docs/model.md section 9, "Integrator"). The kick of cucker_smale.cpp applies the alignment of
// every pair and the repulsion of the pairs beyond the near radius R, at z(t_k); here
// - the pairs whose straight paths over the step, widened by each UAV's deviation budget e_i,
//   come within R are listed (an exact pass over all pairs) and grouped into the connected sets
//   of close UAVs;
// - the kick's share of each listed pair is taken back, and each group flies the step with the
//   whole repulsion and alignment of its pairs by velocity Verlet, in its own sub-steps h: every
//   listed pair's separation r changes by at most kappa_d r in a sub-step (the proven bound) and
//   h omega <= kappa_omega for its radial stiffness omega; the other UAVs fly straight;
// - a UAV that leaves its straight path by more than e_i gets twice the budget and is listed
//   with every UAV its wider path could now come within R of; a group that gains a partner so is
//   merged with it and flown again from the step's start.
// The groups are flown in a fixed order from copies of the state, so the result does not depend
// on the thread count. Buffers grow to the largest step seen and are kept.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "sim_internal.hpp"

namespace mfswarm::detail {
namespace {

constexpr double kDisplacement = 0.25;  // kappa_d: a sub-step moves a pair by <= kappa_d r [-]
constexpr double kStiffness = 0.03;     // kappa_omega: h omega of a sub-step [-]
constexpr double kFirstBudget = 0.25;   // a UAV's first deviation budget, in R [-]
constexpr int kMaxSubsteps = 1 << 17;   // per group and step; beyond, the rest flies straight
constexpr int kMaxRegroups = 256;       // merges of one step; beyond, groups fly as they are
constexpr int kBlock = 256;             // partners per block of the listing pass [-]

using Pair = std::pair<int, int>;  // UAVs (i, j), i < j

// The constants of one step's flow.
struct NearConstants {
  double dt = 0.0;     // [s]
  double k_r = 0.0;    // K_r [m^(2 theta)/s^2]
  double theta = 0.0;  // [-]
  bool theta_three_halves = false, theta_two = false;
  double k_a = 0.0;  // K_a / N [m^(2 beta)/s]
  double inv_gamma = 0.0, beta = 0.0;
  bool beta_half = false;
  double r_near = 0.0;     // R [m]
  double stiffness = 0.0;  // 2 (2 theta - 1) K_r: omega^2 = this r^-2theta
};

inline double neg_pow_theta(const NearConstants& c, double s) {  // s^-theta, s > 0
  if (c.theta_three_halves) return 1.0 / (s * std::sqrt(s));
  return c.theta_two ? 1.0 / (s * s) : std::pow(s, -c.theta);
}
inline double kernel(const NearConstants& c, double s) {  // psi = (1/gamma + s)^-beta
  return c.beta_half ? 1.0 / std::sqrt(c.inv_gamma + s) : std::pow(c.inv_gamma + s, -c.beta);
}

// The squared closest approach of two straight paths d + u tau, tau in [0, dt] [m^2].
inline double closest_approach2(double dx, double dy, double ux, double uy, double dt) {
  const double uu = ux * ux + uy * uy;
  const double tau = uu > 0.0 ? std::clamp(-(dx * ux + dy * uy) / uu, 0.0, dt) : 0.0;
  const double mx = dx + ux * tau, my = dy + uy * tau;
  return mx * mx + my * my;
}

}  // namespace

class CsNear {
 public:
  void flow(const StepParams& p, SwarmState& st, bool kicked, SlabPool* pool);

 private:
  template <bool kPlane>
  void list_pairs(const NearConstants& c, const SwarmState& st, SlabPool* pool);
  // Lists UAV i with every UAV whose straight path comes within R + e_i + e_j of its own and is
  // not listed with it yet, marking them to fly again; returns how many were added.
  int add_partners(const NearConstants& c, const SwarmState& st, int i);
  void make_groups(const NearConstants& c, const SwarmState& st, bool kicked);
  // The kick's share of the pair (i, j) on UAV i, its velocity change [m/s]; j's is the opposite.
  void kick_share(const NearConstants& c, const SwarmState& st, int i, int j, double& fx,
                  double& fy) const;
  // Flies group g over the step into res_*; false when a UAV that left its budget gained a
  // partner (checked), so that the groups must be made again.
  template <bool kPlane>
  bool fly_group(const NearConstants& c, const SwarmState& st, int g, bool checked);
  // a = the repulsion and alignment of group g's pairs at displacements p and velocities q;
  // pf_ = s^-theta.
  template <bool kPlane>
  void accel(const NearConstants& c, int g);

  std::vector<std::vector<Pair>> task_pairs_;  // per task of rows: listed pairs
  std::vector<Pair> pairs_;                    // all of them, sorted up to sorted_
  std::size_t sorted_ = 0;
  std::vector<Pair> flown_;         // the pairs flown in the last step
  std::vector<double> budget_;      // e_i [m] (N)
  std::vector<double> span_;        // D_i = dt |w_i - mean w| [m] (N)
  std::vector<std::uint8_t> done_;  // UAV flown with its present group (N)
  // Each UAV's result: displacement over the step and velocity at its end [m, m/s] (N each).
  std::vector<double> res_dx_, res_dy_, res_vx_, res_vy_;
  std::vector<std::uint8_t> res_unresolved_;   // (N)
  std::vector<int> slot_;                      // UAV -> index in active_, or -1 (N)
  std::vector<int> active_;                    // the UAVs of listed pairs, ascending
  std::vector<int> parent_, group_of_;         // union-find and group per active UAV
  std::vector<int> group_start_, pair_start_;  // per group: first UAV and pair (+ the end)
  std::vector<int> uav_;                       // group-ordered local index -> UAV
  std::vector<int> local_;                     // active index -> group-ordered local index
  // Per group-ordered UAV: displacement p, velocity q, acceleration a [m, m/s, m/s^2] and the
  // straight velocity w.
  std::vector<double> px_, py_, qx_, qy_, ax_, ay_, wx_, wy_;
  std::vector<std::uint8_t> unresolved_;
  // Per group-ordered pair: its local UAVs, the separation at the step's start d0 = z_i - z_j
  // and s^-theta at the last acceleration.
  std::vector<int> pi_, pj_;
  std::vector<double> d0x_, d0y_, pf_;
  std::int64_t substeps_ = 0;
  double closest_ = 0.0;  // the smallest separation at a sub-step's start [m]
};

// One exact pass over the pairs i < j: (i, j) is listed when the straight paths z + w tau,
// tau in [0, dt], come closer than R + e_i + e_j (the closest approach of d0 + u tau). Only a pair
// closer than R + e_i + e_j + D_i + D_j at the start can, D_i = dt |w_i - mean w| the UAV's
// straight drift: that test runs on every pair, the closest approach on those.
template <bool kPlane>
void CsNear::list_pairs(const NearConstants& c, const SwarmState& st, SlabPool* pool) {
  const int n = st.n;
  const int tasks = (n + kCuckerSmaleRows - 1) / kCuckerSmaleRows;
  if (static_cast<int>(task_pairs_.size()) < tasks) task_pairs_.resize(tasks);
  const double* x = st.x.data();
  const double* y = st.y.data();
  const double* wx = st.vx.data();
  const double* wy = st.vy.data();
  const double* e = budget_.data();
  const double* span = span_.data();
  run_slabs(pool, tasks, [&](int t) {
    std::vector<Pair>& out = task_pairs_[t];
    out.clear();
    const int i0 = t * kCuckerSmaleRows, i1 = std::min(n, i0 + kCuckerSmaleRows);
    alignas(64) double gap[kBlock];  // start distance^2 - (R + e_i + e_j + D_i + D_j)^2 [m^2]
    for (int i = i0; i < i1; ++i) {
      const double xi = x[i], yi = kPlane ? y[i] : 0.0;
      const double ri = c.r_near + e[i] + span[i];
      for (int j0 = i + 1; j0 < n; j0 += kBlock) {
        const int m = std::min(kBlock, n - j0);
#pragma omp simd
        for (int j = 0; j < m; ++j) {
          const double dx = xi - x[j0 + j], dy = kPlane ? yi - y[j0 + j] : 0.0;
          const double lim = ri + e[j0 + j] + span[j0 + j];
          gap[j] = dx * dx + dy * dy - lim * lim;
        }
        for (int j = 0; j < m; ++j) {
          if (!(gap[j] < 0.0)) continue;
          const int k = j0 + j;
          const double r = c.r_near + e[i] + e[k];
          const double d2 = closest_approach2(xi - x[k], kPlane ? yi - y[k] : 0.0, wx[i] - wx[k],
                                              kPlane ? wy[i] - wy[k] : 0.0, c.dt);
          if (d2 < r * r) out.emplace_back(i, k);
        }
      }
    }
  });
  pairs_.clear();
  for (int t = 0; t < tasks; ++t)
    pairs_.insert(pairs_.end(), task_pairs_[t].begin(), task_pairs_[t].end());
  sorted_ = pairs_.size();
}

int CsNear::add_partners(const NearConstants& c, const SwarmState& st, int i) {
  const bool plane = st.dims == 2;
  int added = 0;
  for (int j = 0; j < st.n; ++j) {
    if (j == i) continue;
    const double r = c.r_near + budget_[i] + budget_[j];
    const double dx = st.x[i] - st.x[j], dy = plane ? st.y[i] - st.y[j] : 0.0;
    const double ux = st.vx[i] - st.vx[j], uy = plane ? st.vy[i] - st.vy[j] : 0.0;
    if (!(closest_approach2(dx, dy, ux, uy, c.dt) < r * r)) continue;
    const Pair q{std::min(i, j), std::max(i, j)};
    if (std::binary_search(pairs_.begin(), pairs_.begin() + static_cast<long>(sorted_), q) ||
        std::find(pairs_.begin() + static_cast<long>(sorted_), pairs_.end(), q) != pairs_.end())
      continue;
    pairs_.push_back(q);
    done_[i] = done_[j] = 0;
    ++added;
  }
  return added;
}

// The UAVs of the listed pairs, grouped into connected sets (union-find), each group's UAVs and
// pairs contiguous and in index order; their starting state, the kick's share of each pair taken
// back (kicked).
void CsNear::make_groups(const NearConstants& c, const SwarmState& st, bool kicked) {
  if (sorted_ < pairs_.size()) {
    std::sort(pairs_.begin(), pairs_.end());
    sorted_ = pairs_.size();
  }
  for (int i : active_) slot_[i] = -1;
  active_.clear();
  const int np = static_cast<int>(pairs_.size());
  for (const Pair& q : pairs_) slot_[q.first] = slot_[q.second] = 0;  // marked
  for (int i = 0; i < st.n; ++i)
    if (slot_[i] == 0) {
      slot_[i] = static_cast<int>(active_.size());
      active_.push_back(i);
    }
  const int na = static_cast<int>(active_.size());
  parent_.resize(na);
  for (int k = 0; k < na; ++k) parent_[k] = k;
  auto find = [&](int k) {
    while (parent_[k] != k) k = parent_[k] = parent_[parent_[k]];
    return k;
  };
  for (const Pair& q : pairs_) {
    const int a = find(slot_[q.first]), b = find(slot_[q.second]);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the root is the group's first UAV
  }
  // Groups numbered by their first UAV; counting sort of UAVs and pairs by group.
  group_of_.assign(na, -1);
  int groups = 0;
  for (int k = 0; k < na; ++k) {
    const int r = find(k);
    group_of_[k] = r == k ? groups++ : group_of_[r];
  }
  group_start_.assign(groups + 1, 0);
  pair_start_.assign(groups + 1, 0);
  for (int k = 0; k < na; ++k) ++group_start_[group_of_[k] + 1];
  for (const Pair& q : pairs_) ++pair_start_[group_of_[slot_[q.first]] + 1];
  for (int g = 0; g < groups; ++g) {
    group_start_[g + 1] += group_start_[g];
    pair_start_[g + 1] += pair_start_[g];
  }
  uav_.resize(na);
  local_.resize(na);
  parent_.assign(group_start_.begin(), group_start_.end() - 1);  // the fill cursor per group
  for (int k = 0; k < na; ++k) {
    const int at = parent_[group_of_[k]]++;
    uav_[at] = active_[k];
    local_[k] = at;
  }
  for (auto* v : {&px_, &py_, &qx_, &qy_, &ax_, &ay_, &wx_, &wy_}) v->resize(na);
  unresolved_.resize(na);
  const bool plane = st.dims == 2;
  for (int at = 0; at < na; ++at) {
    const int i = uav_[at];
    px_[at] = py_[at] = 0.0;
    qx_[at] = wx_[at] = st.vx[i];
    qy_[at] = wy_[at] = plane ? st.vy[i] : 0.0;
  }
  pi_.resize(np);
  pj_.resize(np);
  d0x_.resize(np);
  d0y_.resize(np);
  pf_.resize(np);
  parent_.assign(pair_start_.begin(), pair_start_.end() - 1);
  for (const Pair& q : pairs_) {
    const int i = q.first, j = q.second;
    const int at = parent_[group_of_[slot_[i]]]++;
    const int li = local_[slot_[i]], lj = local_[slot_[j]];
    pi_[at] = li;
    pj_[at] = lj;
    d0x_[at] = st.x[i] - st.x[j];
    d0y_[at] = plane ? st.y[i] - st.y[j] : 0.0;
    if (!kicked) continue;
    // The second half of the kick's share: the pair flies the step (its first half belongs to
    // the previous step, taken back in flow() when that step flew it too).
    double fx = 0.0, fy = 0.0;
    kick_share(c, st, i, j, fx, fy);
    qx_[li] -= 0.5 * fx;
    qx_[lj] += 0.5 * fx;
    qy_[li] -= 0.5 * fy;
    qy_[lj] += 0.5 * fy;
  }
}

void CsNear::kick_share(const NearConstants& c, const SwarmState& st, int i, int j, double& fx,
                        double& fy) const {
  // dt K_a / N psi (v_j - v_i) from the velocities before the kick (st.cs_vx), and
  // dt K_r s^-theta (z_i - z_j) when the pair was beyond the near radius.
  const bool plane = st.dims == 2;
  const double dx = st.x[i] - st.x[j], dy = plane ? st.y[i] - st.y[j] : 0.0;
  const double s = dx * dx + dy * dy;
  const double w = c.dt * c.k_a * kernel(c, s);
  fx = w * (st.cs_vx[j] - st.cs_vx[i]);
  fy = plane ? w * (st.cs_vy[j] - st.cs_vy[i]) : 0.0;
  if (s > 0.0 && !(s < c.r_near * c.r_near)) {
    const double f = c.dt * c.k_r * neg_pow_theta(c, s);
    fx += f * dx;
    fy += f * dy;
  }
}

template <bool kPlane>
void CsNear::accel(const NearConstants& c, int g) {
  for (int k = group_start_[g]; k < group_start_[g + 1]; ++k) ax_[k] = ay_[k] = 0.0;
  for (int q = pair_start_[g]; q < pair_start_[g + 1]; ++q) {
    const int i = pi_[q], j = pj_[q];
    const double dx = d0x_[q] + (px_[i] - px_[j]);
    const double dy = kPlane ? d0y_[q] + (py_[i] - py_[j]) : 0.0;
    const double s = dx * dx + dy * dy;
    // Repulsion K_r s^-theta (z_i - z_j) (none between coincident UAVs: no direction) and
    // alignment K_a / N psi (v_j - v_i) on i, the opposite on j.
    pf_[q] = s > 0.0 ? neg_pow_theta(c, s) : 0.0;
    const double f = c.k_r * pf_[q], w = c.k_a * kernel(c, s);
    const double fx = f * dx + w * (qx_[j] - qx_[i]);
    ax_[i] += fx;
    ax_[j] -= fx;
    if constexpr (kPlane) {
      const double fy = f * dy + w * (qy_[j] - qy_[i]);
      ay_[i] += fy;
      ay_[j] -= fy;
    }
  }
}

template <bool kPlane>
bool CsNear::fly_group(const NearConstants& c, const SwarmState& st, int g, bool checked) {
  const int k0 = group_start_[g], k1 = group_start_[g + 1];
  const int q0 = pair_start_[g], q1 = pair_start_[g + 1];
  for (int k = k0; k < k1; ++k) unresolved_[k] = 0;
  double tau = 0.0, closest = INFINITY;
  std::int64_t substeps = 0;
  int added = 0;  // partners gained by UAVs that left their budgets
  accel<kPlane>(c, g);
  for (;;) {
    // The sub-step: the largest h <= dt - tau with h (|u| + h |a_i - a_j| / 2) <= kappa_d r and
    // h omega <= kappa_omega for every pair, u its relative velocity: the drift moves the pair by
    // h (u + h (a_i - a_j) / 2), so its separation changes by at most kappa_d r.
    double h = c.dt - tau;
    bool last = true;
    for (int q = q0; q < q1; ++q) {
      const int i = pi_[q], j = pj_[q];
      const double dx = d0x_[q] + (px_[i] - px_[j]);
      const double dy = kPlane ? d0y_[q] + (py_[i] - py_[j]) : 0.0;
      const double s = dx * dx + dy * dy;
      if (s == 0.0) {  // coincident: no direction, no repulsion
        unresolved_[i] = unresolved_[j] = 1;
        closest = 0.0;
        continue;
      }
      const double r = std::sqrt(s);
      closest = std::min(closest, r);
      const double ux = qx_[i] - qx_[j], uy = kPlane ? qy_[i] - qy_[j] : 0.0;
      const double gx = ax_[i] - ax_[j], gy = kPlane ? ay_[i] - ay_[j] : 0.0;
      const double un = std::sqrt(ux * ux + uy * uy), gn = std::sqrt(gx * gx + gy * gy);
      const double delta = kDisplacement * r;
      const double hq = std::min(2.0 * delta / (un + std::sqrt(un * un + 2.0 * gn * delta)),
                                 kStiffness / std::sqrt(c.stiffness * pf_[q]));
      if (hq < h) {
        h = hq;
        last = false;
      }
    }
    if (substeps == kMaxSubsteps || !(h > 0.0)) {  // unresolved: the rest of the step straight
      for (int k = k0; k < k1; ++k) {
        px_[k] += qx_[k] * (c.dt - tau);
        if constexpr (kPlane) py_[k] += qy_[k] * (c.dt - tau);
        unresolved_[k] = 1;
      }
      break;
    }
    // Kick, drift, kick; the second kick's acceleration (at the new positions, the half-step
    // velocities) also opens the next sub-step.
    const double half = 0.5 * h;
    for (int k = k0; k < k1; ++k) {
      qx_[k] += half * ax_[k];
      px_[k] += h * qx_[k];
      if constexpr (kPlane) {
        qy_[k] += half * ay_[k];
        py_[k] += h * qy_[k];
      }
    }
    accel<kPlane>(c, g);
    for (int k = k0; k < k1; ++k) {
      qx_[k] += half * ax_[k];
      if constexpr (kPlane) qy_[k] += half * ay_[k];
    }
    ++substeps;
    tau = last ? c.dt : tau + h;
    // A UAV off its straight path by more than e_i may meet a UAV it is not listed with: twice
    // the deviation it would reach at its present rate, and at least twice e_i, becomes its
    // budget, and the UAVs it could now meet are listed with it. The flight goes on (to find the
    // others that leave their budgets); its group flies again if it gained a partner.
    for (int k = k0; k < k1; ++k) {
      const double ex = px_[k] - wx_[k] * tau, ey = kPlane ? py_[k] - wy_[k] * tau : 0.0;
      const double dev = std::sqrt(ex * ex + ey * ey);
      double& e = budget_[uav_[k]];
      if (!(dev > e)) continue;
      const double rate = std::hypot(qx_[k] - wx_[k], kPlane ? qy_[k] - wy_[k] : 0.0);
      e = std::max(2.0 * e, 2.0 * (dev + rate * (c.dt - tau)));
      if (checked) {
        added += add_partners(c, st, uav_[k]);
      } else {
        unresolved_[k] = 1;
      }
    }
    if (last) break;
  }
  if (added > 0) {
    for (int k = k0; k < k1; ++k) done_[uav_[k]] = 0;
    return false;
  }
  substeps_ += substeps;
  closest_ = std::min(closest_, closest);
  for (int k = k0; k < k1; ++k) {
    const int i = uav_[k];
    res_dx_[i] = px_[k];
    res_vx_[i] = qx_[k];
    res_dy_[i] = py_[k];
    res_vy_[i] = qy_[k];
    res_unresolved_[i] = unresolved_[k];
    done_[i] = 1;
  }
  return true;
}

void CsNear::flow(const StepParams& p, SwarmState& st, bool kicked, SlabPool* pool) {
  const int n = st.n;
  const bool plane = p.dims == 2;
  NearConstants c;
  c.dt = p.dt;
  c.k_r = p.cs_repulsion;
  c.theta = p.cs_theta;
  c.theta_three_halves = p.cs_theta == 1.5;
  c.theta_two = p.cs_theta == 2.0;
  c.k_a = p.n > 0 ? p.cs_align_gain / p.dt : 0.0;
  c.inv_gamma = p.cs_inv_gamma;
  c.beta = p.cs_beta;
  c.beta_half = p.cs_beta == 0.5;
  c.r_near = p.cs_near_radius;
  c.stiffness = 2.0 * (2.0 * c.theta - 1.0) * c.k_r;
  if (static_cast<int>(slot_.size()) != n) {
    slot_.assign(n, -1);
    active_.clear();
  }
  // The kick at t_k stands for two half kicks, one closing the previous step and one opening
  // this one. For the pairs the previous step flew the closing half is taken back here
  // (make_groups takes back the opening half of the pairs this step flies), so that a pair's
  // repulsion and alignment act either in kicks or in the flow, never in both (impulse multiple
  // time stepping).
  if (kicked)
    for (const Pair& q : flown_) {
      double fx = 0.0, fy = 0.0;
      kick_share(c, st, q.first, q.second, fx, fy);
      st.vx[q.first] -= 0.5 * fx;
      st.vx[q.second] += 0.5 * fx;
      if (plane) {
        st.vy[q.first] -= 0.5 * fy;
        st.vy[q.second] += 0.5 * fy;
      }
    }
  // Every UAV flies straight unless its group says otherwise; D_i from the mean velocity of the
  // finite ones, in UAV order.
  double mx = 0.0, my = 0.0;
  int finite = 0;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(st.vx[i]) && std::isfinite(st.vy[i])) {
      mx += st.vx[i];
      my += st.vy[i];
      ++finite;
    }
  if (finite > 0) {
    mx /= finite;
    my /= finite;
  }
  span_.resize(n);
  for (auto* v : {&res_dx_, &res_dy_, &res_vx_, &res_vy_}) v->resize(n);
  res_unresolved_.assign(n, 0);
  done_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const double vy = plane ? st.vy[i] : 0.0;
    span_[i] = p.dt * std::hypot(st.vx[i] - mx, vy - my);
    res_dx_[i] = st.vx[i] * p.dt;
    res_dy_[i] = vy * p.dt;
    res_vx_[i] = st.vx[i];
    res_vy_[i] = vy;
  }
  budget_.assign(n, kFirstBudget * c.r_near);
  if (plane) {
    list_pairs<true>(c, st, pool);
  } else {
    list_pairs<false>(c, st, pool);
  }
  make_groups(c, st, kicked);
  closest_ = INFINITY;
  substeps_ = 0;
  // Groups in order; one that gains a partner sends the loop back to the first group not flown
  // with its present members (the merged one among them).
  int regroups = 0;
  for (int g = 0; g + 1 < static_cast<int>(group_start_.size());) {
    bool flown = true;
    for (int k = group_start_[g]; k < group_start_[g + 1] && flown; ++k) flown = done_[uav_[k]];
    if (flown) {
      ++g;
      continue;
    }
    const bool checked = regroups < kMaxRegroups;
    if (plane ? fly_group<true>(c, st, g, checked) : fly_group<false>(c, st, g, checked)) {
      ++g;
      continue;
    }
    ++regroups;
    make_groups(c, st, kicked);
    g = 0;
  }
  std::int64_t unresolved = 0;
  for (int i = 0; i < n; ++i) {
    st.cs_dx[i] = res_dx_[i];
    st.cs_vx[i] = res_vx_[i];
    st.cs_dy[i] = plane ? res_dy_[i] : 0.0;
    st.cs_vy[i] = plane ? res_vy_[i] : 0.0;
    unresolved += res_unresolved_[i];
  }
  st.cs_unresolved += unresolved;
  st.cs_substeps += substeps_;
  st.cs_closest = closest_;
  flown_ = pairs_;
}

void cucker_smale_near_flow(const StepParams& p, SwarmState& st, bool kicked, SlabPool* pool) {
  if (!st.cs_near) st.cs_near = std::make_shared<CsNear>();
  st.cs_near->flow(p, st, kicked, pool);
}

}  // namespace mfswarm::detail
