#include "common/utility/errors.h"

#include <cctype>
#include <new>

namespace swarmanoid {

Error::~Error() = default;
InputError::~InputError() = default;
LogicError::~LogicError() = default;

void RethrowWithContext(const std::string& context) {
  try {
    throw;
  } catch (const InputError& e) {
    throw InputError(context + ": " + e.what());
  } catch (const LogicError& e) {
    throw LogicError(context + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw InputError(context + ": out of memory (std::bad_alloc)");
  } catch (const std::exception& e) {
    // A foreign exception (std::out_of_range from a controller, say) is the user's code.
    throw InputError(context + ": " + e.what());
  } catch (...) {
    throw InputError(context + ": unknown exception");
  }
}

std::string CutQuotedValues(const std::string& message, std::size_t max_run) {
  const auto word = [&](std::size_t k) {
    return k < message.size() && (std::isalnum(static_cast<unsigned char>(message[k])) != 0);
  };
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    const char open = message[i];
    // An apostrophe inside a word ("robot's") opens nothing; one after a space or a bracket does.
    const bool opens = open == '"' || open == '<' || (open == '\'' && (i == 0 || !word(i - 1)));
    if (!opens) {
      out += message[i++];
      continue;
    }
    const char close = open == '<' ? '>' : open;
    std::size_t end = message.find(close, i + 1);
    if (open == '\'')
      while (end != std::string::npos && word(end + 1)) end = message.find(close, end + 1);
    const std::size_t stop = end == std::string::npos ? message.size() : end;
    const std::size_t length = stop - (i + 1);
    // The slack keeps a cut run (max_run and "... (N characters)") from being cut again.
    if (length <= max_run + 40) {
      // Short: copied whole, its closing mark included (which must not open a run of its own).
      const std::size_t copy_end = end == std::string::npos ? message.size() : end + 1;
      out.append(message, i, copy_end - i);
      i = copy_end;
      continue;
    }
    out += open;
    out.append(message, i + 1, max_run);
    out += "... (" + std::to_string(length) + " characters)";
    if (end == std::string::npos) break;
    out += close;
    i = end + 1;
  }
  return out;
}

}  // namespace swarmanoid
