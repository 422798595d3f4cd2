#include "simulator/memory_budget.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace swarmanoid::sim {
namespace {

// Measured 2026-12-17 (peak resident memory at N = 10^4 and 10^5 in a 400 m arena, the difference
// per entity): `swarmanoid run experiments/diffusion.xml --ticks 1 --set
// arena/distribute/entity/@quantity=N ...` gave 4.9 KB per foot-bot with its three devices, and
// N movable cylinders 0.93 KB each; rounded up.
constexpr std::uint64_t kEntityBytes = 1024;  // a passive entity (box, cylinder)
constexpr std::uint64_t kRobotBytes = 3072;   // a robot with its controller
constexpr std::uint64_t kDeviceBytes = 640;   // each of its sensors and actuators

// The address space already used (VmSize) and the data segment (VmData), from /proc/self/status.
void ProcessSizes(std::uint64_t& vm_size, std::uint64_t& vm_data) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kib = 0;
    fields >> key >> kib;
    if (key == "VmSize:") vm_size = kib * 1024;
    if (key == "VmData:") vm_data = kib * 1024;
  }
}

}  // namespace

std::uint64_t EstimateEntityBytes(bool robot, std::size_t devices) {
  return robot ? kRobotBytes + kDeviceBytes * devices : kEntityBytes;
}

std::uint64_t AvailableMemoryBytes() {
  std::uint64_t available = std::numeric_limits<std::uint64_t>::max();
  {
    std::ifstream in("/proc/meminfo");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string key;
      std::uint64_t kib = 0;
      fields >> key >> kib;
      if (key == "MemAvailable:") available = kib * 1024;
    }
  }
  std::uint64_t vm_size = 0, vm_data = 0;
  ProcessSizes(vm_size, vm_data);
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    available = std::min<std::uint64_t>(available, limit.rlim_cur > vm_size ? limit.rlim_cur - vm_size : 0);
  if (getrlimit(RLIMIT_DATA, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    available = std::min<std::uint64_t>(available, limit.rlim_cur > vm_data ? limit.rlim_cur - vm_data : 0);
  return available;
}

std::string FormatBytes(std::uint64_t bytes) {
  const char* units[] = {"bytes", "KB", "MB", "GB", "TB", "PB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024 && u < 5) {
    v /= 1024;
    ++u;
  }
  char buffer[32];
  if (u == 0) std::snprintf(buffer, sizeof buffer, "%llu bytes", static_cast<unsigned long long>(bytes));
  else std::snprintf(buffer, sizeof buffer, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buffer;
}

}  // namespace swarmanoid::sim
