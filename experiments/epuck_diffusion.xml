<?xml version="1.0"?>
<!-- Diffusion for e-pucks: 15 e-pucks in a 1.5 m square pen with two pillars go straight and
     turn away from what their infrared sensors see. The controller is a behavior controller on
     the e-puck's robot state (user/controllers/epuck_diffusion_bt/) whose state machine shows on
     the LED ring: green while diffusing, red while avoiding. -->
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="60" ticks_per_second="10" random_seed="11"/>
  </framework>
  <controllers>
    <epuck_diffusion_bt_controller id="edc" library="libepuck_diffusion_bt">
      <actuators>
        <differential_steering implementation="default"/>
        <leds implementation="default"/>
      </actuators>
      <sensors>
        <epuck_proximity implementation="default" noise_level="0.0"/>
      </sensors>
      <params velocity="5" delta="0.1"/>
    </epuck_diffusion_bt_controller>
  </controllers>
  <arena size="1.6,1.6,0.5" center="0,0,0.25">
    <box id="wall_n" size="1.5,0.05,0.1" movable="false"><body position="0,0.725,0" orientation="0,0,0"/></box>
    <box id="wall_s" size="1.5,0.05,0.1" movable="false"><body position="0,-0.725,0" orientation="0,0,0"/></box>
    <box id="wall_e" size="0.05,1.5,0.1" movable="false"><body position="0.725,0,0" orientation="0,0,0"/></box>
    <box id="wall_w" size="0.05,1.5,0.1" movable="false"><body position="-0.725,0,0" orientation="0,0,0"/></box>
    <cylinder id="c1" radius="0.06" height="0.1" movable="false"><body position="0.3,0.3,0" orientation="0,0,0"/></cylinder>
    <cylinder id="c2" radius="0.06" height="0.1" movable="false"><body position="-0.3,-0.3,0" orientation="0,0,0"/></cylinder>
    <e-puck id="ep0"><body position="0,0,0" orientation="90,0,0"/><controller config="edc"/></e-puck>
    <distribute>
      <position method="uniform" min="-0.6,-0.6,0" max="0.6,0.6,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="14" max_trials="100" base_num="1">
        <e-puck id="ep"><controller config="edc"/></e-puck>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <media><led id="leds"/></media>
  <visualization><text file="epuck_diffusion.csv" period="10" robots_only="true"
                       states_file="epuck_diffusion_states.csv"/></visualization>
</swarmanoid-configuration>
