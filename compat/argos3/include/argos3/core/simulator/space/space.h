#pragma once
// CSpace: the arena as the loop functions see it. Entities by type and id hold a pointer to
// each entity's own class: any_cast<CFootBotEntity*>(GetEntitiesByType("foot-bot")["fb0"]).
// Types: "foot-bot", "eye-bot", "e-puck", "hand-bot", "box", "cylinder", "light", "floor".
#include <map>
#include <string>
#include <vector>

#include <argos3/core/simulator/entity/entity.h>
#include <argos3/core/simulator/entity/floor_entity.h>
#include <argos3/core/utility/datatypes/any.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

namespace compat {
class CSession;
}

class CSpace {
 public:
  using TMapPerType = std::map<std::string, CAny>;
  using TMapPerTypePerId = std::map<std::string, TMapPerType>;

  explicit CSpace(compat::CSession& c_session) : m_cSession(c_session) {}
  CSpace(const CSpace&) = delete;
  CSpace& operator=(const CSpace&) = delete;

  // The entities of one type, by id (empty when there are none).
  TMapPerType& GetEntitiesByType(const std::string& str_type);
  TMapPerTypePerId& GetEntityMapPerTypePerId() { return m_mapEntitiesPerTypePerId; }
  // CARGoSException when there is no such entity.
  CEntity& GetEntity(const std::string& str_id);
  CEntity::TVector& GetRootEntityVector() { return m_vecRootEntities; }
  UInt32 GetNumberEntities() const { return static_cast<UInt32>(m_vecRootEntities.size()); }
  // CARGoSException when the arena has no <floor>.
  CFloorEntity& GetFloorEntity();
  bool HasFloorEntity() const { return m_pcFloor != nullptr; }
  // Ticks since the start (0 during Init).
  UInt32 GetSimulationClock() const;
  // m.
  const CVector3& GetArenaSize() const { return m_cArenaSize; }
  const CVector3& GetArenaCenter() const { return m_cArenaCenter; }
  CVector3 GetArenaLimitsMin() const { return m_cArenaCenter - m_cArenaSize * 0.5; }
  CVector3 GetArenaLimitsMax() const { return m_cArenaCenter + m_cArenaSize * 0.5; }

 private:
  friend class compat::CSession;
  compat::CSession& m_cSession;
  TMapPerTypePerId m_mapEntitiesPerTypePerId;
  std::map<std::string, CEntity*> m_mapEntitiesPerId;
  CEntity::TVector m_vecRootEntities;
  CFloorEntity* m_pcFloor = nullptr;
  CVector3 m_cArenaSize, m_cArenaCenter;
};

}  // namespace argos
