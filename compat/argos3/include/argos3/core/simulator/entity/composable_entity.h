#pragma once
// CComposableEntity: an entity made of component entities (a robot's body, its controller).
#include <argos3/core/simulator/entity/entity.h>

namespace argos {

class CComposableEntity : public CEntity {
 public:
  CComposableEntity(CComposableEntity* pc_parent, const std::string& str_id) : CEntity(pc_parent, str_id) {}
  std::string GetTypeDescription() const override { return "composite"; }
};

}  // namespace argos
