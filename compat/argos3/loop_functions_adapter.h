#pragma once
// The swarmanoid loop functions that host ARGoS3 loop functions (registered under the ARGoS3
// label by REGISTER_LOOP_FUNCTIONS): Init makes the simulation's session (the space as ARGoS3
// code sees it), makes the ARGoS3 object and calls its Init with the <loop_functions>
// element; the floor of source="loop_functions" asks its GetFloorColor; Destroy calls
// PostExperiment, then Destroy.
#include <argos3/core/simulator/loop_functions.h>

#include <memory>

#include "simulator/plugin_kinds.h"

namespace argos::compat {

class CSession;

class LoopFunctionsAdapter final : public swarmanoid::sim::LoopFunctions {
 public:
  explicit LoopFunctionsAdapter(const SRegistration& registration);
  ~LoopFunctionsAdapter() override;

  void Init(const swarmanoid::ConfigNode& xml, swarmanoid::sim::Simulation& simulation) override;
  void Reset() override;
  void PreStep() override;
  void PostStep() override;
  bool IsExperimentFinished() override;
  void Destroy() override;

  CLoopFunctions& Get() const { return *loop_functions_; }

 private:
  SRegistration registration_;
  std::unique_ptr<CLoopFunctions> loop_functions_;
  TConfigurationNode node_;
  swarmanoid::sim::Simulation* simulation_ = nullptr;
  CSession* session_ = nullptr;
  bool embedded_ = false;
};

}  // namespace argos::compat
