// Core: the memory estimate's sum and formatting, and the readers of the memory limits, fed
// fixture texts of /proc/meminfo, /proc/self/cgroup, cgroup limit files and /proc/self/status.
#include <gtest/gtest.h>

#include "mfswarm/core/memory.hpp"
#include "mfswarm/core/memory_limit.hpp"

namespace mfswarm {
namespace {

TEST(MemoryEstimate, SumsTermsByNameAndDescribesThem) {
  MemoryEstimate e;
  e.add("fields", 700e6);
  e.add("table", 200e6);
  e.add("fields", 76e6);
  e.add("tiny", 1e3);  // below the line's resolution: left out of the parts
  EXPECT_DOUBLE_EQ(e.total(), 976.001e6);
  EXPECT_DOUBLE_EQ(e.bytes("fields"), 776e6);
  EXPECT_DOUBLE_EQ(e.bytes("none"), 0.0);
  EXPECT_EQ(describe(e), "976 MB (fields 776 MB, table 200 MB)");
}

TEST(MemoryEstimate, FormatsDecimalUnitsWithThreeDigits) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(23.14e9), "23.1 GB");
  EXPECT_EQ(format_bytes(1.5e6), "1.5 MB");
  EXPECT_EQ(format_bytes(999.9e6), "1 GB");
  EXPECT_EQ(format_bytes(3.17e12), "3.17 TB");
}

TEST(MemoryLimit, ReadsMemAvailableInKibibytes) {
  const std::string meminfo =
      "MemTotal:       24609916 kB\n"
      "MemFree:         1234567 kB\n"
      "MemAvailable:   22767336 kB\n"
      "Buffers:          102400 kB\n";
  ASSERT_TRUE(parse_meminfo_available(meminfo));
  EXPECT_DOUBLE_EQ(*parse_meminfo_available(meminfo), 22767336.0 * 1024);
  EXPECT_FALSE(parse_meminfo_available("MemTotal: 100 kB\n"));  // kernels before 3.14
  EXPECT_FALSE(parse_meminfo_available(""));
}

TEST(MemoryLimit, FindsTheMemoryCgroupOfV1V2AndHybridLayouts) {
  const CgroupPaths v2 = parse_proc_cgroup("0::/user.slice/user-1000.slice/session-2.scope\n");
  EXPECT_EQ(v2.v2, "/user.slice/user-1000.slice/session-2.scope");
  EXPECT_EQ(v2.v1, "");
  const CgroupPaths v1 = parse_proc_cgroup(
      "9:name=systemd:/\n"
      "4:memory:/process_api/88a1\n"
      "3:cpu,cpuacct:/\n"
      "0::/\n");
  EXPECT_EQ(v1.v1, "/process_api/88a1");
  EXPECT_EQ(v1.v2, "/");
  EXPECT_EQ(parse_proc_cgroup("5:cpuacct,memory:/docker/abc\n").v1, "/docker/abc");
  EXPECT_EQ(parse_proc_cgroup("garbage\n").v1, "");
}

TEST(MemoryLimit, ParsesCgroupLimitsAndTheirUnlimitedValues) {
  ASSERT_TRUE(parse_cgroup_limit("2147483648\n"));
  EXPECT_DOUBLE_EQ(*parse_cgroup_limit("2147483648\n"), 2147483648.0);
  EXPECT_FALSE(parse_cgroup_limit("max\n"));                  // v2 without a limit
  EXPECT_FALSE(parse_cgroup_limit("9223372036854771712\n"));  // v1 without a limit
  EXPECT_FALSE(parse_cgroup_limit(""));                       // a file that is not there
  EXPECT_FALSE(parse_cgroup_limit("abc"));
}

TEST(MemoryLimit, ListsACgroupAndEveryCgroupAboveIt) {
  EXPECT_EQ(cgroup_ancestors("/a/b/c"), (std::vector<std::string>{"/a/b/c", "/a/b", "/a", "/"}));
  EXPECT_EQ(cgroup_ancestors("/a/"), (std::vector<std::string>{"/a", "/"}));
  EXPECT_EQ(cgroup_ancestors("/"), (std::vector<std::string>{"/"}));
}

TEST(MemoryLimit, ReadsTheProcessSizeAndAddsAMarginPerThread) {
  const ProcessSize p = parse_proc_status(
      "Name:\tmfswarm\nVmPeak:\t  300000 kB\nVmSize:\t  250000 kB\nVmRSS:\t   10000 kB\n");
  EXPECT_DOUBLE_EQ(p.virtual_bytes, 250000.0 * 1024);
  EXPECT_DOUBLE_EQ(p.resident_bytes, 10000.0 * 1024);
  // The mappings beyond the resident pages, then a stack and an arena per thread.
  const double one = address_space_margin(p, 1), three = address_space_margin(p, 3);
  EXPECT_GT(one, 240000.0 * 1024);
  EXPECT_NEAR(three - one, 2.0 * (one - 240000.0 * 1024), 1.0);
}

TEST(MemoryLimit, TheLimitNowIsPositive) {
  const MemoryLimit m = memory_limit(2);
  EXPECT_GT(m.bytes, 0.0);
  EXPECT_FALSE(m.source.empty());
}

}  // namespace
}  // namespace mfswarm
