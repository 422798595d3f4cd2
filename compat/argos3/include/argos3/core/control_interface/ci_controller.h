#pragma once
// CCI_Controller: the base of an ARGoS3 controller, and REGISTER_CONTROLLER.
//
// swarmanoid hosts each such controller in a swarmanoid controller of the same XML name: it
// finds the sensors and actuators the XML configures (by element name, as ARGoS3 does), hands
// them to GetSensor/GetActuator, fills the sensors before each ControlStep and passes the
// actuators' commands on to the robot. Init receives the <params> element.
#include <cxxabi.h>

#include <string>
#include <typeinfo>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/configuration/base_configurable_resource.h>
#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/logging/argos_log.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/range.h>
#include <argos3/core/utility/math/vector2.h>
#include <argos3/core/utility/math/vector3.h>
#include <argos3/core/utility/plugins/factory.h>

namespace argos {

class CCI_Controller : public CBaseConfigurableResource {
 public:
  ~CCI_Controller() override;
  void Init(TConfigurationNode&) override {}
  virtual void ControlStep() {}
  void Reset() override {}
  void Destroy() override {}

  const std::string& GetId() const { return m_strId; }
  void SetId(const std::string& str_id) { m_strId = str_id; }

  // The device the XML names str_type (its element name in <actuators> or <sensors>);
  // CARGoSException when the XML does not configure it or it is not of that type.
  template <typename ACTUATOR_IMPL>
  ACTUATOR_IMPL* GetActuator(const std::string& str_type) {
    auto it = m_mapActuators.find(str_type);
    if (it == m_mapActuators.end())
      THROW_ARGOSEXCEPTION("unknown actuator type " << str_type
                                                    << " requested in controller; add it to the controller's <actuators> in the XML");
    auto* actuator = dynamic_cast<ACTUATOR_IMPL*>(it->second);
    if (actuator == nullptr)
      THROW_ARGOSEXCEPTION("actuator type " << str_type << " cannot be cast to type " << Demangle(typeid(ACTUATOR_IMPL).name()));
    return actuator;
  }
  template <typename SENSOR_IMPL>
  SENSOR_IMPL* GetSensor(const std::string& str_type) {
    auto it = m_mapSensors.find(str_type);
    if (it == m_mapSensors.end())
      THROW_ARGOSEXCEPTION("unknown sensor type " << str_type
                                                  << " requested in controller; add it to the controller's <sensors> in the XML");
    auto* sensor = dynamic_cast<SENSOR_IMPL*>(it->second);
    if (sensor == nullptr)
      THROW_ARGOSEXCEPTION("sensor type " << str_type << " cannot be cast to type " << Demangle(typeid(SENSOR_IMPL).name()));
    return sensor;
  }
  bool HasActuator(const std::string& str_type) const { return m_mapActuators.count(str_type) != 0; }
  bool HasSensor(const std::string& str_type) const { return m_mapSensors.count(str_type) != 0; }
  CCI_Actuator::TMap& GetAllActuators() { return m_mapActuators; }
  CCI_Sensor::TMap& GetAllSensors() { return m_mapSensors; }
  void AddActuator(const std::string& str_type, CCI_Actuator* pc_actuator) { m_mapActuators[str_type] = pc_actuator; }
  void AddSensor(const std::string& str_type, CCI_Sensor* pc_sensor) { m_mapSensors[str_type] = pc_sensor; }

 protected:
  CCI_Actuator::TMap m_mapActuators;
  CCI_Sensor::TMap m_mapSensors;
  std::string m_strId;

 private:
  static std::string Demangle(const char* str_name) {
    int status = 0;
    char* demangled = abi::__cxa_demangle(str_name, nullptr, nullptr, &status);
    std::string out = status == 0 && demangled ? demangled : str_name;
    std::free(demangled);
    return out;
  }
};

}  // namespace argos

// REGISTER_CONTROLLER(CMyController, "my_controller"): the XML element <my_controller>.
#define REGISTER_CONTROLLER(CLASSNAME, LABEL)                                                    \
  namespace {                                                                                    \
  const ::argos::compat::CRegistration ARGOS_COMPAT_CONCAT(argos_controller_registration_, __LINE__)( \
      ::argos::compat::EPluginKind::CONTROLLER, LABEL, #CLASSNAME,                               \
      []() -> void* { return static_cast<::argos::CCI_Controller*>(new CLASSNAME); });           \
  }
