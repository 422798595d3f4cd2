#pragma once
// swarmanoid's ARGoS3 compatibility layer: the headers ARGoS3 projects include, in namespace
// argos, with ARGoS3's class and method names, mapped onto swarmanoid's control interface,
// loader and Simulation. find_package(ARGoS) looks for this file.
//
// ARGoS3 builds for the simulator with double precision; so does this layer.
#define ARGOS_USE_DOUBLE
#define ARGOS_BUILD_FOR_SIMULATOR
#define ARGOS_BUILD_FOR "simulator"
#define ARGOS_VERSION "3.0.0-swarmanoid"
// The layer itself, for code that wants to know where it runs.
#define ARGOS_SWARMANOID_COMPAT 1
// The plugin ABI the libraries built against these headers carry (swarmanoid's
// kPluginAbiVersion; the layer's build checks that both agree).
#define ARGOS_SWARMANOID_PLUGIN_ABI 3
