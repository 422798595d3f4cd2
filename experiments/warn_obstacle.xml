<?xml version="1.0"?>
<!-- The example of docs/behaviors.md: diffusion whose LEDs turn red while an obstacle is close
     (user/controllers/warn_obstacle/). Outputs: output/warn_obstacle/poses.csv, LEDs per tick. -->
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="30" ticks_per_second="10" random_seed="7"/>
  </framework>
  <controllers>
    <warn_obstacle_controller id="woc" library="libwarn_obstacle">
      <actuators>
        <differential_steering implementation="default"/>
        <leds implementation="default"/>
      </actuators>
      <sensors>
        <footbot_proximity implementation="default" noise_level="0.0"/>
      </sensors>
      <params/>  <!-- warn_obstacle_threshold="0.05" by default -->
    </warn_obstacle_controller>
  </controllers>
  <arena size="6,6,1" center="0,0,0.5">
    <box id="wall_n" size="6,0.1,0.5" movable="false"><body position="0,2.95,0" orientation="0,0,0"/></box>
    <box id="wall_s" size="6,0.1,0.5" movable="false"><body position="0,-2.95,0" orientation="0,0,0"/></box>
    <box id="wall_e" size="0.1,6,0.5" movable="false"><body position="2.95,0,0" orientation="0,0,0"/></box>
    <box id="wall_w" size="0.1,6,0.5" movable="false"><body position="-2.95,0,0" orientation="0,0,0"/></box>
    <cylinder id="c1" radius="0.2" height="0.5" movable="false"><body position="1,1,0" orientation="0,0,0"/></cylinder>
    <cylinder id="c2" radius="0.2" height="0.5" movable="false"><body position="-1,-1,0" orientation="0,0,0"/></cylinder>
    <foot-bot id="fb0"><body position="0,0,0" orientation="90,0,0"/><controller config="woc"/></foot-bot>
    <distribute>
      <position method="uniform" min="-2.5,-2.5,0" max="2.5,2.5,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="20" max_trials="100" base_num="1">
        <foot-bot id="fb"><controller config="woc"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <media><led id="leds"/></media>
  <visualization><text file="poses.csv" period="1"/></visualization>
</swarmanoid-configuration>
