#pragma once
// The base of everything ARGoS3 configures from the experiment file.
#include <argos3/core/utility/configuration/argos_configuration.h>

namespace argos {

class CBaseConfigurableResource {
 public:
  virtual ~CBaseConfigurableResource() = default;
  virtual void Init(TConfigurationNode& t_tree) = 0;
  virtual void Reset() = 0;
  virtual void Destroy() = 0;
};

}  // namespace argos
