#pragma once
// Media: what robots emit for others to perceive (LED light, range-and-bearing messages), kept
// apart from the bodies so that a camera or a receiver looks only at what is within its range.
// A medium is a plugin (SWARMANOID_REGISTER_MEDIUM in simulator/plugin_kinds.h), declared in
// <media> by its registered name (<led id="leds"/>, <range_and_bearing id="rab"/>), built once
// every entity is in the space, and refreshed in the update phase of every tick, after the
// poses are final: sensors in the next sense phase see the world as it was at the end of the
// tick. The core registers "led" and "range_and_bearing"; a plugin library may add others.
#include <string>

#include "common/configuration/config_node.h"
#include "common/plugin/plugin.h"

namespace swarmanoid::sim {

class Entity;
class Simulation;

class Medium : public Plugin {
 public:
  ~Medium() override;
  // The name it is registered under ("led", "range_and_bearing"): its element in <media>, and
  // what devices ask FindMediumFor for.
  virtual const char* Kind() const = 0;
  // Reads the medium's element once every entity is in the space (before the robots' devices
  // are attached).
  virtual void Init(const ConfigNode& xml, Simulation& simulation) = 0;
  // The update phase (and once before the first tick). Runs alone: no sensor reads meanwhile.
  virtual void Update() = 0;
  // An entity added after Init, before the run starts (a loop functions' Init adding robots).
  virtual void EntityAdded(const Entity& entity) { (void)entity; }

  const std::string& Id() const { return id_; }
  void SetId(std::string id) { id_ = std::move(id); }

 private:
  std::string id_;
};

// The medium of `kind` a device uses: the one its `medium` attribute names, or the only medium
// of that kind when the attribute is left out. A ConfigError on the device's element otherwise.
Medium& FindMediumFor(Simulation& simulation, const ConfigNode& device_xml, const std::string& kind);

}  // namespace swarmanoid::sim
