#include "walk_loop_functions.h"

#include <argos3/core/simulator/simulator.h>
#include <controllers/test_walker/test_walker.h>

#include <sstream>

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

/****************************************/
/****************************************/

CPlaceLoopFunctions::CPlaceLoopFunctions() :
   m_pcRNG(NULL),
   m_fHalfSide(0.8),
   m_bLate(false) {}

void CPlaceLoopFunctions::Init(TConfigurationNode& t_tree) {
   CWalkLoopFunctions::Init(t_tree);
   TConfigurationNode& tPlace = GetNode(t_tree, "place");
   UInt32 unRobots;
   std::string strController;
   GetNodeAttribute(tPlace, "robots", unRobots);
   GetNodeAttribute(tPlace, "controller", strController);
   GetNodeAttributeOrDefault(tPlace, "half_side", m_fHalfSide, m_fHalfSide);
   GetNodeAttributeOrDefault(tPlace, "late", m_bLate, m_bLate);
   m_pcRNG = CRandom::CreateRNG("argos");
   for(UInt32 i = 0; i < unRobots; ++i) {
      std::ostringstream cId;
      cId << "added" << i;
      CFootBotEntity* pcFB = new CFootBotEntity(cId.str(), strController);
      AddEntity(*pcFB);
      /* Its controller is there at once, as in ARGoS3 */
      dynamic_cast<CTestWalker&>(pcFB->GetControllableEntity().GetController());
      m_vecAdded.push_back(pcFB);
   }
   Place();
}

void CPlaceLoopFunctions::Place() {
   CRange<Real> cRange(-m_fHalfSide, m_fHalfSide);
   for(size_t i = 0; i < m_vecAdded.size(); ++i) {
      bool bDone = false;
      for(UInt32 unTrials = 0; !bDone && unTrials < 100; ++unTrials) {
         CQuaternion cOrientation;
         cOrientation.FromAngleAxis(m_pcRNG->Uniform(CRadians::UNSIGNED_RANGE), CVector3::Z);
         bDone = MoveEntity(m_vecAdded[i]->GetEmbodiedEntity(),
                            CVector3(m_pcRNG->Uniform(cRange), m_pcRNG->Uniform(cRange), 0),
                            cOrientation);
      }
      if(!bDone) {
         THROW_ARGOSEXCEPTION("Can't place " << m_vecAdded[i]->GetId());
      }
   }
}

void CPlaceLoopFunctions::Reset() {
   CWalkLoopFunctions::Reset();
   Place();
}

void CPlaceLoopFunctions::PostStep() {
   CWalkLoopFunctions::PostStep();
   if(m_bLate && GetSpace().GetSimulationClock() == 1) {
      AddEntity(*new CFootBotEntity("too_late", "walker", CVector3(0, 0, 0)));
   }
}

REGISTER_LOOP_FUNCTIONS(CPlaceLoopFunctions, "place_loop_functions")
