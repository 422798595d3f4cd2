#pragma once
// CControllableEntity: a robot's controller. GetController() is the ARGoS3 controller object
// itself, so loop functions can dynamic_cast it to its class.
#include <argos3/core/control_interface/ci_controller.h>
#include <argos3/core/simulator/entity/entity.h>

namespace argos {

class CControllableEntity : public CEntity {
 public:
  CControllableEntity(CComposableEntity* pc_parent, const std::string& str_id, const std::string& str_controller_id)
      : CEntity(pc_parent, str_id), m_strControllerId(str_controller_id) {}
  std::string GetTypeDescription() const override { return "controller"; }

  // CARGoSException when the robot runs a controller that is not an ARGoS3 one (a Lua or a
  // swarmanoid controller).
  CCI_Controller& GetController();
  const CCI_Controller& GetController() const;
  bool HasController() const;
  // The <controllers> entry the robot runs (its id).
  const std::string& GetControllerId() const { return m_strControllerId; }
  void SetControllerId(const std::string& str_id) { m_strControllerId = str_id; }

 private:
  std::string m_strControllerId;
};

}  // namespace argos
