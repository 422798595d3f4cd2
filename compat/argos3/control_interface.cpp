// The ARGoS3 control interface's own code: key functions, the LED and range-and-bearing
// commands, the readings' printers.
#include <argos3/core/control_interface/ci_controller.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_light_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_proximity_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_leds_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_range_and_bearing_actuator.h>

namespace argos {

CCI_Sensor::~CCI_Sensor() = default;
CCI_Actuator::~CCI_Actuator() = default;
CCI_Controller::~CCI_Controller() = default;

namespace {

// Ring sensor i of 24 faces (i + 0.5) * 15 degrees CCW from the front.
template <typename TReadings>
TReadings Ring24() {
  TReadings readings(24);
  for (size_t i = 0; i < readings.size(); ++i) readings[i].Angle = CRadians((i + 0.5) * ARGOS_PI / 12.0);
  return readings;
}

template <typename TReading>
std::ostream& PrintRing(std::ostream& c_os, const std::vector<TReading>& t_readings) {
  for (size_t i = 0; i < t_readings.size(); ++i) c_os << (i ? " " : "") << "(" << t_readings[i].Value << ", " << ToDegrees(t_readings[i].Angle).GetValue() << ")";
  return c_os;
}

}  // namespace

CCI_FootBotProximitySensor::CCI_FootBotProximitySensor() : m_tReadings(Ring24<TReadings>()) {}
CCI_FootBotLightSensor::CCI_FootBotLightSensor() : m_tReadings(Ring24<TReadings>()) {}

std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotProximitySensor::SReading& s) {
  return c_os << "Value=<" << s.Value << ">, Angle=<" << ToDegrees(s.Angle).GetValue() << " degrees>";
}
std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotProximitySensor::TReadings& t) { return PrintRing(c_os, t); }
std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotLightSensor::SReading& s) {
  return c_os << "Value=<" << s.Value << ">, Angle=<" << ToDegrees(s.Angle).GetValue() << " degrees>";
}
std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotLightSensor::TReadings& t) { return PrintRing(c_os, t); }

void CCI_LEDsActuator::SetSingleColor(UInt32 un_led_number, const CColor& c_color) {
  if (un_led_number >= m_tSettings.size())
    THROW_ARGOSEXCEPTION("LED " << un_led_number << " does not exist: the robot has " << m_tSettings.size()
                                << " LEDs (0 to " << m_tSettings.size() - 1 << ")");
  m_tSettings[un_led_number] = c_color;
}

void CCI_LEDsActuator::SetAllColors(const CColor& c_color) {
  for (size_t i = 0; i < m_tSettings.size(); ++i) SetSingleColor(static_cast<UInt32>(i), c_color);
}

void CCI_LEDsActuator::SetAllColors(const TSettings& c_colors) {
  if (c_colors.size() != m_tSettings.size())
    THROW_ARGOSEXCEPTION("SetAllColors: " << c_colors.size() << " colours given for " << m_tSettings.size() << " LEDs");
  for (size_t i = 0; i < c_colors.size(); ++i) SetSingleColor(static_cast<UInt32>(i), c_colors[i]);
}

void CCI_LEDsActuator::SetSingleIntensity(UInt32 un_led_number, UInt8 un_intensity) {
  if (un_led_number >= m_tSettings.size())
    THROW_ARGOSEXCEPTION("LED " << un_led_number << " does not exist: the robot has " << m_tSettings.size() << " LEDs");
  CColor c = m_tSettings[un_led_number];
  auto scale = [&](UInt8 v) { return static_cast<UInt8>(v * un_intensity / 255); };
  SetSingleColor(un_led_number, CColor(scale(c.GetRed()), scale(c.GetGreen()), scale(c.GetBlue()), c.GetAlpha()));
}

void CCI_LEDsActuator::SetAllIntensities(UInt8 un_intensity) {
  for (size_t i = 0; i < m_tSettings.size(); ++i) SetSingleIntensity(static_cast<UInt32>(i), un_intensity);
}

void CCI_RangeAndBearingActuator::SetData(const CByteArray& c_data) {
  if (c_data.Size() != m_cData.Size())
    THROW_ARGOSEXCEPTION("range_and_bearing: the payload is " << m_cData.Size() << " bytes (rab_data_size), "
                                                               << c_data.Size() << " given");
  m_cData = c_data;
}

void CCI_RangeAndBearingActuator::SetData(UInt32 un_idx, UInt8 un_value) {
  if (un_idx >= m_cData.Size())
    THROW_ARGOSEXCEPTION("range_and_bearing: byte " << un_idx << " beyond the " << m_cData.Size()
                                                    << "-byte payload (rab_data_size)");
  m_cData[un_idx] = un_value;
}

void CCI_RangeAndBearingActuator::ClearData() { m_cData.Zero(); }

}  // namespace argos
