// CLoopFunctions, and the swarmanoid loop functions that host them.
#include <argos3/core/simulator/loop_functions.h>
#include <argos3/core/simulator/simulator.h>

#include <tinyxml2.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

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
namespace {

// ARGoS3 loop functions open their own files by paths relative to the working folder (the
// foraging example's <params output="foraging.txt">). Here that folder is the run's output
// folder while they run, so that what they write lands beside the run's other outputs
// (docs/reliability.md); the process's own folder is put back after each call.
class InOutputFolder {
 public:
  explicit InOutputFolder(swarmanoid::sim::Simulation& simulation) {
    const std::string& dir = simulation.Outputs().Dir();
    if (dir.empty()) return;
    std::error_code ec;
    previous_ = std::filesystem::current_path(ec);
    if (ec || std::filesystem::equivalent(previous_, dir, ec)) return;
    std::filesystem::create_directories(dir, ec);
    if (::chdir(dir.c_str()) != 0)
      throw swarmanoid::InputError("the ARGoS3 loop functions run in the output folder " + dir +
                                   ", which cannot be entered: " + std::strerror(errno));
    changed_ = true;
  }
  ~InOutputFolder() {
    if (changed_ && ::chdir(previous_.c_str()) != 0) {
      // The folder the run started in went away: nothing relies on it after the load.
    }
  }
  InOutputFolder(const InOutputFolder&) = delete;
  InOutputFolder& operator=(const InOutputFolder&) = delete;

 private:
  std::filesystem::path previous_;
  bool changed_ = false;
};

}  // namespace

LoopFunctionsAdapter::LoopFunctionsAdapter(const SRegistration& registration) : registration_(registration) {}

LoopFunctionsAdapter::~LoopFunctionsAdapter() {
  if (session_) session_->SetLoopFunctions(nullptr);
  // CSimulator::Reset: the session keeps them for the next run's adapter.
  if (session_ && session_->Keeping()) {
    session_->KeepLoopFunctions(std::move(loop_functions_));
    return;
  }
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
  // After CSimulator::Reset, the same object is reset (ARGoS3 does not make it again).
  bool again = false;
  if (session.Keeping()) {
    loop_functions_ = session.TakeLoopFunctions();
    again = loop_functions_ != nullptr;
  }
  if (!again) loop_functions_.reset(static_cast<CLoopFunctions*>(registration_.Maker()));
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
  InOutputFolder in_output(simulation);
  if (again) {
    session.AddEntitiesAgain();
    loop_functions_->Reset();
  } else {
    loop_functions_->Init(node_);
  }
}

void LoopFunctionsAdapter::Reset() {
  InOutputFolder in_output(*simulation_);
  loop_functions_->Reset();
}
void LoopFunctionsAdapter::PreStep() {
  InOutputFolder in_output(*simulation_);
  loop_functions_->PreStep();
}
void LoopFunctionsAdapter::PostStep() {
  InOutputFolder in_output(*simulation_);
  loop_functions_->PostStep();
}
bool LoopFunctionsAdapter::IsExperimentFinished() { return loop_functions_->IsExperimentFinished(); }

void LoopFunctionsAdapter::Destroy() {
  if (session_ && session_->Keeping()) return;  // ARGoS3's Reset neither ends nor destroys them
  InOutputFolder in_output(*simulation_);
  loop_functions_->PostExperiment();
  loop_functions_->Destroy();
}

}  // namespace compat
}  // namespace argos
