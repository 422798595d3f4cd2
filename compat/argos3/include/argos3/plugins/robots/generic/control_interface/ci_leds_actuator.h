#pragma once
// The robot's LEDs (swarmanoid's leds actuator). On a foot-bot, LEDs 0-11 are the ring and
// LED 12 the beacon, as in ARGoS3.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/byte_array.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector2.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {


class CCI_LEDsActuator : public CCI_Actuator {
 public:
  using TSettings = std::vector<CColor>;

  explicit CCI_LEDsActuator(size_t un_num_leds = 0) : m_tSettings(un_num_leds) {}
  ~CCI_LEDsActuator() override = default;
  size_t GetNumLEDs() const { return m_tSettings.size(); }
  const TSettings& GetSettings() const { return m_tSettings; }
  // CARGoSException for an LED the robot does not have.
  virtual void SetSingleColor(UInt32 un_led_number, const CColor& c_color);
  virtual void SetAllColors(const CColor& c_color);
  virtual void SetAllColors(const TSettings& c_colors);
  // The colour scaled by un_intensity / 255.
  virtual void SetSingleIntensity(UInt32 un_led_number, UInt8 un_intensity);
  virtual void SetAllIntensities(UInt8 un_intensity);

 protected:
  TSettings m_tSettings;
};

}  // namespace argos
