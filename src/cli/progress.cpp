#include "cli/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace mfswarm::cli {

// Redraw at most this often, so that a fast loop does not flood the terminal [s].
constexpr double kRedrawInterval = 0.1;

Progress::Progress(bool enabled, std::string label, bool log_lines)
    : enabled_(enabled),
      log_lines_(log_lines && !enabled),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::string Progress::bar_line(const std::string& label, long done, long total, double elapsed,
                               int width) {
  const double share = total > 0 ? std::clamp(double(done) / double(total), 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(share * width));
  // ETA: the remaining work at the pace so far, elapsed * (total - done) / done.
  const double eta = done > 0 ? elapsed * double(total - done) / double(done) : -1.0;
  return label + " [" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '.') + "] " + std::to_string(done) +
         "/" + std::to_string(total) + "  elapsed " + duration(elapsed) + "  ETA " + duration(eta);
}

std::string Progress::simulation_line(const std::string& label, const SimProgress& p,
                                      double elapsed, int width) {
  const double share =
      p.steps_total > 0 ? std::clamp(double(p.steps_done) / double(p.steps_total), 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(share * width));
  const double uav_steps = double(p.steps_done) * p.num_uavs;
  const double rate = elapsed > 0 ? uav_steps / elapsed : 0.0;
  // ETA: the remaining steps at the pace so far.
  const double eta =
      p.steps_done > 0 ? elapsed * double(p.steps_total - p.steps_done) / double(p.steps_done) : -1;
  char buf[160];
  std::snprintf(buf, sizeof buf, "] rep %d/%d  t %.1f/%g s  %.3g M UAV-steps/s  elapsed ",
                std::min(p.replications_done + 1, p.replications_total), p.replications_total,
                p.time, p.horizon, rate / 1e6);
  return label + " [" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '.') + buf + duration(elapsed) +
         "  ETA " + duration(eta);
}

void Progress::simulation(const SimProgress& p) {
  const double t = elapsed();
  const bool last = p.replications_done >= p.replications_total;
  if (enabled_) {
    draw(simulation_line(label_, p, t), last);
  } else if (log_lines_ && !last && t - last_log_ >= kLogInterval) {
    last_log_ = t;
    std::cerr << simulation_line(label_, p, t) << '\n' << std::flush;
  }
}

void Progress::text(const std::string& status) {
  if (!enabled_) return;
  draw(label_ + ": " + status + "  [elapsed " + duration(elapsed()) + "]", false);
}

void Progress::bar(long done, long total) {
  if (!enabled_) return;
  draw(bar_line(label_, done, total, elapsed()), done >= total);
}

void Progress::draw(const std::string& line, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && std::chrono::duration<double>(now - last_draw_).count() < kRedrawInterval)
    return;
  last_draw_ = now;
  drawn_ = true;
  std::cerr << "\r\033[K" << line << std::flush;  // carriage return, clear to end of line
}

void Progress::finish() {
  if (!enabled_ || !drawn_) return;
  std::cerr << "\r\033[K" << std::flush;
  drawn_ = false;
}

}  // namespace mfswarm::cli
