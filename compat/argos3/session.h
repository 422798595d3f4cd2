#pragma once
// A session: what the ARGoS3 layer keeps for one swarmanoid Simulation run with ARGoS3 loop
// functions or embedded through CSimulator: the space as ARGoS3 code sees it (CSpace, a
// wrapper per entity), the loop functions, and the ARGoS3 floor.
#include <argos3/core/simulator/loop_functions.h>
#include <argos3/core/simulator/space/space.h>

#include <map>
#include <memory>
#include <vector>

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

  // The ARGoS3 controller of a robot's swarmanoid controller (nullptr when it is not one).
  static ControllerAdapter* AdapterOf(const swarmanoid::sim::Entity& robot);

 private:
  void Wrap(swarmanoid::sim::Entity& entity);
  void Index(CEntity& wrapper, const std::string& type);

  swarmanoid::sim::Simulation& simulation_;
  CSpace space_;
  CLoopFunctions* loop_functions_ = nullptr;
  std::vector<std::unique_ptr<CEntity>> wrappers_;
  std::map<const swarmanoid::sim::Entity*, CEntity*> by_entity_;
};

}  // namespace argos::compat
