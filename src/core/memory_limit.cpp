#include "mfswarm/core/memory_limit.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mfswarm {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// The value in kB of the line "<key>:   123 kB" of a /proc file [bytes]; none when missing.
std::optional<double> kib_field(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, key.size() + 1, key + ":") != 0) continue;
    char* end = nullptr;
    const double kib = std::strtod(line.c_str() + key.size() + 1, &end);
    if (end == line.c_str() + key.size() + 1) return std::nullopt;
    return kib * 1024.0;
  }
  return std::nullopt;
}

// Where the cgroup hierarchies are mounted: v2 at /sys/fs/cgroup (or /sys/fs/cgroup/unified in
// the hybrid layout), v1's memory controller at /sys/fs/cgroup/memory.
constexpr const char* kV2Roots[] = {"/sys/fs/cgroup", "/sys/fs/cgroup/unified"};
constexpr const char* kV1Root = "/sys/fs/cgroup/memory";

// The smallest limit of `file` in `root` + every ancestor of `path`. A container often sees its
// own cgroup as the mount's root, so the root's file is read too.
std::optional<double> smallest_cgroup_limit(const std::string& root, const std::string& path,
                                            const std::string& file) {
  std::optional<double> best;
  for (const std::string& dir : cgroup_ancestors(path.empty() ? "/" : path)) {
    const std::optional<double> v =
        parse_cgroup_limit(read_text(root + (dir == "/" ? "" : dir) + "/" + file));
    if (v && (!best || *v < *best)) best = v;
  }
  return best;
}

}  // namespace

std::optional<double> parse_meminfo_available(const std::string& meminfo) {
  return kib_field(meminfo, "MemAvailable");
}

CgroupPaths parse_proc_cgroup(const std::string& text) {
  CgroupPaths p;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find(':');
    const size_t b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string id = line.substr(0, a), controllers = line.substr(a + 1, b - a - 1);
    const std::string path = line.substr(b + 1);
    if (id == "0" && controllers.empty()) {
      p.v2 = path;
      continue;
    }
    std::istringstream list(controllers);
    for (std::string c; std::getline(list, c, ',');)
      if (c == "memory") p.v1 = path;
  }
  return p;
}

std::optional<double> parse_cgroup_limit(const std::string& text) {
  const size_t b = text.find_first_not_of(" \t\n");
  if (b == std::string::npos || text.compare(b, 3, "max") == 0) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str() + b, &end);
  if (end == text.c_str() + b || v < 0.0 || v >= 4.6e18) return std::nullopt;  // 2^62
  return v;
}

std::vector<std::string> cgroup_ancestors(const std::string& path) {
  std::vector<std::string> out;
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  while (!p.empty() && p != "/") {
    out.push_back(p);
    const size_t slash = p.find_last_of('/');
    p = slash == 0 || slash == std::string::npos ? "/" : p.substr(0, slash);
  }
  out.push_back("/");
  return out;
}

ProcessSize parse_proc_status(const std::string& status) {
  return {kib_field(status, "VmSize").value_or(0.0), kib_field(status, "VmRSS").value_or(0.0)};
}

ProcessSize process_size() { return parse_proc_status(read_text("/proc/self/status")); }

double address_space_margin(const ProcessSize& now, int threads) {
  constexpr double kArena = 64.0 * 1024 * 1024;  // glibc's HEAP_MAX_SIZE on 64-bit systems
  double stack = 8.0 * 1024 * 1024;
  rlimit rl{};
  if (getrlimit(RLIMIT_STACK, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    stack = static_cast<double>(rl.rlim_cur);
  return std::max(0.0, now.virtual_bytes - now.resident_bytes) +
         std::max(1, threads) * (stack + kArena);
}

MemoryLimit memory_limit(int threads, int sharers) {
  const double share = std::max(1, sharers);
  const std::string each = sharers > 1 ? " / " + std::to_string(sharers) + " ranks" : "";
  MemoryLimit m;
  m.bytes = parse_meminfo_available(read_text("/proc/meminfo")).value_or(1e300) / share;
  m.source = "available" + each;
  const CgroupPaths cg = parse_proc_cgroup(read_text("/proc/self/cgroup"));
  std::optional<double> cgroup = smallest_cgroup_limit(kV1Root, cg.v1, "memory.limit_in_bytes");
  for (const char* root : kV2Roots) {
    const std::optional<double> v2 = smallest_cgroup_limit(root, cg.v2, "memory.max");
    if (v2 && (!cgroup || *v2 < *cgroup)) cgroup = v2;
  }
  if (cgroup && *cgroup / share < m.bytes) {
    m.bytes = *cgroup / share;
    m.source = "cgroup" + each;
  }
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    m.address_space = static_cast<double>(rl.rlim_cur);
    const double usable = m.address_space - address_space_margin(process_size(), threads);
    if (usable < m.bytes) {
      m.bytes = std::max(0.0, usable);
      m.source = "ulimit -v";
    }
  }
  return m;
}

}  // namespace mfswarm
