#pragma once
// Builds a Simulation from an experiment file (ARGoS-style layout):
//   <swarmanoid-configuration>   (or <argos-configuration>)
//     <framework> <system threads/> <experiment length ticks_per_second random_seed/> </framework>
//     <controllers> <TYPE id library> <actuators/> <sensors/> <params/> </TYPE>... </controllers>
//     <loop_functions library label/>                       (optional)
//     <arena size center> entities and <distribute> blocks </arena>
//     <physics_engines> <TYPE id .../>... </physics_engines>
//     <media> ... </media>                                  (optional)
//     <visualization> <TYPE .../> </visualization>          (optional; none by default)
// Every fault is a ConfigError naming the file, line, element and attribute. The loader
// (Simulation::Load, experiment_loader.cpp) builds the simulation through its public build API
// (simulation.h), as a test or a front end building one in code does.
