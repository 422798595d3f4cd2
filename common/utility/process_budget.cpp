#include "common/utility/process_budget.h"

#include <atomic>
#include <charconv>
#include <cstdlib>
#include <cstring>

namespace swarmanoid {
namespace {

std::atomic<std::size_t> g_in_use{0};

std::size_t ReadLimit() {
  const char* text = std::getenv("SWARMANOID_LUA_MEMORY_MB");
  if (!text || !*text) return ProcessBudget::kDefaultLimit;
  std::size_t mb = 0;
  auto [end, ec] = std::from_chars(text, text + std::strlen(text), mb);
  if (ec != std::errc() || *end != '\0' || mb == 0 || mb > (std::size_t{1} << 30)) return ProcessBudget::kDefaultLimit;
  return mb << 20;
}

}  // namespace

std::size_t ProcessBudget::Limit() {
  static const std::size_t limit = ReadLimit();
  return limit;
}

bool ProcessBudget::Take(std::size_t bytes) {
  const std::size_t limit = Limit();
  std::size_t now = g_in_use.load(std::memory_order_relaxed);
  do {
    if (bytes > limit || now > limit - bytes) return false;
  } while (!g_in_use.compare_exchange_weak(now, now + bytes, std::memory_order_relaxed));
  return true;
}

void ProcessBudget::Give(std::size_t bytes) { g_in_use.fetch_sub(bytes, std::memory_order_relaxed); }

std::size_t ProcessBudget::InUse() { return g_in_use.load(std::memory_order_relaxed); }

}  // namespace swarmanoid
