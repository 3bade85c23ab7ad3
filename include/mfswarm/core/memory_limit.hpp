#pragma once
// How much memory this process may use: the smallest of the machine's available memory
// (/proc/meminfo MemAvailable), its cgroup's limit (v2 memory.max, v1 memory.limit_in_bytes, of
// the cgroup named in /proc/self/cgroup and every cgroup above it) and the address-space limit
// (RLIMIT_AS, `ulimit -v`). The parsers take the files' text, so tests feed them fixtures.
#include <optional>
#include <string>
#include <vector>

namespace mfswarm {

// MemAvailable of /proc/meminfo [bytes]; none when the line is missing.
std::optional<double> parse_meminfo_available(const std::string& meminfo);

// The memory cgroup of /proc/self/cgroup: the path of the v2 line ("0::/a/b") and of the v1 line
// whose controllers include `memory` ("4:memory:/a/b"); empty when absent.
struct CgroupPaths {
  std::string v2, v1;
};
CgroupPaths parse_proc_cgroup(const std::string& proc_self_cgroup);

// A cgroup limit file's value [bytes]: none for "max" (v2) or a value of 2^62 or more (v1's
// "unlimited" is 9223372036854771712), and for text that is not a number.
std::optional<double> parse_cgroup_limit(const std::string& text);

// A path and its ancestors, innermost first: "/a/b" -> "/a/b", "/a", "/".
std::vector<std::string> cgroup_ancestors(const std::string& path);

// Virtual size and resident size of this process now (/proc/self/status VmSize, VmRSS) [bytes].
struct ProcessSize {
  double virtual_bytes = 0.0, resident_bytes = 0.0;
};
ProcessSize parse_proc_status(const std::string& status);
ProcessSize process_size();

// What the process may use [bytes], which of the three sets it, and the raw address-space limit.
struct MemoryLimit {
  double bytes = 0.0;          // the smallest, in resident bytes
  std::string source;          // "available", "cgroup" or "ulimit -v"
  double address_space = 0.0;  // RLIMIT_AS [bytes]; 0 when unlimited
};

// Address space a process needs beyond its resident arrays [bytes]: the mappings it has now
// (libraries, not-yet-touched reservations: VmSize - VmRSS) plus, per thread it will start, a
// stack (RLIMIT_STACK, 8 MiB) and a glibc malloc arena (a 64 MiB reservation).
double address_space_margin(const ProcessSize& now, int threads);

// The three limits read from /proc and /sys now; an address-space limit is turned into resident
// bytes by subtracting address_space_margin(process_size(), threads). The machine's and the
// cgroup's memory are shared by `sharers` processes alike (the MPI ranks on this machine).
MemoryLimit memory_limit(int threads, int sharers = 1);

}  // namespace mfswarm
