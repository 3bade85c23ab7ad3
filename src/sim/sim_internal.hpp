#pragma once
// Pieces of the step shared between its source files (not part of the public API).
#include <algorithm>
#include <cstdint>

#include "mfswarm/sim/step.hpp"
#include "philox_block.hpp"
#include "vector_math.hpp"

namespace mfswarm::detail {

// The number of time series a run collects (RunResult::series; simulate.cpp).
int series_count();

// The channel draw of UAVs [i0, i1) at t_k, k = st.step (i0 even): LOS state, rate and, for
// `local` control on the large-scale rate, rate_ls. Returns the UAVs with a non-finite or
// non-positive rate. `independent` (channel_draw.cpp) and `spatial` (channel_spatial.cpp, which
// also updates the latents in st).
std::int64_t draw_channel(const StepParams& p, const Rng& rng, const UserLinks& users,
                          SwarmState& st, int i0, int i1);
std::int64_t draw_channel_spatial(const StepParams& p, const Rng& rng, const UserLinks& users,
                                  SwarmState& st, int i0, int i1);

// The interval k of the link table holding d2d and the weight w of its right node (held at the
// table's last node beyond it): tabulated_budget's look-up. last = link_table_last(p).
inline int link_table_last(const StepParams& p) {  // the last interval's left node
  return static_cast<int>(p.link_table.size() / 3) - 2;
}
inline void link_node(double d2d, double link_step, int last, int& k, double& w) {
  const double s = d2d / link_step;
  k = static_cast<int>(s);
  k = k < 0 ? 0 : (k > last ? last : k);
  w = std::min(s - k, 1.0);
}
// tabulated_budget(p, d2d) with last = link_table_last(p) given, inline for the channel loop.
inline LinkBudget tabulated_budget(const StepParams& p, int last, double d2d) {
  int k = 0;
  double w = 0.0;
  link_node(d2d, p.link_step, last, k, w);
  const double* a = p.link_table.data() + 3 * k;
  LinkBudget b;
  b.d2d = d2d;
  b.pl_los_db = a[0] + w * (a[3] - a[0]);
  b.pl_nlos_db = a[1] + w * (a[4] - a[1]);
  b.p_los = a[2] + w * (a[5] - a[2]);
  b.sigma_los_db = p.sigma_los_db;
  b.sigma_nlos_db = p.sigma_nlos_db;
  return b;
}

// Phi^-1(p) for p in [0, 1], clamped to [-kLatentBound, kLatentBound] (channel_spatial.cpp).
constexpr double kLatentBound = 10.0;  // P(|g| > 10) = 1.5e-23 for g ~ N(0, 1) [-]
double normal_quantile(double p);

// The pieces both channel draws share (channel_draw.cpp); they work on blocks of at most
// kChannelBlock UAVs starting at an even UAV b0.
constexpr int kChannelBlock = 256;  // UAVs per block (even) [-]
constexpr double kLn2 = 0.69314718055994530942;
constexpr double kLn10Over10 = 0.23025850929940456840;  // ln(10) / 10

struct ChannelBlockConstants {
  bool need_ls = false;     // `local` control on the large-scale rate: fill rate_ls
  bool rayleigh = false;    // fading gain -ln u, else 1
  double log_snr0 = 0.0;    // ln(P_u / (N_0 B))
  double rate_scale = 0.0;  // B / ln 2 [bit/s]
  VecIsa isa = VecIsa::sse2;
};
ChannelBlockConstants channel_block_constants(const StepParams& p);

// The LOS and fading uniforms of UAVs b0 .. b0 + len - 1 from `los` (UAVs 2m and 2m + 1 share
// counter m); u_los may be null.
void draw_link_uniforms(PhiloxBlock& los, int b0, int len, double* u_los, double* u_fade);

// Rates of UAVs b0 + j (j < len) from arg[j] = ln of the mean SNR and their fading uniforms:
// st.rate and (need_ls) st.rate_ls; returns how many rates are non-finite or non-positive.
std::int64_t block_rates(const ChannelBlockConstants& c, SwarmState& st, int b0, int len,
                         const double* u_fade, const double* arg);

// The block of Rng::bits(a, k, purpose) for consecutive a (set `first`), under rng's key.
inline PhiloxBlock philox_block_of(const Rng& rng, std::uint32_t k, Purpose purpose) {
  PhiloxBlock b;
  b.k0 = rng.key()[0];
  b.k1 = rng.key()[1];
  b.c1 = k;
  b.c2 = static_cast<std::uint32_t>(purpose);
  return b;
}

// Standard normals z[2q], z[2q + 1] (q < pairs) of the Box–Muller pair of counter m0 + q at step
// k for `purpose`: Rng::normal2's construction with SLEEF's sincospi and log for libm's (so a last
// bit may differ from normal2's) (normal_draw.cpp).
void draw_normals(const Rng& rng, std::uint32_t k, Purpose purpose, std::uint32_t m0, int pairs,
                  double* z);
// Standard normals z[4q .. 4q + 3] (q < quads): two Box–Muller pairs of counter m0 + q, each from
// two 32-bit words (angle and radius), at half the Philox draws of draw_normals; the radius
// resolution 2^-32 bounds |z| by 6.77, cutting a tail of mass 1.3e-11.
void draw_normals32(const Rng& rng, std::uint32_t k, Purpose purpose, std::uint32_t m0, int quads,
                    double* z);

// `cucker_smale` control: v(t_k) from v(t_{k-1}) and z(t_k) by the exact pair sums of every UAV
// (cucker_smale.cpp). Rows are split in tasks of kCuckerSmaleRows UAVs on `pool`; each row sums
// its partners in index order, so the velocities do not depend on the pool.
inline constexpr int kCuckerSmaleRows = 128;  // [-]
void cucker_smale_update(const StepParams& p, SwarmState& st, SlabPool* pool);

// `cucker_smale` with repulsion: the step's flow of the close pairs, their repulsion and
// alignment in sub-steps (cucker_smale_near.cpp). From z(t_k) in st.x, st.y and the velocities
// after the kick in st.vx, st.vy (kicked: the velocities before it in st.cs_vx, st.cs_vy, whose
// share of the kick for the flown pairs is taken back) it writes each UAV's displacement over the
// step to st.cs_dx, st.cs_dy and its velocity at the step's end to st.cs_vx, st.cs_vy (a UAV
// without close partners: v dt and v), and adds to st.cs_unresolved and st.cs_substeps. The
// groups of close UAVs are flown in a fixed order, so the result does not depend on `pool`.
void cucker_smale_near_flow(const StepParams& p, SwarmState& st, bool kicked, SlabPool* pool);

// The alignment sums A_i = sum_j psi~(x_i, x_j) (v_j - v_i) of every UAV on the line, into out
// (n), by the mesh of cucker_smale_mesh.cpp: cloud-in-cell deposit of 1 and v on cells of
// p.cs_mesh_step, the kernel's point values convolved by FFT, interpolated back with the same
// weights. psi~ is the bilinear interpolation of psi(xi - eta) on the mesh, so each pair errs by
// at most step^2 / 4 max |psi''| = step^2 beta gamma^(beta + 1) / 2 and
// |A~_i - A_i| <= that times sum_j |v_j - v_i|. The deposit is serial and the interpolation split
// on `pool`: the sums do not depend on the thread count.
void cucker_smale_mesh(const StepParams& p, SwarmState& st, double* out, SlabPool* pool);

// The median of v[0, n) (the middle order statistic, or the mean of the two middle ones for even
// n), selected on `pool`; m was allocated for n (median_select.cpp).
double median(const double* v, int n, SlabPool* pool, MedianScratch& m);

}  // namespace mfswarm::detail
