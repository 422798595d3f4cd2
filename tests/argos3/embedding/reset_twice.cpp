// Runs an ARGoS3 experiment from its own main, as ARGoS3 programs that embed the simulator do:
// LoadExperiment with seed A and Execute, Reset(B) and Execute again, then Destroy and a fresh
// LoadExperiment with seed B and Execute. It prints each run's end (the clock, every foot-bot's
// pose, the loop functions' output file) and exits 0 when the run after Reset is the fresh run
// of seed B, the loop functions survived Reset (the same object, as in ARGoS3) and the first
// run differs (another seed).
//
//   reset_twice FILE.argos SEED_A SEED_B OUTPUT
//
// OUTPUT is the name of the file the loop functions write in the working folder.
#include <argos3/core/simulator/simulator.h>
#include <argos3/core/utility/logging/argos_log.h>
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace argos;

namespace {

/* Where the run ended: its clock and every foot-bot's pose, to the last bit */
std::string Poses(CSimulator& c_simulator) {
   std::ostringstream cOut;
   cOut << std::setprecision(17) << "clock " << c_simulator.GetSpace().GetSimulationClock() << "\n";
   CSpace::TMapPerType& tFootBots = c_simulator.GetSpace().GetEntitiesByType("foot-bot");
   for(CSpace::TMapPerType::iterator it = tFootBots.begin(); it != tFootBots.end(); ++it) {
      CFootBotEntity& cFootBot = *any_cast<CFootBotEntity*>(it->second);
      const CVector3& cPos = cFootBot.GetEmbodiedEntity().GetOriginAnchor().Position;
      CRadians cZ, cY, cX;
      cFootBot.GetEmbodiedEntity().GetOriginAnchor().Orientation.ToEulerAngles(cZ, cY, cX);
      cOut << it->first << " " << cPos.GetX() << " " << cPos.GetY() << " " << cZ.GetValue() << "\n";
   }
   return cOut.str();
}

std::string ReadAll(const std::string& str_file) {
   std::ifstream cIn(str_file.c_str());
   std::ostringstream cOut;
   cOut << cIn.rdbuf();
   return cOut.str();
}

}  // namespace

int main(int argc, char** argv) {
   if(argc != 5) {
      std::cerr << "usage: reset_twice FILE.argos SEED_A SEED_B OUTPUT" << std::endl;
      return 2;
   }
   const std::string strFile = argv[1];
   const UInt32 unSeedA = std::strtoul(argv[2], NULL, 10);
   const UInt32 unSeedB = std::strtoul(argv[3], NULL, 10);
   const std::string strOutput = argv[4];
   try {
      CSimulator& cSimulator = CSimulator::GetInstance();
      cSimulator.SetExperimentFileName(strFile);
      cSimulator.SetRandomSeed(unSeedA);
      cSimulator.LoadExperiment();
      CLoopFunctions* pcLoopFunctions = &cSimulator.GetLoopFunctions();
      cSimulator.Execute();
      const std::string strFirst = Poses(cSimulator) + ReadAll(strOutput);

      cSimulator.Reset(unSeedB);
      const bool bSameLoopFunctions = &cSimulator.GetLoopFunctions() == pcLoopFunctions;
      cSimulator.Execute();
      const std::string strReset = Poses(cSimulator) + ReadAll(strOutput);
      cSimulator.Destroy();

      cSimulator.SetRandomSeed(unSeedB);
      cSimulator.LoadExperiment();
      cSimulator.Execute();
      const std::string strFresh = Poses(cSimulator) + ReadAll(strOutput);
      cSimulator.Destroy();

      std::cout << "== seed " << unSeedA << "\n" << strFirst
                << "== seed " << unSeedB << " after Reset\n" << strReset
                << "== seed " << unSeedB << " fresh\n" << strFresh;
      bool bOK = true;
      if(!bSameLoopFunctions) {
         std::cout << "FAILED: Reset made new loop functions" << std::endl;
         bOK = false;
      }
      if(strReset != strFresh) {
         std::cout << "FAILED: the run after Reset differs from the fresh run" << std::endl;
         bOK = false;
      }
      if(strFirst == strReset) {
         std::cout << "FAILED: another seed gave the same run" << std::endl;
         bOK = false;
      }
      if(bOK) std::cout << "OK" << std::endl;
      return bOK ? 0 : 1;
   }
   catch(CARGoSException& ex) {
      LOGERR << ex.what() << std::endl;
      LOGERR.Flush();
      return 1;
   }
}
