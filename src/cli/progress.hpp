#pragma once
// A progress line on stderr, redrawn in place: free text (the solver's iteration and residuals)
// or a bar (finished / total) with elapsed time and ETA. It draws nothing unless enabled (the
// caller passes cli::show_progress()). Redraws are limited to about 10 per second.
// A simulation's progress (simulation()) is also shown without a terminal (log_lines = true): a
// plain line at most every kLogInterval, for logs of batch jobs.
#include <chrono>
#include <string>

#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::cli {

class Progress {
 public:
  Progress(bool enabled, std::string label, bool log_lines = false);
  ~Progress();  // ends the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // "label: <status>  [elapsed 0:12]".
  void text(const std::string& status);
  // "label [#######.......]  7/20  elapsed 0:12  ETA 0:17".
  void bar(long done, long total);
  // "simulate [####....] rep 1/1  t 12.3/40 s  21 M UAV-steps/s  elapsed 0:09  ETA 0:21";
  // without a terminal the same text as a line of its own, at most every kLogInterval.
  void simulation(const SimProgress& p);
  // Clears the line so that the next message starts on a clean line.
  void finish();

  double elapsed() const;  // [s] since construction

  // "0:07", "12:05", "1:02:03"; "--:--" for a negative or non-finite time.
  static std::string duration(double seconds);
  // The bar line for `done` of `total` after `elapsed` seconds, `width` characters of bar.
  static std::string bar_line(const std::string& label, long done, long total, double elapsed,
                              int width = 30);
  // The text of simulation() after `elapsed` seconds.
  static std::string simulation_line(const std::string& label, const SimProgress& p, double elapsed,
                                     int width = 20);
  static constexpr double kLogInterval = 10.0;  // [s]

 private:
  void draw(const std::string& line, bool force);

  bool enabled_;
  bool log_lines_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  double last_log_ = 0.0;  // elapsed time of the last log line [s]
  bool drawn_ = false;
};

}  // namespace mfswarm::cli
