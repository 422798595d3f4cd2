#pragma once
// CARGoSException and the THROW_ARGOSEXCEPTION macros (stream syntax:
// THROW_ARGOSEXCEPTION("bad value " << x)). A nested exception's message follows its
// context after ": ", the way swarmanoid's errors read ("loop functions: line 4: ...").
#include <exception>
#include <sstream>
#include <string>

namespace argos {

class CARGoSException : public std::exception {
 public:
  explicit CARGoSException(const std::string& str_what, const std::exception* pc_nested = nullptr)
      : m_strWhat(str_what) {
    if (pc_nested != nullptr) m_strWhat += std::string(": ") + pc_nested->what();
  }
  const char* what() const noexcept override { return m_strWhat.c_str(); }

 private:
  std::string m_strWhat;
};

}  // namespace argos

#define THROW_ARGOSEXCEPTION(message)                  \
  {                                                    \
    std::ostringstream argos_exception_stream_;        \
    argos_exception_stream_ << message;                \
    throw ::argos::CARGoSException(argos_exception_stream_.str()); \
  }

#define THROW_ARGOSEXCEPTION_NESTED(message, nested)   \
  {                                                    \
    std::ostringstream argos_exception_stream_;        \
    argos_exception_stream_ << message;                \
    throw ::argos::CARGoSException(argos_exception_stream_.str(), &(nested)); \
  }

#define ARGOS_ASSERT(condition, message)                                   \
  {                                                                        \
    if (!(condition)) THROW_ARGOSEXCEPTION("assertion failed: " << message); \
  }
