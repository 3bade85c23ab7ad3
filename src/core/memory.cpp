#include "mfswarm/core/memory.hpp"

#include <cmath>
#include <cstdio>

namespace mfswarm {

void MemoryEstimate::add(const std::string& name, double b) {
  for (MemoryTerm& t : terms)
    if (t.name == name) {
      t.bytes += b;
      return;
    }
  terms.push_back({name, b});
}

double MemoryEstimate::total() const {
  double sum = 0.0;
  for (const MemoryTerm& t : terms) sum += t.bytes;
  return sum;
}

double MemoryEstimate::bytes(const std::string& name) const {
  for (const MemoryTerm& t : terms)
    if (t.name == name) return t.bytes;
  return 0.0;
}

std::string format_bytes(double b) {
  static const char* const kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (std::abs(b) >= 999.5 && u < 5) {
    b /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, b >= 99.95 || u == 0 ? "%.0f %s" : "%.3g %s", b, kUnits[u]);
  return buf;
}

std::string describe(const MemoryEstimate& e) {
  std::string parts;
  for (const MemoryTerm& t : e.terms) {
    if (t.bytes < 0.5e6) continue;  // below the line's resolution
    parts += (parts.empty() ? "" : ", ") + t.name + " " + format_bytes(t.bytes);
  }
  return format_bytes(e.total()) + (parts.empty() ? "" : " (" + parts + ")");
}

std::string out_of_memory_message() {
  return "out of memory: an allocation failed. The solver's fields grow with the cells (geometry, "
         "mfg.dx) times the time levels (time.horizon / mfg.dt); a coarser mfg.dx, a shorter "
         "time.horizon or a larger mfg.table_every needs less memory";
}

}  // namespace mfswarm
