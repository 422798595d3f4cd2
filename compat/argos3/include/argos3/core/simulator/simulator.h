#pragma once
// CSimulator: the simulation, as ARGoS3 programs drive it from their own main (embedding):
//
//   CSimulator& sim = CSimulator::GetInstance();
//   sim.SetExperimentFileName("experiments/x.argos");
//   sim.LoadExperiment();                 // the file through swarmanoid's loader
//   sim.Execute();                        // until the length or the loop functions' say-so
//   sim.Reset(seed);                      // back to tick 0, as a fresh load with that seed
//   sim.Destroy();
//
// It drives a swarmanoid Simulation through its public API, the one the command line uses.
// During `swarmanoid run` of an ARGoS3 file, GetInstance() is that run's simulation.
#include <memory>
#include <string>

#include <argos3/core/simulator/loop_functions.h>
#include <argos3/core/simulator/space/space.h>
#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/math/rng.h>

namespace swarmanoid::sim {
class Simulation;
}

namespace argos {

namespace compat {
class CSession;
}

class CSimulator {
 public:
  static CSimulator& GetInstance();
  CSimulator(const CSimulator&) = delete;
  CSimulator& operator=(const CSimulator&) = delete;

  void SetExperimentFileName(const std::string& str_file_name) { m_strExperimentConfigFileName = str_file_name; }
  const std::string& GetExperimentFileName() const { return m_strExperimentConfigFileName; }
  // Loads the experiment file (CARGoSException with the loader's message on any fault).
  void LoadExperiment();
  // Runs until the experiment's length or the loop functions' say-so (or Terminate).
  void Execute();
  // One tick.
  void UpdateSpace();
  bool IsExperimentFinished() const;
  // Back to tick 0: the same as loading the file again with the current seed (Reset()) or
  // with un_new_random_seed.
  void Reset();
  void Reset(UInt32 un_new_random_seed);
  // Ends the run (loop functions' PostExperiment and Destroy, outputs closed) and frees it.
  void Destroy();
  void Terminate() { m_bTerminated = true; }
  bool IsTerminated() const { return m_bTerminated; }

  CSpace& GetSpace();
  CLoopFunctions& GetLoopFunctions();
  // The root of the loaded experiment file.
  TConfigurationNode& GetConfigurationRoot();
  UInt32 GetRandomSeed() const;
  // Takes effect at the next LoadExperiment or Reset().
  void SetRandomSeed(UInt32 un_random_seed);
  // The experiment's length in ticks (0: no limit).
  UInt32 GetMaxSimulationClock() const;
  UInt32 GetNumThreads() const;
  CRandom::CRNG* GetRNG();
  bool IsRealTimeClock() const { return false; }

  // For the layer: the simulation being run (the embedding's own, or `swarmanoid run`'s).
  compat::CSession* GetSession() const { return m_pcSession; }
  void Attach(compat::CSession* pc_session) { m_pcSession = pc_session; }
  // The simulation LoadExperiment built (nullptr: none, or `swarmanoid run`'s is running).
  swarmanoid::sim::Simulation* GetEmbeddedSimulation() const;

 private:
  CSimulator();
  ~CSimulator();
  struct SOwned;
  std::string m_strExperimentConfigFileName;
  std::unique_ptr<SOwned> m_psOwned;  // what LoadExperiment built (embedding)
  compat::CSession* m_pcSession = nullptr;
  bool m_bTerminated = false;
  bool m_bSeedSet = false;
  UInt32 m_unSeed = 0;
};

}  // namespace argos
