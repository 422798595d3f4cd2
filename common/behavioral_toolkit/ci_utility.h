#pragma once
// CCI_Utility: a helper of the behavior repository (SetWheelsSpeedFromVector, FilterVector...)
// that hosts offer by name, as they offer behaviors: the Lua toolkit's utility.<name>(...). A
// utility is a function of numbers, booleans and strings, or an object made from such
// arguments, with methods of its own:
//
//   SWARMANOID_REGISTER_UTILITY(WheelsFromVector, {.name = "wheels_from_vector",
//       .parameters = {{"x", "double", "", "cm/s", "..."}, ..., {"mode", "string", "no_reverse", ...}}})
//
//   function  Methods() empty: Call(arguments) returns the results;
//   object    Call(arguments) builds it (returns nothing); then CallMethod(name, arguments).
//
// Arguments come in the order of the record's parameters (a function) or of the method's
// (an object), each of its declared type, missing ones with their default filled in by the
// host: "double" (a finite number), "int" (an integer), "index" (a position in a list: from 0
// here, from 1 in Lua), "bool", "string". A bad value is an InputError saying what was expected.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "common/plugin/plugin.h"
#include "common/utility/errors.h"

namespace swarmanoid {

inline constexpr const char* kUtilityKind = "utility";

class CCI_Utility : public Plugin {
 public:
  using Value = std::variant<bool, std::int64_t, double, std::string>;
  using Values = std::vector<Value>;
  struct Method {
    std::string name;
    std::vector<ParameterSpec> arguments;
    std::string doc;  // one line, with the results and their units
  };

  ~CCI_Utility() override;

  virtual Values Call(const Values& arguments) = 0;
  // An object's methods (empty: the utility is a function).
  virtual std::vector<Method> Methods() const { return {}; }
  virtual Values CallMethod(const std::string& method, const Values& arguments);
  // What an object holds (bytes, its buffers included): hosts with a memory budget charge it.
  virtual std::size_t Footprint() const { return 0; }

  // Typed access to argument `i` (declared of that type: the host converted it).
  static double Number(const Values& arguments, std::size_t i);
  static std::int64_t Integer(const Values& arguments, std::size_t i);
  static bool Boolean(const Values& arguments, std::size_t i);
  static const std::string& Text(const Values& arguments, std::size_t i);
};

}  // namespace swarmanoid

// SWARMANOID_REGISTER_UTILITY(Class, {.name = "lua_name", .short_description = ..., .parameters = ...})
#define SWARMANOID_REGISTER_UTILITY(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("utility", ::swarmanoid::CCI_Utility, CLASS, __VA_ARGS__)
