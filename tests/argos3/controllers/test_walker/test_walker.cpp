#include "test_walker.h"

#include <argos3/core/utility/logging/argos_log.h>

CTestWalker::CTestWalker() :
   m_pcWheels(NULL),
   m_pcLEDs(NULL),
   m_pcProximity(NULL),
   m_pcGround(NULL),
   m_pcRNG(NULL),
   m_fSpeed(5.0f),
   m_fThreshold(0.1f),
   m_unTurns(0),
   m_bOnBlack(false) {}

void CTestWalker::Init(TConfigurationNode& t_node) {
   m_pcWheels    = GetActuator<CCI_DifferentialSteeringActuator>("differential_steering");
   m_pcLEDs      = GetActuator<CCI_LEDsActuator                >("leds"                 );
   m_pcProximity = GetSensor  <CCI_FootBotProximitySensor      >("footbot_proximity"    );
   m_pcGround    = GetSensor  <CCI_FootBotMotorGroundSensor    >("footbot_motor_ground" );
   GetNodeAttributeOrDefault(t_node, "speed", m_fSpeed, m_fSpeed);
   GetNodeAttribute(t_node, "threshold", m_fThreshold);
   if(m_fThreshold <= 0.0f) {
      THROW_ARGOSEXCEPTION("threshold must be positive, found " << m_fThreshold);
   }
   m_pcRNG = CRandom::CreateRNG("argos");
   Reset();
}

void CTestWalker::ControlStep() {
   /* The floor: the mean of the four ground readings */
   const CCI_FootBotMotorGroundSensor::TReadings& tGround = m_pcGround->GetReadings();
   Real fGround = 0.0f;
   for(size_t i = 0; i < tGround.size(); ++i) fGround += tGround[i].Value;
   m_bOnBlack = fGround / tGround.size() < 0.5f;
   m_pcLEDs->SetAllColors(m_bOnBlack ? CColor::RED : CColor::GREEN);
   /* Obstacles: the strongest proximity reading in front */
   const CCI_FootBotProximitySensor::TReadings& tProx = m_pcProximity->GetReadings();
   Real fFront = 0.0f;
   for(size_t i = 0; i < 4; ++i) fFront = Max(fFront, Max(tProx[i].Value, tProx[tProx.size() - 1 - i].Value));
   if(fFront > m_fThreshold) {
      ++m_unTurns;
      m_pcWheels->SetLinearVelocity(m_fSpeed, -m_fSpeed);
   }
   else {
      /* A little noise, from the controller's own generator */
      Real fJitter = m_pcRNG->Uniform(CRange<Real>(-0.5f, 0.5f));
      m_pcWheels->SetLinearVelocity(m_fSpeed + fJitter, m_fSpeed - fJitter);
   }
}

void CTestWalker::Reset() {
   m_unTurns = 0;
   m_bOnBlack = false;
   m_pcLEDs->SetAllColors(CColor::BLACK);
}

REGISTER_CONTROLLER(CTestWalker, "test_walker_controller")
