#pragma once
// CLoopFunctions: experiment code around the tick loop, and REGISTER_LOOP_FUNCTIONS.
//
// swarmanoid runs them as its own loop functions of the same label: Init (with the
// <loop_functions> element) after the arena, the robots and their controllers are built;
// PreStep before the robots sense; PostStep after the physics; IsExperimentFinished after
// each tick; Reset on a reset to tick 0; PostExperiment then Destroy at the end. When the
// arena's floor has source="loop_functions", ground sensors read GetFloorColor.
#include <string>

#include <argos3/core/simulator/entity/controllable_entity.h>
#include <argos3/core/simulator/entity/embodied_entity.h>
#include <argos3/core/simulator/entity/floor_entity.h>
#include <argos3/core/simulator/space/space.h>
#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/configuration/base_configurable_resource.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/logging/argos_log.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/rng.h>
#include <argos3/core/utility/math/vector2.h>
#include <argos3/core/utility/math/vector3.h>
#include <argos3/core/utility/plugins/factory.h>

namespace argos {

class CSimulator;
namespace compat {
class CSession;
class LoopFunctionsAdapter;
}  // namespace compat

class CLoopFunctions : public CBaseConfigurableResource {
 public:
  CLoopFunctions();
  ~CLoopFunctions() override;

  void Init(TConfigurationNode&) override {}
  void Reset() override {}
  void Destroy() override {}
  virtual void PreStep() {}
  virtual void PostStep() {}
  virtual bool IsExperimentFinished() { return false; }
  virtual void PostExperiment() {}
  virtual CColor GetFloorColor(const CVector2&) { return CColor::BLACK; }

  CSimulator& GetSimulator();
  CSpace& GetSpace();

  // Moves a body if it overlaps nothing there (false and unmoved otherwise).
  virtual bool MoveEntity(CEmbodiedEntity& c_entity, const CVector3& c_position, const CQuaternion& c_orientation,
                          bool b_check_only = false, bool b_ignore_collisions = false);
  // Builds an entity made with new (CFootBotEntity(id, controller id, position...)): its
  // robot, devices and controller, as if the XML had it, even where it overlaps a body (move it
  // next). The space owns it from then on. In Init only: during the run, an error.
  virtual void AddEntity(CEntity& c_entity);
  // Not available here: an error saying to move the entity out of the way (MoveEntity).
  virtual void RemoveEntity(const std::string& str_entity_id);
  virtual void RemoveEntity(CEntity& c_entity);

 private:
  friend class compat::LoopFunctionsAdapter;
  // The simulation's session (set when the object is made: CSimulator's current one).
  compat::CSession* m_pcSession;
};

}  // namespace argos

// REGISTER_LOOP_FUNCTIONS(CMyLoopFunctions, "my_loop_functions"): <loop_functions label=...>.
#define REGISTER_LOOP_FUNCTIONS(CLASSNAME, LABEL)                                                  \
  namespace {                                                                                      \
  const ::argos::compat::CRegistration ARGOS_COMPAT_CONCAT(argos_loop_functions_registration_, __LINE__)( \
      ::argos::compat::EPluginKind::LOOP_FUNCTIONS, LABEL, #CLASSNAME,                             \
      []() -> void* { return static_cast<::argos::CLoopFunctions*>(new CLASSNAME); });             \
  }
