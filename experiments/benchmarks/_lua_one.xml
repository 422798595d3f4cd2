<?xml version="1.0"?>
<!-- The diffusion benchmark: N foot-bots at ~1 robot/m2 in a square arena with walls and four
     pillars, 10 ticks per second, no output. scripts/bench sets N and the arena's side with
     --set; as written it holds N = 1000 in a 32 m x 32 m arena. -->
<swarmanoid-configuration>
  <framework>
    <system threads="1"/>
    <experiment length="10" ticks_per_second="10" random_seed="1"/>
  </framework>
  <controllers>
    <lua_controller id="fdc" script="/tmp/one.lua">
      <actuators><differential_steering/><leds/></actuators>
      <sensors><footbot_proximity/></sensors>
      <params/>
    </lua_controller>
  </controllers>
  <arena size="32,32,1" center="0,0,0.5">
    <box id="wall_n" size="32,0.1,0.5"><body position="0,15.95,0"/></box>
    <box id="wall_s" size="32,0.1,0.5"><body position="0,-15.95,0"/></box>
    <box id="wall_e" size="0.1,32,0.5"><body position="15.95,0,0"/></box>
    <box id="wall_w" size="0.1,32,0.5"><body position="-15.95,0,0"/></box>
    <cylinder id="p1" radius="0.3" height="0.5"><body position="8,8,0"/></cylinder>
    <cylinder id="p2" radius="0.3" height="0.5"><body position="-8,8,0"/></cylinder>
    <cylinder id="p3" radius="0.3" height="0.5"><body position="8,-8,0"/></cylinder>
    <cylinder id="p4" radius="0.3" height="0.5"><body position="-8,-8,0"/></cylinder>
    <distribute>
      <position method="uniform" min="-15.7,-15.7,0" max="15.7,15.7,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="1000" max_trials="1000">
        <foot-bot id="fb"><controller config="fdc"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>
