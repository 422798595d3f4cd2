#pragma once
// The ARGoS3 translation pass: an ARGoS3 experiment file (root <argos-configuration>) is
// rewritten in place, before the normal loader reads it, into what swarmanoid's loader takes.
// What swarmanoid has keeps its meaning; what only concerns ARGoS3's GUI or internals is
// dropped with a one-line notice; <dynamics2d> becomes kinematics2d (or ode, when the file asks
// for pushed objects or gripping); library paths resolve against the working folder, as in
// ARGoS3; anything truly unsupported is a ConfigError naming the file, the line and what to
// use instead. The full catalogue is in docs/argos3.md.
//
// Elements the pass inserts report the line of the element they belong to (ConfigNode::Line).
#include <string>
#include <vector>

#include "common/configuration/config_node.h"

namespace swarmanoid::sim {

struct Argos3Translation {
  bool translated = false;  // the document was an ARGoS3 one
  // One line each: "file:line: <element> attribute 'a': what happens to it".
  std::vector<std::string> notices;
  // ARGoS3's length="0": run until the loop functions stop it (or --ticks, or an interrupt).
  bool unbounded_length = false;
};

// Whether the document is an ARGoS3 experiment file (<argos-configuration>).
bool IsArgos3Document(const ConfigDocument& document);

// Translates an ARGoS3 document in place (a no-op for any other); `working_dir` is the folder
// ARGoS3 would resolve relative library and file paths against (the current one).
Argos3Translation TranslateArgos3(ConfigDocument& document, const std::string& working_dir);

// TranslateArgos3 with the current folder, logging each notice (info level) when `notify`.
Argos3Translation TranslateArgos3AndNotify(ConfigDocument& document, bool notify = true);

}  // namespace swarmanoid::sim
