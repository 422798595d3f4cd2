#pragma once
// A session: what the ARGoS3 layer keeps for one swarmanoid Simulation run with ARGoS3 loop
// functions or embedded through CSimulator: the space as ARGoS3 code sees it (CSpace, a
// wrapper per entity), the loop functions, and the ARGoS3 floor.
#include <argos3/core/control_interface/ci_controller.h>
#include <argos3/core/simulator/loop_functions.h>
#include <argos3/core/simulator/space/space.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "compat/argos3/device_bridges.h"

namespace swarmanoid::sim {
class Entity;
class Simulation;
}  // namespace swarmanoid::sim

namespace argos::compat {

class ControllerAdapter;

class CSession {
 public:
  // The session of `simulation`, made (with a wrapper for each of its entities) on first use.
  static CSession& Of(swarmanoid::sim::Simulation& simulation);
  // The session of `simulation` if it has one (nullptr: none), without making one.
  static CSession* Find(const swarmanoid::sim::Simulation* simulation);
  // Ends it (the simulation is going away, or gone).
  static void End(const swarmanoid::sim::Simulation* simulation);
  // The session whose simulation owns `entity` (nullptr: none).
  static CSession* OfEntity(const swarmanoid::sim::Entity& entity);

  explicit CSession(swarmanoid::sim::Simulation& simulation);
  ~CSession();

  swarmanoid::sim::Simulation& Simulation() const { return simulation_; }
  CSpace& Space() { return space_; }
  CLoopFunctions* LoopFunctions() const { return loop_functions_; }
  void SetLoopFunctions(CLoopFunctions* loop_functions) { loop_functions_ = loop_functions; }
  // The wrapper of a swarmanoid entity (nullptr when it has none: an unknown type).
  CEntity* WrapperOf(const swarmanoid::sim::Entity& entity) const;

  // Moves a body if it fits there (CEmbodiedEntity::MoveTo, CLoopFunctions::MoveEntity).
  bool MoveTo(swarmanoid::sim::Entity& entity, const CVector3& position, const CQuaternion& orientation,
              bool check_only, bool ignore_collisions);
  // Builds an entity that ARGoS3 code made with new and hands to AddEntity; the session owns it.
  void AddEntity(CEntity& entity);
  void RemoveEntity(CEntity& entity);
  // After CSimulator::Reset (the loop functions kept, their Reset called instead of Init): the
  // entities AddEntity added, built again where they were added.
  void AddEntitiesAgain();

  // The ARGoS3 controller of a robot's swarmanoid controller (nullptr when it is not one).
  static ControllerAdapter* AdapterOf(const swarmanoid::sim::Entity& robot);

  // ARGoS3's CSimulator::Reset resets the objects it made (controllers' and loop functions'
  // Reset), it does not make them again: programs keep pointers to them across resets (the
  // examples' MPGA keeps its loop functions and, through them, a controller). While the
  // embedding resets its simulation (which makes its swarmanoid objects again), the adapters
  // going away leave their ARGoS3 objects here and the new adapters take them back.
  struct SKeptController {
    std::unique_ptr<argos::CCI_Controller> Controller;
    std::vector<std::unique_ptr<SensorBridge>> Sensors;
    std::vector<std::unique_ptr<ActuatorBridge>> Actuators;
    TConfigurationNode Params;
  };
  void BeginKeeping() { keeping_ = true; }
  // Ends it; what no adapter took back is destroyed.
  void EndKeeping();
  bool Keeping() const { return keeping_; }
  void KeepController(const std::string& robot_id, SKeptController kept) { kept_controllers_[robot_id] = std::move(kept); }
  // false when nothing was kept for that robot.
  bool TakeController(const std::string& robot_id, SKeptController& kept);
  void KeepLoopFunctions(std::unique_ptr<CLoopFunctions> loop_functions) { kept_loop_functions_ = std::move(loop_functions); }
  std::unique_ptr<CLoopFunctions> TakeLoopFunctions() { return std::move(kept_loop_functions_); }

 private:
  void Wrap(swarmanoid::sim::Entity& entity);
  void Index(CEntity& wrapper, const std::string& type);
  // Builds the swarmanoid entity of an entity AddEntity took, from its element, and links them.
  void Build(CEntity& wrapper, const swarmanoid::ConfigDocument& element);

  swarmanoid::sim::Simulation& simulation_;
  CSpace space_;
  CLoopFunctions* loop_functions_ = nullptr;
  std::vector<std::unique_ptr<CEntity>> wrappers_;
  std::map<const swarmanoid::sim::Entity*, CEntity*> by_entity_;
  bool keeping_ = false;
  // What AddEntity added (in order), with the element it was built from.
  struct SAdded {
    CEntity* Wrapper;
    std::unique_ptr<swarmanoid::ConfigDocument> Element;
  };
  std::vector<SAdded> added_;
  std::vector<std::unique_ptr<CEntity>> failed_;  // made with new, refused: owned all the same
  std::map<std::string, SKeptController> kept_controllers_;
  std::unique_ptr<CLoopFunctions> kept_loop_functions_;
};

}  // namespace argos::compat
