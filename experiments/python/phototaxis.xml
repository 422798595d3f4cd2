<?xml version="1.0"?>
<!-- Phototaxis for the Python examples (docs/python.md): ten foot-bots start in the west half of a
     walled 4 m x 4 m arena and a light stands in the east. Their controller is
     <python_batch_controller>: the swarmanoid.Env drives all of them with one numpy array of wheel
     speeds per tick, from one array of their light and proximity readings. -->
<swarmanoid-configuration>
  <framework>
    <system threads="1"/>
    <experiment length="15" ticks_per_second="10" random_seed="1"/>
  </framework>
  <controllers>
    <python_batch_controller id="batch">
      <actuators>
        <differential_steering implementation="default"/>
      </actuators>
      <sensors>
        <footbot_light implementation="default" range="10" check_occlusions="false"/>
        <footbot_proximity implementation="default"/>
      </sensors>
    </python_batch_controller>
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <box id="wall_n" size="4,0.1,0.5" movable="false"><body position="0,1.95,0"/></box>
    <box id="wall_s" size="4,0.1,0.5" movable="false"><body position="0,-1.95,0"/></box>
    <box id="wall_e" size="0.1,4,0.5" movable="false"><body position="1.95,0,0"/></box>
    <box id="wall_w" size="0.1,4,0.5" movable="false"><body position="-1.95,0,0"/></box>
    <light id="light" color="yellow" intensity="1"><body position="1.5,0,0.5"/></light>
    <distribute>
      <position method="uniform" min="-1.7,-1.7,0" max="-0.5,1.7,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="10" max_trials="100">
        <foot-bot id="fb"><controller config="batch"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>
