<?xml version="1.0"?>
<!-- 81: a Lua script looping inside pcall, forever -->
<swarmanoid-configuration>
  <framework>
    <system threads="1"/>
    <experiment length="10" ticks_per_second="10" random_seed="1"/>
  </framework>
  <controllers>
    <lua_controller id="fdc" script="scripts/limits.lua">
      <actuators><differential_steering/><leds/></actuators>
      <sensors><footbot_proximity/></sensors>
      <params case="pcall_loop" when="load"/>
    </lua_controller>
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <box id="wall_n" size="4,0.1,0.5" movable="false"><body position="0,1.95,0" orientation="0,0,0"/></box>
    <box id="wall_s" size="4,0.1,0.5" movable="false"><body position="0,-1.95,0" orientation="0,0,0"/></box>
    <cylinder id="pillar" radius="0.2" height="0.5" movable="false"><body position="1,1,0" orientation="0,0,0"/></cylinder>
    <light id="lamp" color="yellow" intensity="1"><body position="-1,1,0.5"/></light>
    <foot-bot id="fb0"><body position="0,0,0" orientation="90,0,0"/><controller config="fdc"/></foot-bot>
    <distribute>
      <position method="uniform" min="-1.5,-1.5,0" max="1.5,1.5,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="5" max_trials="100" base_num="1">
        <foot-bot id="fb"><controller config="fdc"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines>
    <kinematics2d id="k2d"/>
  </physics_engines>
</swarmanoid-configuration>
