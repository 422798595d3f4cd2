#include "compat/argos3/session.h"
#include "compat/argos3/robot_context.h"

#include <argos3/plugins/robots/e-puck/simulator/epuck_entity.h>
#include <argos3/plugins/robots/eye-bot/simulator/eyebot_entity.h>
#include <argos3/plugins/robots/foot-bot/simulator/footbot_entity.h>
#include <argos3/plugins/simulator/entities/box_entity.h>
#include <argos3/plugins/simulator/entities/cylinder_entity.h>
#include <argos3/plugins/simulator/entities/light_entity.h>

#include <cmath>
#include <mutex>
#include <sstream>

#include "compat/argos3/controller_adapter.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace argos::compat {
namespace {

namespace sw = swarmanoid;

std::mutex g_sessions_mutex;
std::map<const sw::sim::Simulation*, std::unique_ptr<CSession>>& Sessions() {
  static std::map<const sw::sim::Simulation*, std::unique_ptr<CSession>> sessions;
  return sessions;
}

CVector3 ToArgos(const sw::math::Vector3& v) { return CVector3(v.x(), v.y(), v.z()); }
CQuaternion ToArgos(const sw::math::Quaternion& q) { return CQuaternion(q.w(), q.x(), q.y(), q.z()); }

}  // namespace

CSession& CSession::Of(sw::sim::Simulation& simulation) {
  std::lock_guard lock(g_sessions_mutex);
  auto& slot = Sessions()[&simulation];
  if (!slot) slot = std::make_unique<CSession>(simulation);
  return *slot;
}

CSession* CSession::Find(const sw::sim::Simulation* simulation) {
  std::lock_guard lock(g_sessions_mutex);
  auto it = Sessions().find(simulation);
  return it == Sessions().end() ? nullptr : it->second.get();
}

void CSession::End(const sw::sim::Simulation* simulation) {
  std::unique_ptr<CSession> ended;
  std::lock_guard lock(g_sessions_mutex);
  auto it = Sessions().find(simulation);
  if (it == Sessions().end()) return;
  ended = std::move(it->second);
  Sessions().erase(it);
  ForgetArgosCategory(simulation);
}

CSession* CSession::OfEntity(const sw::sim::Entity& entity) {
  std::lock_guard lock(g_sessions_mutex);
  for (const auto& [simulation, session] : Sessions())
    if (session->by_entity_.count(&entity)) return session.get();
  return nullptr;
}

CSession::CSession(sw::sim::Simulation& simulation) : simulation_(simulation), space_(*this) {
  const auto& space = simulation.GetSpace();
  space_.m_cArenaSize = ToArgos(space.ArenaSize());
  space_.m_cArenaCenter = ToArgos(space.ArenaCenter());
  for (const auto& e : space.Entities()) Wrap(*e);
}

CSession::~CSession() = default;

bool CSession::TakeController(const std::string& robot_id, SKeptController& kept) {
  auto it = kept_controllers_.find(robot_id);
  if (it == kept_controllers_.end()) return false;
  kept = std::move(it->second);
  kept_controllers_.erase(it);
  return true;
}

// The ARGoS3 controller goes before the bridges it points to.
void CSession::EndKeeping() {
  keeping_ = false;
  for (auto& [id, kept] : kept_controllers_) kept.Controller.reset();
  kept_controllers_.clear();
  kept_loop_functions_.reset();
}

// The ARGoS3 class of each swarmanoid entity type.
void CSession::Wrap(sw::sim::Entity& e) {
  const std::string& type = e.Type();
  std::unique_ptr<CEntity> w;
  const CVector3 position = ToArgos(e.body.position);
  const CQuaternion orientation = ToArgos(e.body.orientation);
  const std::string controller = e.controllable ? e.controllable->config_id : "";
  if (type == "foot-bot") {
    w = std::make_unique<CFootBotEntity>(e.Id(), controller, position, orientation);
  } else if (type == "eye-bot") {
    w = std::make_unique<CEyeBotEntity>(e.Id(), controller, position, orientation);
  } else if (type == "e-puck") {
    w = std::make_unique<CEPuckEntity>(e.Id(), controller, position, orientation);
  } else if (e.IsRobot()) {
    w = std::make_unique<CRobotEntity>(type, e.Id(), controller, position, orientation);
  } else if (type == "box") {
    w = std::make_unique<CBoxEntity>(e.Id(), position, orientation, e.body.movable, ToArgos(e.body.shape.size),
                                     e.body.mass_kg);
  } else if (type == "cylinder") {
    w = std::make_unique<CCylinderEntity>(e.Id(), position, orientation, e.body.movable, e.body.shape.radius,
                                          e.body.shape.height, e.body.mass_kg);
  } else if (type == "light") {
    w = std::make_unique<CLightEntity>(e.Id(), position, CColor::BLACK, 0.0);
  } else if (type == "floor") {
    w = std::make_unique<CFloorEntity>(e.Id());
    space_.m_pcFloor = static_cast<CFloorEntity*>(w.get());
  } else {
    return;
  }
  w->SetSwarmanoidEntity(&e);
  Index(*w, type);
  by_entity_[&e] = w.get();
  wrappers_.push_back(std::move(w));
}

void CSession::Index(CEntity& w, const std::string& type) {
  CAny pointer;
  if (auto* p = dynamic_cast<CFootBotEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CEyeBotEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CEPuckEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CRobotEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CBoxEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CCylinderEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CLightEntity*>(&w)) pointer = p;
  else if (auto* p = dynamic_cast<CFloorEntity*>(&w)) pointer = p;
  space_.m_mapEntitiesPerTypePerId[type][w.GetId()] = pointer;
  space_.m_mapEntitiesPerId[w.GetId()] = &w;
  space_.m_vecRootEntities.push_back(&w);
}

CEntity* CSession::WrapperOf(const sw::sim::Entity& entity) const {
  auto it = by_entity_.find(&entity);
  return it == by_entity_.end() ? nullptr : it->second;
}

ControllerAdapter* CSession::AdapterOf(const sw::sim::Entity& robot) {
  if (!robot.controllable || !robot.controllable->host) return nullptr;
  return dynamic_cast<ControllerAdapter*>(&robot.controllable->Controller());
}

bool CSession::MoveTo(sw::sim::Entity& e, const CVector3& position, const CQuaternion& orientation, bool check_only,
                      bool ignore_collisions) {
  if (!e.body.movable) return false;
  CRadians yaw, pitch, roll;
  orientation.ToEulerAngles(yaw, pitch, roll);
  sw::sim::Space& space = simulation_.GetSpace();
  const sw::math::Vector2 p(position.GetX(), position.GetY());
  // Inside the arena, and (unless told otherwise) clear of every other body.
  const double r = e.body.shape.BoundingRadius();
  const sw::math::Vector2 lo = space.ArenaMin(), hi = space.ArenaMax();
  if (p.x() - r < lo.x() || p.x() + r > hi.x() || p.y() - r < lo.y() || p.y() + r > hi.y()) return false;
  const double z = std::max(position.GetZ(), space.FloorZ());
  if (!ignore_collisions &&
      space.ShapeOverlaps(e.body.shape, p, sw::math::Radians(yaw.GetValue()), static_cast<std::uint32_t>(e.Index()),
                          nullptr, z))
    return false;
  if (check_only) return true;
  e.body.position = sw::math::Vector3(p.x(), p.y(), z);
  e.body.SetYaw(sw::math::Radians(yaw.GetValue()));
  e.body.orientation = sw::math::Quaternion(orientation.GetW(), orientation.GetX(), orientation.GetY(), orientation.GetZ());
  space.UpdateIndex();
  return true;
}

namespace {

// A number as an attribute, to the last bit.
std::string Number(Real v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
std::string Triple(Real a, Real b, Real c) { return Number(a) + "," + Number(b) + "," + Number(c); }

// A value between double quotes: ids come from the loop functions' code.
std::string Quoted(const std::string& v) {
  std::string out = "\"";
  for (char c : v) {
    switch (c) {
      case '"': out += "&quot;"; break;
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

// The <body> of an entity ARGoS3 code made: position (m), orientation as yaw, pitch, roll (deg).
std::string BodyXml(const CVector3& position, const CQuaternion& orientation) {
  CRadians z, y, x;
  orientation.ToEulerAngles(z, y, x);
  return "<body position=" + Quoted(Triple(position.GetX(), position.GetY(), position.GetZ())) + " orientation=" +
         Quoted(Triple(ToDegrees(z).GetValue(), ToDegrees(y).GetValue(), ToDegrees(x).GetValue())) + "/>";
}

}  // namespace

// The element an arena would hold for it: ARGoS3's AddEntity builds the entity with its
// controller, as the arena's children are built (Simulation::AddEntityElement), without
// checking overlaps (the loop functions move it next, as ARGoS3's examples do).
void CSession::AddEntity(CEntity& entity) {
  const std::string id = entity.GetId();
  for (const SAdded& a : added_)
    if (a.Wrapper == &entity) THROW_ARGOSEXCEPTION("AddEntity(" << id << "): the entity was added already");
  std::unique_ptr<CEntity> owned(&entity);  // ARGoS3 code made it with new: the space owns it
  if (simulation_.Started()) {
    failed_.push_back(std::move(owned));
    THROW_ARGOSEXCEPTION("AddEntity(" << id
                                      << "): entities are added in the loop functions' Init here, before the first "
                                         "tick; adding one during the run (PreStep, PostStep) is not available in "
                                         "this build: add it in Init and move it out of the way (MoveEntity)");
  }
  std::string type, xml;
  const auto movable = [](const CEmbodiedEntity& b) { return Quoted(b.IsMovable() ? "true" : "false"); };
  if (auto* robot = dynamic_cast<CRobotEntity*>(&entity)) {
    type = robot->GetTypeDescription();
    xml = "<" + type + " id=" + Quoted(id) + ">" + BodyXml(robot->GetInitPosition(), robot->GetInitOrientation()) +
          "<controller config=" + Quoted(robot->GetControllableEntity().GetControllerId()) + "/></" + type + ">";
  } else if (auto* box = dynamic_cast<CBoxEntity*>(&entity)) {
    type = "box";
    xml = "<box id=" + Quoted(id) + " size=" + Quoted(Triple(box->GetSize().GetX(), box->GetSize().GetY(), box->GetSize().GetZ())) +
          " movable=" + movable(box->GetEmbodiedEntity()) + " mass=" + Quoted(Number(box->GetMass())) + ">" +
          BodyXml(box->GetInitPosition(), box->GetInitOrientation()) + "</box>";
  } else if (auto* cylinder = dynamic_cast<CCylinderEntity*>(&entity)) {
    type = "cylinder";
    xml = "<cylinder id=" + Quoted(id) + " radius=" + Quoted(Number(cylinder->GetRadius())) +
          " height=" + Quoted(Number(cylinder->GetHeight())) + " movable=" + movable(cylinder->GetEmbodiedEntity()) +
          " mass=" + Quoted(Number(cylinder->GetMass())) + ">" +
          BodyXml(cylinder->GetInitPosition(), cylinder->GetInitOrientation()) + "</cylinder>";
  } else if (auto* light = dynamic_cast<CLightEntity*>(&entity)) {
    type = "light";
    const CColor c = light->GetColor();
    xml = "<light id=" + Quoted(id) + " color=" +
          Quoted(std::to_string(c.GetRed()) + "," + std::to_string(c.GetGreen()) + "," + std::to_string(c.GetBlue())) +
          " intensity=" + Quoted(Number(light->GetIntensity())) + ">" + BodyXml(light->GetPosition(), CQuaternion()) +
          "</light>";
  } else {
    failed_.push_back(std::move(owned));
    THROW_ARGOSEXCEPTION("AddEntity(" << id << "): entities of type \"" << entity.GetTypeDescription()
                                      << "\" cannot be added here; foot-bots, eye-bots, e-pucks, boxes, cylinders "
                                         "and lights can");
  }
  std::unique_ptr<sw::ConfigDocument> element;
  try {
    element = std::make_unique<sw::ConfigDocument>(
        sw::ConfigDocument::Parse(xml, "the loop functions' AddEntity(" + id + ")"));
    Build(entity, *element);
  } catch (const std::exception& e) {
    failed_.push_back(std::move(owned));
    THROW_ARGOSEXCEPTION("AddEntity(" << id << "): " << e.what());
  }
  Index(entity, type);
  wrappers_.push_back(std::move(owned));
  added_.push_back({&entity, std::move(element)});
}

void CSession::Build(CEntity& wrapper, const sw::ConfigDocument& element) {
  sw::sim::Entity& added = simulation_.AddEntityElement(element.Root(), true);
  wrapper.SetSwarmanoidEntity(&added);
  by_entity_[&added] = &wrapper;
}

// CSimulator::Reset: the simulation's Reset removed what the loop functions added, and their
// Reset (not Init) follows: the entities are built again where they were first added.
void CSession::AddEntitiesAgain() {
  for (SAdded& a : added_) {
    for (auto it = by_entity_.begin(); it != by_entity_.end();)
      it = it->second == a.Wrapper ? by_entity_.erase(it) : std::next(it);
    try {
      Build(*a.Wrapper, *a.Element);
    } catch (const std::exception& e) {
      THROW_ARGOSEXCEPTION("Reset: AddEntity(" << a.Wrapper->GetId() << ") again: " << e.what());
    }
  }
}

void CSession::RemoveEntity(CEntity& entity) {
  THROW_ARGOSEXCEPTION("RemoveEntity(" << entity.GetId()
                                       << "): removing entities is not available in this build; move the entity "
                                          "out of the way (MoveEntity) instead");
}

}  // namespace argos::compat

namespace argos {

CSpace::TMapPerType& CSpace::GetEntitiesByType(const std::string& str_type) {
  return m_mapEntitiesPerTypePerId[str_type];
}

CEntity& CSpace::GetEntity(const std::string& str_id) {
  auto it = m_mapEntitiesPerId.find(str_id);
  if (it == m_mapEntitiesPerId.end()) THROW_ARGOSEXCEPTION("the space has no entity \"" << str_id << "\"");
  return *it->second;
}

CFloorEntity& CSpace::GetFloorEntity() {
  if (!m_pcFloor) THROW_ARGOSEXCEPTION("the arena has no <floor> entity");
  return *m_pcFloor;
}

UInt32 CSpace::GetSimulationClock() const { return static_cast<UInt32>(m_cSession.Simulation().Tick()); }

}  // namespace argos
