// <webview port="8080"/>: an experiment that asks to be watched in the browser. The element is
// read by the front end that serves the page (`swarmanoid run` starts the viewer's server on
// that port, docs/viewer.md); as a visualization it draws nothing itself, so that front ends
// without a server (batch runs, render) run the file unchanged. ARGoS's <qt-opengl> is the
// same request, mapped here with a note.
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins {
namespace {

class WebviewVisualization final : public sim::Visualization {
 public:
  void Init(const ConfigNode&, sim::Simulation&) override {}
  void Render(std::uint64_t) override {}
};

class QtOpenGlVisualization final : public sim::Visualization {
 public:
  void Init(const ConfigNode&, sim::Simulation&) override {}
  void Render(std::uint64_t) override {}
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_VISUALIZATION(
    swarmanoid::plugins::WebviewVisualization,
    {.name = "webview",
     .short_description = "Watch and steer the run in a browser (swarmanoid run serves the page)",
     .long_description = "swarmanoid run serves the viewer on 127.0.0.1:PORT (the command line's --serve wins); "
                         "other front ends ignore it. See docs/viewer.md.",
     .author = "swarmanoid",
     .parameters = {{"port", "int", "8080", "", "TCP port of the viewer on 127.0.0.1 (0: any free port)"}}})
SWARMANOID_REGISTER_VISUALIZATION(
    swarmanoid::plugins::QtOpenGlVisualization,
    {.name = "qt-opengl",
     .short_description = "ARGoS's interactive window: served as the browser viewer (webview) instead",
     .author = "swarmanoid",
     .open_parameters = true})
