#pragma once
// A budget of bytes shared by every user in the process: what all Lua scripts together may
// allocate, besides each one's own limit (40 robots with 60 MB scripts are 2.4 GB otherwise).
// It lives in the common library so that every plugin linking a Lua host draws on one budget.
#include <cstddef>

namespace swarmanoid {

class ProcessBudget {
 public:
  // Takes `bytes`; false, taking nothing, when they do not fit under the limit.
  static bool Take(std::size_t bytes);
  static void Give(std::size_t bytes);
  static std::size_t InUse();
  // The limit, bytes: SWARMANOID_LUA_MEMORY_MB (megabytes) when set, else kDefaultLimit.
  static std::size_t Limit();

  static constexpr std::size_t kDefaultLimit = std::size_t{1} << 30;  // 1 GiB
};

}  // namespace swarmanoid
