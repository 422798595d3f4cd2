<?xml version="1.0"?>
<!-- The main demo (experiments/diffusion.xml: 21 foot-bots wander among walls and pillars), filmed
     off-screen by the osmesa visualization: every 50 ticks, a frame of the whole arena and one
     from a camera that follows fb0, with ids and trails. Frames go to frames/overview/ and
     frames/fb0/ in the output folder (output/render_demo/ by default); add video="diffusion.mp4" to <osmesa> to get videos
     when ffmpeg is installed. -->
<swarmanoid-configuration>
  <framework>
    <system threads="2"/>
    <experiment length="60" ticks_per_second="10" random_seed="7"/>
  </framework>
  <controllers>
    <footbot_diffusion_controller id="fdc" library="libfootbot_diffusion">
      <actuators>
        <differential_steering implementation="default"/>
        <leds implementation="default"/>
      </actuators>
      <sensors>
        <footbot_proximity implementation="default" noise_level="0.0"/>
      </sensors>
      <params alpha="7.5" delta="0.1" velocity="5"/>
    </footbot_diffusion_controller>
  </controllers>
  <arena size="6,6,1" center="0,0,0.5">
    <box id="wall_n" size="6,0.1,0.5" movable="false"><body position="0,2.95,0" orientation="0,0,0"/></box>
    <box id="wall_s" size="6,0.1,0.5" movable="false"><body position="0,-2.95,0" orientation="0,0,0"/></box>
    <box id="wall_e" size="0.1,6,0.5" movable="false"><body position="2.95,0,0" orientation="0,0,0"/></box>
    <box id="wall_w" size="0.1,6,0.5" movable="false"><body position="-2.95,0,0" orientation="0,0,0"/></box>
    <cylinder id="c1" radius="0.2" height="0.5" movable="false"><body position="1,1,0" orientation="0,0,0"/></cylinder>
    <cylinder id="c2" radius="0.2" height="0.5" movable="false"><body position="-1,-1,0" orientation="0,0,0"/></cylinder>
    <foot-bot id="fb0"><body position="0,0,0" orientation="90,0,0"/><controller config="fdc"/></foot-bot>
    <distribute>
      <position method="uniform" min="-2.5,-2.5,0" max="2.5,2.5,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="20" max_trials="100" base_num="1">
        <foot-bot id="fb"><controller config="fdc"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <media><led id="leds"/></media>
  <visualization>
    <osmesa width="1280" height="720" period="50" directory="frames" prefix="frame_">
      <camera id="overview"/>
      <!-- 0.9 m behind and 0.8 m above fb0 (offsets from the robot), looking at it. -->
      <camera id="fb0" follow="fb0" position="0,-0.9,0.8" look_at="0,0,0.05" fov="50"/>
      <overlays ids="true" trails="150"/>
    </osmesa>
  </visualization>
</swarmanoid-configuration>
