#include "walk_loop_functions.h"

#include <argos3/core/simulator/simulator.h>
#include <controllers/test_walker/test_walker.h>

CWalkLoopFunctions::CWalkLoopFunctions() :
   m_unSteps(0) {}

void CWalkLoopFunctions::Init(TConfigurationNode& t_tree) {
   TConfigurationNode& tWalk = GetNode(t_tree, "walk");
   GetNodeAttribute(tWalk, "output", m_strOutput);
   GetNodeAttributeOrDefault(tWalk, "steps", m_unSteps, m_unSteps);
   m_cOutput.open(m_strOutput.c_str(), std::ios_base::trunc | std::ios_base::out);
   m_cOutput << "# tick\ton_black\tturns" << std::endl;
}

void CWalkLoopFunctions::Reset() {
   m_cOutput.close();
   m_cOutput.open(m_strOutput.c_str(), std::ios_base::trunc | std::ios_base::out);
   m_cOutput << "# tick\ton_black\tturns" << std::endl;
}

void CWalkLoopFunctions::Destroy() {
   m_cOutput.close();
}

CColor CWalkLoopFunctions::GetFloorColor(const CVector2& c_position_on_plane) {
   return c_position_on_plane.GetX() < 0.0f ? CColor::BLACK : CColor::WHITE;
}

void CWalkLoopFunctions::PostStep() {
   UInt32 unOnBlack = 0, unTurns = 0;
   CSpace::TMapPerType& m_cFootbots = GetSpace().GetEntitiesByType("foot-bot");
   for(CSpace::TMapPerType::iterator it = m_cFootbots.begin(); it != m_cFootbots.end(); ++it) {
      CFootBotEntity& cFootBot = *any_cast<CFootBotEntity*>(it->second);
      CTestWalker& cController = dynamic_cast<CTestWalker&>(cFootBot.GetControllableEntity().GetController());
      if(cController.IsOnBlack()) ++unOnBlack;
      unTurns += cController.GetTurns();
   }
   m_cOutput << GetSpace().GetSimulationClock() << "\t" << unOnBlack << "\t" << unTurns << std::endl;
}

bool CWalkLoopFunctions::IsExperimentFinished() {
   return m_unSteps > 0 && GetSpace().GetSimulationClock() >= m_unSteps;
}

REGISTER_LOOP_FUNCTIONS(CWalkLoopFunctions, "walk_loop_functions")
