#include "mfswarm/mfg/memory.hpp"

#include <algorithm>

#include "mfg_state.hpp"
#include "mfswarm/mfg/big_buffer.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/solve.hpp"

namespace mfswarm {
namespace {

constexpr double kDouble = sizeof(double);
constexpr double kSlack = 0.03;  // [-] of the arrays' total

// Levels the table keeps and the values per level of its vector and scalar fields.
struct TableShape {
  double levels = 0.0, cells = 0.0, dims = 1.0;
};

TableShape table_shape(const Scenario& s) {
  const Grid g = make_grid(s);
  return {static_cast<double>(g.steps() / table_stride(s, g.steps()) + 1),
          static_cast<double>(g.cells()), static_cast<double>(g.dims)};
}

// The game's populations: K for users.types, 1 for the paper's one population.
int type_count(const Scenario& s) {
  return s.users.types == UserTypes::one ? 1 : std::max(1, type_partition(s).count());
}

}  // namespace

double estimate_table_bytes(const Scenario& s, bool velocity_only) {
  const TableShape t = table_shape(s);
  if (velocity_only) return kDouble * t.levels * t.dims * t.cells;
  // velocity, grad_psi, flock_q (dims each), flock_s, density, value; expected_rate and the
  // collision fraction besides; K > 1 types each their velocity, grad_psi, density, value and
  // expected rate.
  const double K = type_count(s);
  const double per_type = K > 1 ? K * (t.levels * (2.0 * t.dims + 2.0) * t.cells + t.cells) : 0.0;
  return kDouble * (t.levels * (3.0 * t.dims + 3.0) * t.cells + t.cells + t.levels + per_type);
}

MemoryEstimate estimate_solve_memory(const Scenario& s, int threads) {
  const Grid g = make_grid(s);
  const double n = g.cells(), nt = g.time.size, dims = g.dims;
  const int K = type_count(s);
  const double total = K * nt * dims * n;  // values of v, every type's
  const bool anderson = s.mfg.iteration == Iteration::anderson;
  const int a_stride = anderson ? anderson_stride(s, g, 0) : 1;
  // What the mixer holds (fixed_point.cpp, anderson.cpp): the last x and f of the mixed
  // quantity, its 2 window difference columns (allocated as the history fills), and F(v)
  // (stride 1) or the reduced R v and R F(v) (stride > 1).
  const double window = anderson ? s.mfg.anderson_window : 0.0;
  const double mixed =
      a_stride == 1 ? total
                    : dims * n * static_cast<double>(coarse_levels(g.time.size, a_stride).size());
  const double columns = detail::BigBuffer::bytes(static_cast<std::size_t>(mixed));
  const double mixing =
      (2.0 + 2.0 * window) * columns + kDouble * (a_stride == 1 ? total : 2.0 * mixed);
  const double table = estimate_table_bytes(s);
  // v in double, or in single precision for long horizons in the plane.
  const double control =
      (detail::MfgState::single_velocity(s, g.time.size, a_stride == 1) ? 4.0 : kDouble) * total;
  // The density as held: every level, or the checkpoints and one block between them.
  const int checkpoint = detail::MfgState::checkpoint_stride(g.time.size, s.mfg.checkpoint_every);
  const double density =
      K * kDouble * n * detail::MfgState::density_levels(g.time.size, checkpoint);
  // The final pass hands back the levels of v (and of m when every level is stored) it has
  // consumed as the table fills from its last level down (fixed_point.cpp), so it needs the table
  // only beyond what it releases.
  const double released = K > 1 ? 0.0 : control + (checkpoint == 1 ? density : 0.0);
  const double table_beyond = std::max(0.0, table - released);

  MemoryEstimate e;
  e.add("fields", control + density);
  if (mixing >= table_beyond)
    e.add("mixing", mixing);
  else
    e.add("table", table_beyond);
  const bool collision = s.costs.congestion == Congestion::collision && s.costs.w_c != 0.0;
  e.add("levels", detail::MfgState::work_bytes(g.space[0].size, g.dims == 2 ? g.space[1].size : 1,
                                               g.dims, std::max(1, threads), collision,
                                               s.airframe.model != AirframeModel::kinetic || K > 1,
                                               K) +
                      2.0 * K * kDouble * n);  // and the rates and energy weights on the grid
  if (s.mfg.coarse_grids > 0) e.add("coarse", estimate_table_bytes(coarser_grid(s), true));
  // What the process holds beyond the counted arrays at the peak (freed transients the allocator
  // keeps, partial pages, library buffers): 1-4% in the measurements of docs/robustness.md.
  e.add("slack", kSlack * e.total());
  return e;
}

}  // namespace mfswarm
