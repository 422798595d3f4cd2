#pragma once
// The base of the repository's foot-bot behaviors: a CCI_Behavior on CCI_FootBotState whose
// <params> attributes are named "<prefix>_<parameter>". The prefix defaults to the behavior's
// name; composites give their sub-behaviors a shared or a distinct prefix.
#include <string>
#include <string_view>
#include <utility>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/footbot/ci_footbot_state.h"

namespace swarmanoid::behaviors {

using FootBotBehavior = CCI_Behavior<CCI_FootBotState>;

class PrefixedBehavior : public FootBotBehavior {
 public:
  PrefixedBehavior(std::string name, std::string prefix)
      : FootBotBehavior(std::move(name)), prefix_(std::move(prefix)) {}
  const std::string& Prefix() const { return prefix_; }
  std::string ParameterPrefix() const override { return prefix_; }

 protected:
  // The attribute of parameter `name`: "<prefix>_<name>".
  std::string Key(std::string_view name) const { return prefix_ + "_" + std::string(name); }
  ParameterSpec Spec(std::string_view name, std::string type, std::string default_text,
                     std::string unit, std::string doc) const {
    return {Key(name), std::move(type), std::move(default_text), std::move(unit), std::move(doc)};
  }

 private:
  std::string prefix_;
};

}  // namespace swarmanoid::behaviors
