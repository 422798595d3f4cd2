/*
 * Loop functions in ARGoS3's style for swarmanoid's tests of its ARGoS3 layer: the floor is
 * black where x < 0 and white elsewhere; after every step they write one line to the file
 * <walk output="..."> names (tick, robots on black, turns of all robots); the experiment ends
 * after <walk steps="N">.
 */
#ifndef WALK_LOOP_FUNCTIONS_H
#define WALK_LOOP_FUNCTIONS_H

#include <argos3/core/simulator/loop_functions.h>
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>

#include <fstream>
#include <vector>

#include <argos3/core/utility/math/rng.h>

using namespace argos;

class CWalkLoopFunctions : public CLoopFunctions {

public:

   CWalkLoopFunctions();
   virtual ~CWalkLoopFunctions() {}

   virtual void Init(TConfigurationNode& t_tree);
   virtual void Reset();
   virtual void Destroy();
   virtual CColor GetFloorColor(const CVector2& c_position_on_plane);
   virtual void PostStep();
   virtual bool IsExperimentFinished();

private:

   std::string m_strOutput;
   std::ofstream m_cOutput;
   UInt32 m_unSteps;
};

/*
 * The same, with robots the loop functions add themselves, as ARGoS3's custom_distributions
 * example does: <place robots="N" controller="walker" half_side="0.8" /> makes N foot-bots
 * with new ("added0", ...) in Init, adds them at the origin and moves each to a random free
 * pose within the square of that half side; Reset moves them again. With late="true" PostStep
 * tries to add one more during the run.
 */
class CPlaceLoopFunctions : public CWalkLoopFunctions {

public:

   CPlaceLoopFunctions();
   virtual ~CPlaceLoopFunctions() {}

   virtual void Init(TConfigurationNode& t_tree);
   virtual void Reset();
   virtual void PostStep();

private:

   void Place();

   std::vector<CFootBotEntity*> m_vecAdded;
   CRandom::CRNG* m_pcRNG;
   Real m_fHalfSide;
   bool m_bLate;
};

#endif
