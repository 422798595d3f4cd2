// What a library built against the ARGoS3 headers registers: each ARGoS3 controller and loop
// functions class as a swarmanoid plugin of its kind and label, hosted by the layer's adapters.
#include <argos3/core/utility/plugins/factory.h>

#include "common/plugin/plugin.h"
#include "compat/argos3/controller_adapter.h"
#include "compat/argos3/loop_functions_adapter.h"

static_assert(ARGOS_SWARMANOID_PLUGIN_ABI == swarmanoid::kPluginAbiVersion,
              "argos3/core/config.h must carry swarmanoid's plugin ABI version");

namespace argos::compat {

void RegisterLibrary(swarmanoid::PluginRegistrar& registrar, const std::vector<SRegistration>& entries) {
  for (const SRegistration& entry : entries) {
    swarmanoid::PluginInfo info;
    info.name = entry.Label;
    info.author = "ARGoS3 code";
    // ARGoS3 code reads its own parameters: the loader does not check them.
    info.open_parameters = true;
    if (entry.Kind == EPluginKind::CONTROLLER) {
      info.kind = "controller";
      info.short_description = std::string("ARGoS3 controller ") + entry.ClassName;
      registrar.Add(std::move(info), [entry] { return std::unique_ptr<swarmanoid::Plugin>(new ControllerAdapter(entry)); });
    } else {
      info.kind = "loop_functions";
      info.short_description = std::string("ARGoS3 loop functions ") + entry.ClassName;
      registrar.Add(std::move(info),
                    [entry] { return std::unique_ptr<swarmanoid::Plugin>(new LoopFunctionsAdapter(entry)); });
    }
  }
}

}  // namespace argos::compat
