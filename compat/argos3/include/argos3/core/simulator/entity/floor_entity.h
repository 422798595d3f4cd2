#pragma once
// CFloorEntity: the arena's floor. With <floor source="loop_functions">, ground sensors ask
// the loop functions' GetFloorColor directly (as in ARGoS3); SetChanged tells drawings to
// repaint it.
#include <argos3/core/simulator/entity/entity.h>
#include <argos3/core/utility/datatypes/color.h>

namespace argos {

class CFloorEntity : public CEntity {
 public:
  explicit CFloorEntity(const std::string& str_id) : CEntity(nullptr, str_id) {}
  std::string GetTypeDescription() const override { return "floor"; }
  // The colour under (x, y) in m, arena frame.
  CColor GetColorAtPoint(Real f_x, Real f_y);
  bool HasChanged() const { return m_bHasChanged; }
  void SetChanged();
  void ClearChanged() { m_bHasChanged = false; }

 private:
  bool m_bHasChanged = true;
};

}  // namespace argos
