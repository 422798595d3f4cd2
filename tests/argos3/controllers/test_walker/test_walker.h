/*
 * A foot-bot that walks straight and turns away from what its proximity sensors see, and
 * lights its LEDs after the floor under it (red on black, green on white). Written against
 * ARGoS3's API only, in ARGoS3's style, for swarmanoid's tests of its ARGoS3 layer.
 */
#ifndef TEST_WALKER_H
#define TEST_WALKER_H

#include <argos3/core/control_interface/ci_controller.h>
#include <argos3/plugins/robots/generic/control_interface/ci_differential_steering_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_leds_actuator.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_proximity_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_motor_ground_sensor.h>
#include <argos3/core/utility/math/rng.h>

using namespace argos;

class CTestWalker : public CCI_Controller {

public:

   CTestWalker();
   virtual ~CTestWalker() {}

   virtual void Init(TConfigurationNode& t_node);
   virtual void ControlStep();
   virtual void Reset();
   virtual void Destroy() {}

   /* For the loop functions */
   UInt32 GetTurns() const { return m_unTurns; }
   bool IsOnBlack() const { return m_bOnBlack; }

private:

   CCI_DifferentialSteeringActuator* m_pcWheels;
   CCI_LEDsActuator* m_pcLEDs;
   CCI_FootBotProximitySensor* m_pcProximity;
   CCI_FootBotMotorGroundSensor* m_pcGround;
   CRandom::CRNG* m_pcRNG;

   /* Parameters: wheel speed in cm/s, the proximity level that makes the robot turn */
   Real m_fSpeed;
   Real m_fThreshold;
   UInt32 m_unTurns;
   bool m_bOnBlack;
};

#endif
