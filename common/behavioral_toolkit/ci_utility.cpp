#include "common/behavioral_toolkit/ci_utility.h"

namespace swarmanoid {
namespace {

template <typename T>
const T& Argument(const CCI_Utility::Values& arguments, std::size_t i, const char* type) {
  if (i >= arguments.size())
    throw LogicError("utility: argument " + std::to_string(i + 1) + " missing (the host fills in defaults)");
  const T* value = std::get_if<T>(&arguments[i]);
  if (!value) throw LogicError("utility: argument " + std::to_string(i + 1) + " is not a " + type);
  return *value;
}

}  // namespace

CCI_Utility::~CCI_Utility() = default;

CCI_Utility::Values CCI_Utility::CallMethod(const std::string& method, const Values& arguments) {
  (void)arguments;
  throw LogicError("utility: no method '" + method + "'");
}

double CCI_Utility::Number(const Values& arguments, std::size_t i) { return Argument<double>(arguments, i, "number"); }
std::int64_t CCI_Utility::Integer(const Values& arguments, std::size_t i) {
  return Argument<std::int64_t>(arguments, i, "integer");
}
bool CCI_Utility::Boolean(const Values& arguments, std::size_t i) { return Argument<bool>(arguments, i, "boolean"); }
const std::string& CCI_Utility::Text(const Values& arguments, std::size_t i) {
  return Argument<std::string>(arguments, i, "string");
}

}  // namespace swarmanoid
