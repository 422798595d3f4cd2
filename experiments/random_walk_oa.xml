<?xml version="1.0"?>
<!-- Random walk with obstacle avoidance from the behavior repository (footbot_diffusion_bt):
     20 foot-bots start packed in the middle of a walled 5 m x 5 m arena with four pillars and
     spread out without ever touching a wall, a pillar or each other for long. -->
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="120" ticks_per_second="10" random_seed="5"/>
  </framework>
  <controllers>
    <footbot_diffusion_bt_controller id="rwoa" library="libfootbot_diffusion_bt">
      <actuators><differential_steering/><leds/></actuators>
      <sensors><footbot_proximity/></sensors>
      <params random_walk_min_speed="5" random_walk_max_speed="10"
              obstacle_avoidance_method="vector" obstacle_avoidance_threshold="0.1"/>
    </footbot_diffusion_bt_controller>
  </controllers>
  <arena size="5,5,1" center="0,0,0.5">
    <box id="wall_n" size="5,0.1,0.5"><body position="0,2.45,0"/></box>
    <box id="wall_s" size="5,0.1,0.5"><body position="0,-2.45,0"/></box>
    <box id="wall_e" size="0.1,5,0.5"><body position="2.45,0,0"/></box>
    <box id="wall_w" size="0.1,5,0.5"><body position="-2.45,0,0"/></box>
    <cylinder id="p1" radius="0.15" height="0.5"><body position="1.2,1.2,0"/></cylinder>
    <cylinder id="p2" radius="0.15" height="0.5"><body position="-1.2,1.2,0"/></cylinder>
    <cylinder id="p3" radius="0.15" height="0.5"><body position="1.2,-1.2,0"/></cylinder>
    <cylinder id="p4" radius="0.15" height="0.5"><body position="-1.2,-1.2,0"/></cylinder>
    <distribute>
      <position method="grid" center="0,0,0" distances="0.25,0.25,1" layout="5,4,1"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="20" max_trials="10">
        <foot-bot id="fb"><controller config="rwoa"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file="random_walk_oa.csv" period="10" robots_only="true"/></visualization>
</swarmanoid-configuration>
