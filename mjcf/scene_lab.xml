<mujoco>
  <!-- The indoor flight lab (paper SIV: hover point ~1 m above the floor, a video camera a few
       metres away). A scene piece, included ONCE by hong_he.xml at its top level (MJCF allows
       a file to be included only once; an included file may carry its own <asset> and
       <worldbody> sections, which MuJoCo 2.2.2 merges into the including model).
       Why the aircraft includes the lab and not the other way round: hong_he.xml must open
       standalone in mujoco-simulate and stand on a floor for the C++ code, and one top-level
       file = one aircraft + its world for scenarios and overlays (docs/airframe.md, "Scene").

       World frame: MuJoCo's, z up. The take-off spot is the world origin; the hover point
       of the paper's experiments is (0, 0, 1). The pedestal (pedestal.xml) stands at x = 3 m. -->
  <asset>
    <!-- Neutral grey checker, 0.5 m squares with thin edge marks: a scale reference in
         renders, no skybox (background stays the renderer's clear colour). -->
    <texture name="lab_floor" type="2d" builtin="checker" width="512" height="512"
             rgb1=".42 .44 .46" rgb2=".34 .36 .38" mark="edge" markrgb=".55 .57 .6"/>
    <material name="lab_floor" texture="lab_floor" texrepeat="1 1" texuniform="true" reflectance="0.05"/>
  </asset>

  <worldbody>
    <!-- Lab floor, 10 m x 10 m. The only world geom the landing gear collides with besides the
         pedestal (contype/conaffinity 1; every airframe geom except the gear feet has 0). -->
    <geom name="floor" type="plane" size="5 5 0.05" material="lab_floor" contype="1" conaffinity="1"
          friction="0.8 0.005 0.0001" group="0"/>

    <!-- Ceiling lights: a shadow-casting key light over the hover point and a soft fill. -->
    <light name="key" pos="0.5 -1.0 4.0" dir="-0.1 0.25 -1" directional="false" castshadow="true"
           diffuse=".75 .75 .75" specular=".2 .2 .2" attenuation="1 0 0" cutoff="60" exponent="2"/>
    <light name="fill" pos="-2 2 3.5" dir="0.4 -0.4 -1" directional="true" castshadow="false"
           diffuse=".35 .35 .38" specular="0 0 0"/>

    <!-- "lab": like the paper's video camera, ~4 m from the hover point (0,0,1), 1.5 m high,
         oblique on the wing's -x face. xyaxes = (right, up) of the image, computed for a
         camera at (-3.2,-2.4,1.5) looking at (0,0,1). -->
    <camera name="lab" mode="fixed" pos="-3.2 -2.4 1.5" xyaxes="0.6 -0.8 0 0.0992 0.0744 0.9923" fovy="45"/>
    <!-- "side": 4 m out on +y, at hover height, looking along -y: sees the aircraft edge-on
         (x-z profile: canard, rotors, gear spread along x, pitch attitude). -->
    <camera name="side" mode="fixed" pos="0 4 1" xyaxes="-1 0 0 0 0 1" fovy="45"/>
  </worldbody>
</mujoco>
