<mujoco>
  <!-- The lifted pedestal of the paper's second take-off experiment (SIV-A, CEA "take-off on a
       lifted pedestal": lifting the elevons away from the ground removes most of the pitch
       error). A scene piece included once by hong_he.xml. Static (a world geom), so it costs
       nothing when the aircraft is elsewhere; placed 3 m from the take-off spot so the
       aircraft never touches it unless a scenario starts it there.

       Size: the paper gives none. Height 0.30 m (estimate: a lab stool/box that puts the
       elevons ~0.35 m = ~0.9 prop diameters above the floor, where the ground's distortion of
       the propwash is small). Footprint 1.0 m (y) x 0.5 m (x) instead of 0.4 x 0.4: the
       landing-gear feet are 0.80 m apart along the span (world y in the standing pose) and
       0.24 m along x, so a 0.4 m square could not carry them.

       To start on it: airframe pos = (3, 0, 0.30 + 0.34) with the standing quat (0 1 0 0);
       0.34 m = gear foot bottom below the centre of mass (hong_he.xml). -->
  <worldbody>
    <geom name="pedestal" type="box" pos="3 0 0.15" size="0.25 0.5 0.15" contype="1" conaffinity="1"
          friction="0.8 0.005 0.0001" rgba=".45 .38 .3 1" group="0"/>
  </worldbody>
</mujoco>
