// CLoopFunctions, and the swarmanoid loop functions that host them.
#include <argos3/core/simulator/loop_functions.h>
#include <argos3/core/simulator/simulator.h>

#include <tinyxml2.h>

#include "compat/argos3/loop_functions_adapter.h"
#include "compat/argos3/robot_context.h"
#include "compat/argos3/session.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace argos {

CLoopFunctions::CLoopFunctions() : m_pcSession(CSimulator::GetInstance().GetSession()) {}
CLoopFunctions::~CLoopFunctions() = default;

CSimulator& CLoopFunctions::GetSimulator() { return CSimulator::GetInstance(); }

CSpace& CLoopFunctions::GetSpace() {
  if (!m_pcSession) m_pcSession = CSimulator::GetInstance().GetSession();
  if (!m_pcSession) THROW_ARGOSEXCEPTION("GetSpace: no simulation is loaded");
  return m_pcSession->Space();
}

bool CLoopFunctions::MoveEntity(CEmbodiedEntity& c_entity, const CVector3& c_position,
                                const CQuaternion& c_orientation, bool b_check_only, bool b_ignore_collisions) {
  return c_entity.MoveTo(c_position, c_orientation, b_check_only, b_ignore_collisions);
}

void CLoopFunctions::AddEntity(CEntity& c_entity) {
  GetSpace();
  m_pcSession->AddEntity(c_entity);
}

void CLoopFunctions::RemoveEntity(const std::string& str_entity_id) { RemoveEntity(GetSpace().GetEntity(str_entity_id)); }

void CLoopFunctions::RemoveEntity(CEntity& c_entity) {
  GetSpace();
  m_pcSession->RemoveEntity(c_entity);
}

namespace compat {

LoopFunctionsAdapter::LoopFunctionsAdapter(const SRegistration& registration) : registration_(registration) {}

LoopFunctionsAdapter::~LoopFunctionsAdapter() {
  if (session_) session_->SetLoopFunctions(nullptr);
  loop_functions_.reset();
  // `swarmanoid run`'s session ends with its loop functions; the embedding ends its own.
  if (session_ && !embedded_) {
    if (CSimulator::GetInstance().GetSession() == session_) CSimulator::GetInstance().Attach(nullptr);
    CSession::End(simulation_);
  }
}

void LoopFunctionsAdapter::Init(const swarmanoid::ConfigNode& xml, swarmanoid::sim::Simulation& simulation) {
  simulation_ = &simulation;
  UseArgosCategory(&simulation, simulation.Seed());
  CSimulator& simulator = CSimulator::GetInstance();
  CSession& session = CSession::Of(simulation);
  session_ = &session;
  embedded_ = simulator.GetEmbeddedSimulation() == &simulation;
  simulator.Attach(&session);
  loop_functions_.reset(static_cast<CLoopFunctions*>(registration_.Maker()));
  session.SetLoopFunctions(loop_functions_.get());
  // <floor source="loop_functions">: ground sensors ask GetFloorColor, from any thread.
  if (swarmanoid::sim::FloorPart* floor = simulation.GetSpace().Floor(); floor && !floor->color_at) {
    CLoopFunctions* lf = loop_functions_.get();
    floor->SetColorFunction([lf](const swarmanoid::math::Vector2& p) {
      const CColor c = lf->GetFloorColor(CVector2(p.x(), p.y()));
      return swarmanoid::Color{c.GetRed(), c.GetGreen(), c.GetBlue()};
    });
  }
  node_ = CConfigurationNode::Of(xml.Element(), xml.File());
  loop_functions_->Init(node_);
}

void LoopFunctionsAdapter::Reset() { loop_functions_->Reset(); }
void LoopFunctionsAdapter::PreStep() { loop_functions_->PreStep(); }
void LoopFunctionsAdapter::PostStep() { loop_functions_->PostStep(); }
bool LoopFunctionsAdapter::IsExperimentFinished() { return loop_functions_->IsExperimentFinished(); }

void LoopFunctionsAdapter::Destroy() {
  loop_functions_->PostExperiment();
  loop_functions_->Destroy();
}

}  // namespace compat
}  // namespace argos
