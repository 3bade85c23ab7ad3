#pragma once
// A memory estimate as a sum of named terms (each big array group of a solve or a run), and its
// one-line description. mfg/memory.hpp and sim/memory.hpp fill it; the CLI compares its total
// with the memory the process may use (core/memory_limit.hpp) before any work.
#include <string>
#include <vector>

namespace mfswarm {

struct MemoryTerm {
  std::string name;    // what it is, e.g. "fields" (v and m at every time level)
  double bytes = 0.0;  // its resident size at the peak [bytes]
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;  // the parts of the peak, in the order they are described

  void add(const std::string& name, double bytes);  // adds to the term of that name
  double total() const;
  double bytes(const std::string& name) const;  // 0 for a term not present
};

// "976 MB", "23.1 GB", "512 kB": decimal units, three significant digits.
std::string format_bytes(double bytes);

// "976 MB (fields 700 MB, mixing 200 MB, ...)": the total and every non-zero term.
std::string describe(const MemoryEstimate& e);

// What a failed allocation (std::bad_alloc) tells the user: the keys that set the memory needed.
std::string out_of_memory_message();

}  // namespace mfswarm
