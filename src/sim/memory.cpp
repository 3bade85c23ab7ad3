#include "mfswarm/sim/memory.hpp"

#include <algorithm>
#include <cmath>

#include "sim_internal.hpp"

namespace mfswarm {

MemoryEstimate estimate_simulate_memory(const Scenario& s, int threads) {
  const double reps = std::max(0, s.sim.replications);
  const double steps = std::max(0L, std::lround(s.horizon / s.sim.dt));
  const double nt = steps + 1, n = s.geometry.num_uavs, dims = s.geometry.dims;
  const int every = s.sim.snapshot_every;
  const double ns = every > 0 ? std::floor(steps / every) + 1 : 0.0;
  // Per UAV and replication thread: the state's 8 doubles and LOS byte (and the spatial channel's
  // 4 doubles), the user's 2, and the step's scratch (flags, e/R, order, median keys, the
  // collision engine's sort or cell list), about 100 bytes.
  const double spatial = s.channel.consistency == ChannelConsistency::spatial ? 4.0 : 0.0;
  const double per_uav = 8.0 * (8.0 + spatial + 2.0) + 1.0 + 100.0;
  const double workers = std::max(1.0, std::min<double>(std::max(1, threads), reps));
  MemoryEstimate e;
  e.add("series", 8.0 * detail::series_count() * (reps * nt + 2.0 * nt));
  e.add("snapshots", 4.0 * reps * ns * n * dims);
  e.add("swarm", workers * n * per_uav);
  return e;
}

}  // namespace mfswarm
