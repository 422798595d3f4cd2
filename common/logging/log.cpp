#include "common/logging/log.h"

#include "common/logging/log_step_prefix.h"

#include <atomic>
#include <iostream>

namespace swarmanoid {
namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_mutex;
Log::Sink g_sink;
thread_local std::string t_prefix;
thread_local const std::string* t_step_prefix = nullptr;  // log_step_prefix.h

const std::string& Prefix() { return t_step_prefix ? *t_step_prefix : t_prefix; }

const char* LevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kError: return "error";
    case LogLevel::kSilent: break;
  }
  return "";
}

}  // namespace

void Log::SetLevel(LogLevel level) { g_level = level; }
LogLevel Log::Level() { return g_level; }

void Log::SetSink(Sink sink) {
  std::lock_guard lock(g_mutex);
  g_sink = std::move(sink);
}

void Log::SetThreadPrefix(std::string prefix) { t_prefix = std::move(prefix); }
const std::string& Log::ThreadPrefix() { return Prefix(); }

const std::string* log_detail::SwapStepPrefix(const std::string* prefix) {
  const std::string* previous = t_step_prefix;
  t_step_prefix = prefix;
  return previous;
}

void Log::Write(LogLevel level, const std::string& message) {
  if (level < g_level) return;
  std::string line = LevelName(level);
  line += ": ";
  if (const std::string& prefix = Prefix(); !prefix.empty()) line += "[" + prefix + "] ";
  line += message;
  std::lock_guard lock(g_mutex);
  if (g_sink)
    g_sink(level, line);
  else
    std::cerr << line << '\n';
}

}  // namespace swarmanoid
