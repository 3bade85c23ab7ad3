#pragma once
// A progress line on stderr, redrawn in place: free text (the solver's iteration and residuals)
// or a bar (finished / total) with elapsed time and ETA. It draws nothing unless enabled (the
// caller passes cli::show_progress()). Redraws are limited to about 10 per second.
#include <chrono>
#include <string>

namespace mfswarm::cli {

class Progress {
 public:
  Progress(bool enabled, std::string label);
  ~Progress();  // ends the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // "label: <status>  [elapsed 0:12]".
  void text(const std::string& status);
  // "label [#######.......]  7/20  elapsed 0:12  ETA 0:17".
  void bar(long done, long total);
  // Clears the line so that the next message starts on a clean line.
  void finish();

  double elapsed() const;  // [s] since construction

  // "0:07", "12:05", "1:02:03"; "--:--" for a negative or non-finite time.
  static std::string duration(double seconds);
  // The bar line for `done` of `total` after `elapsed` seconds, `width` characters of bar.
  static std::string bar_line(const std::string& label, long done, long total, double elapsed,
                              int width = 30);

 private:
  void draw(const std::string& line, bool force);

  bool enabled_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  bool drawn_ = false;
};

}  // namespace mfswarm::cli
