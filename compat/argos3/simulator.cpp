// CSimulator over swarmanoid's Simulation: the embedding's load, run and end.
#include <argos3/core/simulator/simulator.h>

#include <tinyxml2.h>

#include "common/configuration/config_node.h"
#include "common/utility/errors.h"
#include "compat/argos3/robot_context.h"
#include "compat/argos3/session.h"
#include "simulator/compat_xml.h"
#include "simulator/simulation.h"

namespace argos {

struct CSimulator::SOwned {
  swarmanoid::ConfigDocument document;
  std::unique_ptr<swarmanoid::sim::Simulation> simulation;
  TConfigurationNode root;  // keeps the document's nodes alive
};

namespace {

// The experiment's random_seed (0 when absent or unreadable: the loader reports it).
UInt64 SeedOf(const swarmanoid::ConfigDocument& document) {
  const tinyxml2::XMLElement* root = document.Root().Element();
  const tinyxml2::XMLElement* framework = root ? root->FirstChildElement("framework") : nullptr;
  const tinyxml2::XMLElement* experiment = framework ? framework->FirstChildElement("experiment") : nullptr;
  const char* seed = experiment ? experiment->Attribute("random_seed") : nullptr;
  return seed ? std::strtoull(seed, nullptr, 10) : 0;
}

}  // namespace

CSimulator::CSimulator() = default;
CSimulator::~CSimulator() = default;

CSimulator& CSimulator::GetInstance() {
  static CSimulator* instance = new CSimulator();  // never destroyed: plugins may outlive main
  return *instance;
}

swarmanoid::sim::Simulation* CSimulator::GetEmbeddedSimulation() const {
  return m_psOwned ? m_psOwned->simulation.get() : nullptr;
}

void CSimulator::LoadExperiment() {
  if (m_strExperimentConfigFileName.empty())
    THROW_ARGOSEXCEPTION("LoadExperiment: no experiment file (call SetExperimentFileName first)");
  Destroy();
  auto owned = std::make_unique<SOwned>();
  try {
    owned->document = swarmanoid::ConfigDocument::LoadFile(m_strExperimentConfigFileName);
    swarmanoid::sim::TranslateArgos3AndNotify(owned->document);
    owned->simulation = std::make_unique<swarmanoid::sim::Simulation>();
    swarmanoid::sim::RunOptions options;
    if (m_bSeedSet) options.seed = m_unSeed;
    m_psOwned = std::move(owned);
    compat::UseArgosCategory(m_psOwned->simulation.get(), m_bSeedSet ? m_unSeed : SeedOf(m_psOwned->document));
    m_psOwned->simulation->Load(m_psOwned->document, options);
  } catch (const CARGoSException&) {
    m_psOwned.reset();
    throw;
  } catch (const std::exception& e) {
    m_psOwned.reset();
    THROW_ARGOSEXCEPTION(e.what());
  }
  compat::CSession& session = compat::CSession::Of(*m_psOwned->simulation);
  Attach(&session);
  m_psOwned->root = CConfigurationNode::Of(m_psOwned->document.Root().Element(), m_strExperimentConfigFileName);
  m_bTerminated = false;
}

void CSimulator::Execute() {
  swarmanoid::sim::Simulation* sim = GetEmbeddedSimulation();
  if (!sim) THROW_ARGOSEXCEPTION("Execute: no experiment is loaded (call LoadExperiment first)");
  try {
    while (!m_bTerminated && !sim->IsFinished()) sim->Step();
  } catch (const CARGoSException&) {
    throw;
  } catch (const std::exception& e) {
    THROW_ARGOSEXCEPTION(e.what());
  }
}

void CSimulator::UpdateSpace() {
  swarmanoid::sim::Simulation* sim = GetEmbeddedSimulation();
  if (!sim) THROW_ARGOSEXCEPTION("UpdateSpace: no experiment is loaded (call LoadExperiment first)");
  try {
    sim->Step();
  } catch (const CARGoSException&) {
    throw;
  } catch (const std::exception& e) {
    THROW_ARGOSEXCEPTION(e.what());
  }
}

bool CSimulator::IsExperimentFinished() const {
  swarmanoid::sim::Simulation* sim = GetEmbeddedSimulation();
  return !sim || m_bTerminated || sim->IsFinished();
}

void CSimulator::Reset() { Reset(GetRandomSeed()); }

// As ARGoS3: the "argos" random category is re-seeded (every generator in it starts again
// from the new seed), the controllers and loop functions are reset (Reset, not made again:
// pointers to them stay valid), everything else is as a fresh load with that seed, which is
// what swarmanoid's Simulation::Reset makes.
void CSimulator::Reset(UInt32 un_new_random_seed) {
  swarmanoid::sim::Simulation* sim = GetEmbeddedSimulation();
  if (!sim) THROW_ARGOSEXCEPTION("Reset: no experiment is loaded (call LoadExperiment first)");
  m_unSeed = un_new_random_seed;
  m_bSeedSet = true;
  compat::CSession& session = compat::CSession::Of(*sim);
  if (CRandom::ExistsCategory("argos")) CRandom::SetSeedOf("argos", m_unSeed);
  session.BeginKeeping();
  try {
    sim->Reset(m_unSeed);
  } catch (const std::exception& e) {
    session.EndKeeping();
    THROW_ARGOSEXCEPTION("Reset(" << m_unSeed << "): " << e.what());
  }
  session.EndKeeping();
  Attach(&session);
  m_bTerminated = false;
}

void CSimulator::Destroy() {
  if (!m_psOwned) return;
  std::unique_ptr<SOwned> owned = std::move(m_psOwned);
  if (m_pcSession && &m_pcSession->Simulation() == owned->simulation.get()) m_pcSession = nullptr;
  if (!owned->simulation) return;
  // Loop functions end with the simulation (they use the session), then the session.
  const swarmanoid::sim::Simulation* simulation = owned->simulation.get();
  std::string error;
  try {
    owned->simulation->Finish();
  } catch (const std::exception& e) {
    error = e.what();
  }
  owned->simulation.reset();
  compat::CSession::End(simulation);
  if (!error.empty()) THROW_ARGOSEXCEPTION(error);
}

CSpace& CSimulator::GetSpace() {
  if (!m_pcSession) THROW_ARGOSEXCEPTION("GetSpace: no experiment is loaded");
  return m_pcSession->Space();
}

CLoopFunctions& CSimulator::GetLoopFunctions() {
  if (!m_pcSession || !m_pcSession->LoopFunctions())
    THROW_ARGOSEXCEPTION("GetLoopFunctions: the experiment has no ARGoS3 loop functions");
  return *m_pcSession->LoopFunctions();
}

TConfigurationNode& CSimulator::GetConfigurationRoot() {
  if (!m_psOwned) THROW_ARGOSEXCEPTION("GetConfigurationRoot: no experiment is loaded");
  return m_psOwned->root;
}

UInt32 CSimulator::GetRandomSeed() const {
  if (m_pcSession) return static_cast<UInt32>(m_pcSession->Simulation().Seed());
  return m_unSeed;
}

void CSimulator::SetRandomSeed(UInt32 un_random_seed) {
  m_unSeed = un_random_seed;
  m_bSeedSet = true;
}

UInt32 CSimulator::GetMaxSimulationClock() const {
  return m_pcSession ? static_cast<UInt32>(m_pcSession->Simulation().MaxTicks()) : 0;
}

UInt32 CSimulator::GetNumThreads() const { return m_pcSession ? m_pcSession->Simulation().Threads() : 1; }

CRandom::CRNG* CSimulator::GetRNG() {
  static CRandom::CRNG* rng = nullptr;
  if (!rng) rng = CRandom::CreateRNG("argos");
  return rng;
}

}  // namespace argos
