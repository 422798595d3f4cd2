#pragma once
// CEmbodiedEntity: an entity's body. Its origin anchor is the centre of the body's base,
// in the arena frame, as the space has it now (read fresh on every call).
#include <string>

#include <argos3/core/simulator/entity/entity.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {

struct SAnchor {
  SAnchor() = default;
  SAnchor(const std::string& str_id, UInt32 un_index) : Id(str_id), Index(un_index) {}
  std::string Id = "origin";
  UInt32 Index = 0;
  CVector3 OffsetPosition;
  CQuaternion OffsetOrientation;
  CVector3 Position;
  CQuaternion Orientation;
  bool InUse = true;
};

class CEmbodiedEntity : public CEntity {
 public:
  CEmbodiedEntity(CComposableEntity* pc_parent, const std::string& str_id, bool b_movable)
      : CEntity(pc_parent, str_id), m_bMovable(b_movable) {}
  std::string GetTypeDescription() const override { return "body"; }

  const SAnchor& GetOriginAnchor() const;
  SAnchor& GetOriginAnchor();
  bool IsMovable() const { return m_bMovable; }
  void SetMovable(bool b_movable) { m_bMovable = b_movable; }
  // Moves the body if it overlaps nothing there (c_position: its base's centre); false and
  // unmoved otherwise. With b_check_only, only says whether it could.
  bool MoveTo(const CVector3& c_position, const CQuaternion& c_orientation, bool b_check_only = false,
              bool b_ignore_collisions = false);
  // Whether the body overlaps another body now.
  bool IsCollidingWithSomething() const;

 private:
  friend class CLoopFunctions;
  bool m_bMovable;
  mutable SAnchor m_sOriginAnchor;
};

}  // namespace argos
