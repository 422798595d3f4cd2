#pragma once
// CEntity: what the loop functions see of an entity of the arena. Each one stands for a
// swarmanoid entity (the space's), or, for one the loop functions create with new, for the
// entity AddEntity will build. Entities are owned by the space: never delete one.
#include <string>
#include <vector>

#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/datatypes/datatypes.h>

namespace swarmanoid::sim {
class Entity;
}

namespace argos {

class CComposableEntity;
namespace compat {
class CSession;
}

class CEntity {
 public:
  using TVector = std::vector<CEntity*>;

  virtual ~CEntity();
  const std::string& GetId() const { return m_strId; }
  // The entity's type as the XML names it ("foot-bot", "box", "light").
  virtual std::string GetTypeDescription() const = 0;
  bool HasParent() const { return m_pcParent != nullptr; }
  CEntity& GetParent();
  const CEntity& GetParent() const;
  CEntity& GetRootEntity();
  const CEntity& GetRootEntity() const;
  bool IsEnabled() const { return m_bEnabled; }
  virtual void SetEnabled(bool b_enabled) { m_bEnabled = b_enabled; }
  // Kept for source compatibility; the space resets entities itself.
  virtual void Reset() {}
  virtual void Destroy() {}
  virtual void Update() {}

  // For the layer: the swarmanoid entity (nullptr until AddEntity built it).
  swarmanoid::sim::Entity* GetSwarmanoidEntity() const;
  void SetSwarmanoidEntity(swarmanoid::sim::Entity* pc_entity) { m_pcEntity = pc_entity; }

 protected:
  CEntity(CComposableEntity* pc_parent, const std::string& str_id);
  // Throws when the entity is not in the space yet (created but not added).
  swarmanoid::sim::Entity& Body() const;

 private:
  CEntity* m_pcParent;
  std::string m_strId;
  bool m_bEnabled = true;
  swarmanoid::sim::Entity* m_pcEntity = nullptr;
};

}  // namespace argos
