<!-- The round nut and the peg that assembly and disassemble share (docs/metaworld-definitions.md);
     the tasks place both per episode (tasks/metaworld/task_ranges.hpp). The nut
     (body "RoundNut", 0.05 kg at uniform density) is a ring of 8 capsules of radius 0.019 m whose
     axes form an octagon 0.048 m from its centre (site "RoundNut") at the sides' middles, so its
     hole (0.029 m in radius) fits over the peg (radius 0.02 m); its handle is a bar along +x from
     the ring, 0.1 m long (x 0.06..0.16), 0.02 m thick in y and 0.03 m high, with site
     "RoundNut-8" on it 0.13 m from the centre, where the claws (closing along y) grip it. The peg
     (body "peg") is a cylinder of radius 0.02 m standing 0.1 m tall; its top is site "pegTop". -->
<scene name="metaworld/nut_and_peg">
  <body name="peg" pos="0 0.8 0">
    <geom name="peg" type="cylinder" size="0.02 0.05" pos="0 0 0.05"/>
    <site name="pegTop" pos="0 0 0.1"/>
  </body>
  <body name="RoundNut" pos="0 0.6 0.019" mass="0.05">
    <joint type="free"/>
    <geom name="ring0" type="capsule" size="0.019 0.0199" pos="0.0443 0.0184 0" euler="1.5707963 0 0.39270"/>
    <geom name="ring1" type="capsule" size="0.019 0.0199" pos="0.0184 0.0443 0" euler="1.5707963 0 1.17810"/>
    <geom name="ring2" type="capsule" size="0.019 0.0199" pos="-0.0184 0.0443 0" euler="1.5707963 0 1.96350"/>
    <geom name="ring3" type="capsule" size="0.019 0.0199" pos="-0.0443 0.0184 0" euler="1.5707963 0 2.74889"/>
    <geom name="ring4" type="capsule" size="0.019 0.0199" pos="-0.0443 -0.0184 0" euler="1.5707963 0 3.53429"/>
    <geom name="ring5" type="capsule" size="0.019 0.0199" pos="-0.0184 -0.0443 0" euler="1.5707963 0 4.31969"/>
    <geom name="ring6" type="capsule" size="0.019 0.0199" pos="0.0184 -0.0443 0" euler="1.5707963 0 5.10509"/>
    <geom name="ring7" type="capsule" size="0.019 0.0199" pos="0.0443 -0.0184 0" euler="1.5707963 0 5.89049"/>
    <geom name="handle" type="box" size="0.05 0.01 0.015" pos="0.11 0 0"/>
    <site name="RoundNut" pos="0 0 0"/>
    <site name="RoundNut-8" pos="0.13 0 0"/>
  </body>
</scene>
