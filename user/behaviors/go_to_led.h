#pragma once
// GoToLED: drive towards the closest blob of one colour (thesis §5.2.3). The blob's vector
// (distance along its angle) is filtered, since there can be noise (FilterVector, recency alpha
// in (0, 1) over `window` ticks), and the wheels follow the filtered direction at `speed`
// (SetWheelsSpeedFromVector, no reverse); filter="false" follows the raw vector instead. It
// writes no wheels when no blob of that colour is seen.
// It keeps its camera enabled (cameras start off), so blobs appear from its second tick on.
// After each step it reports whether it saw one, and that blob's distance and direction.
//
// Parameters (prefix "go_to_led"): color (unless fixed by the constructor), camera
// (omnidirectional | ceiling: the foot-bot's colored_blob_omnidirectional_camera or its upward
// colored_blob_perspective_camera), speed (cm/s), filter (true), alpha (0.5), window (ticks, 5).
#include <optional>
#include <string>

#include "user/behaviors/filter_vector.h"
#include "user/behaviors/footbot_behavior.h"

namespace swarmanoid::behaviors {

class GoToLED : public PrefixedBehavior {
 public:
  enum class Camera { kOmnidirectional, kCeiling };
  struct Params {
    Color color = Color::Red();
    Camera camera = Camera::kOmnidirectional;
    double speed_cm_s = 10.0;  // cm/s
    bool filter = true;        // filter the blob's vector (FilterVector)
    double alpha = 0.5;        // filter recency factor, in (0, 1)
    std::size_t window = 5;    // filter window, ticks
  };

  // With `fixed_color` the colour is not a parameter (a composite chooses it).
  explicit GoToLED(std::string prefix = "go_to_led", std::optional<Color> fixed_color = {},
                   std::string name = "go_to_led");

  void Init(const ConfigNode& params) override;
  void Step(CCI_FootBotState& state) override;
  void Reset() override;
  std::vector<ParameterSpec> Parameters() const override;

  void SetParams(const Params& params);
  const Params& GetParams() const { return params_; }
  // A composite changes the colour at run time (a chain's next LED): the filter forgets the
  // old colour's blobs.
  void SetColor(Color color);
  FilterVector& Filter() { return filter_; }

  bool BlobSeen() const { return seen_; }
  double BlobDistance() const { return distance_m_; }        // metres; meaningful when seen
  math::Radians BlobDirection() const { return direction_; }  // robot frame, CCW from the front
  // blob_seen, blob_distance (m), blob_direction (rad).
  void Report(BehaviorReport& report) const override;

 private:
  Params params_;
  std::optional<Color> fixed_color_;
  FilterVector filter_;
  bool seen_ = false;
  double distance_m_ = 0.0;
  math::Radians direction_;
};

}  // namespace swarmanoid::behaviors
