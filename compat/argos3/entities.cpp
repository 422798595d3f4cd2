// The entity classes of the layer: each reads and writes its swarmanoid entity.
#include <argos3/core/simulator/entity/controllable_entity.h>
#include <argos3/core/simulator/entity/embodied_entity.h>
#include <argos3/core/simulator/entity/floor_entity.h>
#include <argos3/core/simulator/entity/positional_entity.h>
#include <argos3/plugins/robots/e-puck/simulator/epuck_entity.h>
#include <argos3/plugins/robots/eye-bot/simulator/eyebot_entity.h>
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>
#include <argos3/plugins/simulator/entities/box_entity.h>
#include <argos3/plugins/simulator/entities/cylinder_entity.h>
#include <argos3/plugins/simulator/entities/light_entity.h>

#include "compat/argos3/controller_adapter.h"
#include "compat/argos3/session.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace argos {
namespace {

namespace sw = swarmanoid;

CVector3 ToArgos(const sw::math::Vector3& v) { return CVector3(v.x(), v.y(), v.z()); }
CQuaternion ToArgos(const sw::math::Quaternion& q) { return CQuaternion(q.w(), q.x(), q.y(), q.z()); }

}  // namespace

CEntity::CEntity(CComposableEntity* pc_parent, const std::string& str_id) : m_pcParent(pc_parent), m_strId(str_id) {}
CEntity::~CEntity() = default;

CEntity& CEntity::GetParent() {
  if (!m_pcParent) THROW_ARGOSEXCEPTION("entity \"" << m_strId << "\" has no parent");
  return *m_pcParent;
}
const CEntity& CEntity::GetParent() const { return const_cast<CEntity*>(this)->GetParent(); }
CEntity& CEntity::GetRootEntity() { return m_pcParent ? m_pcParent->GetRootEntity() : *this; }
const CEntity& CEntity::GetRootEntity() const { return const_cast<CEntity*>(this)->GetRootEntity(); }

// A component (a robot's body, its controller) stands for its root's entity.
sw::sim::Entity* CEntity::GetSwarmanoidEntity() const {
  return m_pcEntity ? m_pcEntity : (m_pcParent ? m_pcParent->GetSwarmanoidEntity() : nullptr);
}

sw::sim::Entity& CEntity::Body() const {
  sw::sim::Entity* e = GetSwarmanoidEntity();
  if (!e) THROW_ARGOSEXCEPTION("entity \"" << m_strId << "\" is not in the space yet (add it with AddEntity)");
  return *e;
}

const CVector3& CPositionalEntity::GetPosition() const {
  m_cPosition = GetSwarmanoidEntity() ? ToArgos(Body().body.position) : m_cInitPosition;
  return m_cPosition;
}
const CQuaternion& CPositionalEntity::GetOrientation() const {
  m_cOrientation = GetSwarmanoidEntity() ? ToArgos(Body().body.orientation) : m_cInitOrientation;
  return m_cOrientation;
}
void CPositionalEntity::SetPosition(const CVector3& c_position) {
  if (!GetSwarmanoidEntity()) {
    m_cInitPosition = c_position;
    return;
  }
  Body().body.position = sw::math::Vector3(c_position.GetX(), c_position.GetY(), c_position.GetZ());
}
void CPositionalEntity::SetOrientation(const CQuaternion& c_orientation) {
  if (!GetSwarmanoidEntity()) {
    m_cInitOrientation = c_orientation;
    return;
  }
  CRadians z, y, x;
  c_orientation.ToEulerAngles(z, y, x);
  sw::sim::BodyPart& b = Body().body;
  b.SetYaw(sw::math::Radians(z.GetValue()));
  b.orientation = sw::math::Quaternion(c_orientation.GetW(), c_orientation.GetX(), c_orientation.GetY(), c_orientation.GetZ());
}

const SAnchor& CEmbodiedEntity::GetOriginAnchor() const {
  if (sw::sim::Entity* e = GetSwarmanoidEntity()) {
    m_sOriginAnchor.Position = ToArgos(e->body.position);
    m_sOriginAnchor.Orientation = ToArgos(e->body.orientation);
  }
  return m_sOriginAnchor;
}
SAnchor& CEmbodiedEntity::GetOriginAnchor() {
  static_cast<const CEmbodiedEntity*>(this)->GetOriginAnchor();
  return m_sOriginAnchor;
}

bool CEmbodiedEntity::MoveTo(const CVector3& c_position, const CQuaternion& c_orientation, bool b_check_only,
                             bool b_ignore_collisions) {
  sw::sim::Entity* e = GetSwarmanoidEntity();
  if (!e) {
    // Not built yet: where AddEntity will build it.
    m_sOriginAnchor.Position = c_position;
    m_sOriginAnchor.Orientation = c_orientation;
    return true;
  }
  compat::CSession* session = compat::CSession::OfEntity(*e);
  if (!session) THROW_ARGOSEXCEPTION("MoveTo(" << GetId() << "): the entity's simulation has no ARGoS3 session");
  return session->MoveTo(*e, c_position, c_orientation, b_check_only, b_ignore_collisions);
}

bool CEmbodiedEntity::IsCollidingWithSomething() const {
  const sw::sim::Entity& e = Body();
  compat::CSession* session = compat::CSession::OfEntity(e);
  if (!session) return false;
  const auto& space = session->Simulation().GetSpace();
  return space.ShapeOverlaps(e.body.shape, e.body.position.head<2>(), e.body.yaw, static_cast<std::uint32_t>(e.Index()),
                             nullptr, e.body.position.z());
}

bool CControllableEntity::HasController() const {
  const sw::sim::Entity* e = GetSwarmanoidEntity();
  return e && compat::CSession::AdapterOf(*e) != nullptr;
}

CCI_Controller& CControllableEntity::GetController() {
  compat::ControllerAdapter* adapter = compat::CSession::AdapterOf(Body());
  if (!adapter)
    THROW_ARGOSEXCEPTION("robot \"" << Body().Id()
                                    << "\" runs a controller that is not an ARGoS3 one (a Lua or swarmanoid "
                                       "controller): there is no CCI_Controller to return");
  return adapter->Controller();
}
const CCI_Controller& CControllableEntity::GetController() const {
  return const_cast<CControllableEntity*>(this)->GetController();
}

CColor CFloorEntity::GetColorAtPoint(Real f_x, Real f_y) {
  const auto* floor = Body().FindPart<sw::sim::FloorPart>();
  const sw::Color c = floor ? floor->ColorAt(sw::math::Vector2(f_x, f_y)) : sw::Color::White();
  return CColor(c.r, c.g, c.b);
}

// Drawings sample the floor every frame: nothing to repaint ahead.
void CFloorEntity::SetChanged() { m_bHasChanged = true; }

CRobotEntity::CRobotEntity(const std::string& str_type, const std::string& str_id,
                           const std::string& str_controller_id, const CVector3& c_position,
                           const CQuaternion& c_orientation)
    : CComposableEntity(nullptr, str_id),
      m_strType(str_type),
      m_cInitPosition(c_position),
      m_cInitOrientation(c_orientation),
      m_cEmbodied(this, str_id + ".body", true),
      m_cControllable(this, str_id + ".controller", str_controller_id) {}

CFootBotEntity::CFootBotEntity(const std::string& str_id, const std::string& str_controller_id,
                               const CVector3& c_position, const CQuaternion& c_orientation, Real f_rab_range,
                               size_t un_rab_data_size, const std::string&, const CRadians& c_omnicam_aperture, bool,
                               const CRadians&, Real, Real)
    : CRobotEntity("foot-bot", str_id, str_controller_id, c_position, c_orientation) {
  m_vecAttributes = {{"rab_range", ToString(f_rab_range)},
                     {"rab_data_size", ToString(un_rab_data_size)},
                     {"omnidirectional_camera_aperture", ToString(ToDegrees(c_omnicam_aperture).GetValue())}};
}

CEyeBotEntity::CEyeBotEntity(const std::string& str_id, const std::string& str_controller_id,
                             const CVector3& c_position, const CQuaternion& c_orientation, Real f_rab_range,
                             size_t un_rab_data_size)
    : CRobotEntity("eye-bot", str_id, str_controller_id, c_position, c_orientation) {
  m_vecAttributes = {{"rab_range", ToString(f_rab_range)}, {"rab_data_size", ToString(un_rab_data_size)}};
}

CEPuckEntity::CEPuckEntity(const std::string& str_id, const std::string& str_controller_id,
                           const CVector3& c_position, const CQuaternion& c_orientation, Real f_rab_range,
                           size_t un_rab_data_size)
    : CRobotEntity("e-puck", str_id, str_controller_id, c_position, c_orientation) {
  m_vecAttributes = {{"rab_range", ToString(f_rab_range)}, {"rab_data_size", ToString(un_rab_data_size)}};
}

CBoxEntity::CBoxEntity(const std::string& str_id, const CVector3& c_position, const CQuaternion& c_orientation,
                       bool b_movable, const CVector3& c_size, Real f_mass)
    : CComposableEntity(nullptr, str_id),
      m_cEmbodied(this, str_id + ".body", b_movable),
      m_cSize(c_size),
      m_fMass(f_mass),
      m_cInitPosition(c_position),
      m_cInitOrientation(c_orientation) {}

CCylinderEntity::CCylinderEntity(const std::string& str_id, const CVector3& c_position,
                                 const CQuaternion& c_orientation, bool b_movable, Real f_radius, Real f_height,
                                 Real f_mass)
    : CComposableEntity(nullptr, str_id),
      m_cEmbodied(this, str_id + ".body", b_movable),
      m_fRadius(f_radius),
      m_fHeight(f_height),
      m_fMass(f_mass),
      m_cInitPosition(c_position),
      m_cInitOrientation(c_orientation) {}

CLightEntity::CLightEntity(const std::string& str_id, const CVector3& c_position, const CColor& c_color,
                           Real f_intensity)
    : CPositionalEntity(nullptr, str_id), m_cInitColor(c_color), m_fInitIntensity(f_intensity) {
  m_cInitPosition = c_position;
}

CColor CLightEntity::GetColor() const {
  const sw::sim::Entity* e = GetSwarmanoidEntity();
  if (!e || !e->leds || e->leds->leds.empty()) return m_cInitColor;
  const sw::Color c = e->leds->leds[0].color;
  return CColor(c.r, c.g, c.b);
}

void CLightEntity::SetColor(const CColor& c_color) {
  sw::sim::Entity* e = GetSwarmanoidEntity();
  if (!e || !e->leds || e->leds->leds.empty()) {
    m_cInitColor = c_color;
    return;
  }
  e->leds->leds[0].color = {c_color.GetRed(), c_color.GetGreen(), c_color.GetBlue()};
}

Real CLightEntity::GetIntensity() const {
  const sw::sim::Entity* e = GetSwarmanoidEntity();
  const auto* light = e ? e->FindPart<sw::sim::LightPart>() : nullptr;
  return light ? light->intensity : m_fInitIntensity;
}

void CLightEntity::SetIntensity(Real f_intensity) {
  sw::sim::Entity* e = GetSwarmanoidEntity();
  auto* light = e ? e->FindPart<sw::sim::LightPart>() : nullptr;
  if (light)
    light->intensity = f_intensity;
  else
    m_fInitIntensity = f_intensity;
}

}  // namespace argos
