#pragma once
// Logging with levels and a per-thread prefix (the robot being stepped), safe from any thread.
// Messages go to a sink (stderr by default); tests install a sink to assert on warnings.
#include <functional>
#include <mutex>
#include <sstream>
#include <string>

namespace swarmanoid {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3, kSilent = 4 };

class Log {
 public:
  using Sink = std::function<void(LogLevel, const std::string& line)>;

  static void SetLevel(LogLevel level);
  static LogLevel Level();
  // Replaces the sink; an empty function restores stderr.
  static void SetSink(Sink sink);
  // The prefix of every message logged from this thread, e.g. "fb3".
  static void SetThreadPrefix(std::string prefix);
  static const std::string& ThreadPrefix();

  static void Write(LogLevel level, const std::string& message);
};

// Log::Write with stream syntax: LogInfo() << "x=" << x;  formats only if the level is on.
class LogLine {
 public:
  explicit LogLine(LogLevel level) : level_(level), on_(level >= Log::Level()) {}
  ~LogLine() {
    if (on_) Log::Write(level_, stream_.str());
  }
  template <typename T>
  LogLine& operator<<(const T& value) {
    if (on_) stream_ << value;
    return *this;
  }

 private:
  LogLevel level_;
  bool on_;
  std::ostringstream stream_;
};

inline LogLine LogDebug() { return LogLine(LogLevel::kDebug); }
inline LogLine LogInfo() { return LogLine(LogLevel::kInfo); }
inline LogLine LogWarning() { return LogLine(LogLevel::kWarning); }
inline LogLine LogError() { return LogLine(LogLevel::kError); }

}  // namespace swarmanoid
