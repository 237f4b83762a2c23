<!-- Meta-World's coffee machine and mug (docs/metaworld-definitions.md), for the
     coffee tasks. Body "coffee_machine" (its origin on the table under the machine's centre) is
     re-placed per episode as tasks/metaworld/task_ranges.hpp says. The machine is Meta-World's
     collision boxes: a base 0.2 m wide (x) and 0.196 m deep up to z 0.23, the upper body on it
     up to z 0.37, and in front of that a head (y -0.183..-0.083) with a square opening
     0.076 m wide and 0.068 m tall round the button at z 0.3; under the head a spout (a cylinder
     of radius 0.016 m at y -0.141 down to z 0.111). The button (body "button", 0.1 kg) is a
     cylinder along y, radius 0.032 m, 0.06 m long, whose face is 0.22 m in front of the
     machine's centre at z 0.3; it slides into the machine along +y, joint "button", range
     0..0.03, damping 1, no spring. Site "button_face" is the middle of its face, site "hole"
     where that face is at full travel. The mug (body "mug", a free body, origin at its bottom
     centre) is a cylinder of radius 0.028 m and 0.066 m tall (0.1 kg) with a small handle
     towards +x (10 g); coffee-button puts it under the spout, coffee-push and coffee-pull move it
     and report site "mug_com", its centre of mass. -->
<scene name="metaworld/coffee_machine">
  <body name="coffee_machine" pos="0 0.9 0">
    <geom name="base" type="box" size="0.1 0.098 0.115" pos="0 0 0.115"/>
    <geom name="upper" type="box" size="0.1 0.098 0.07" pos="0 0 0.3"/>
    <geom name="head_left" type="box" size="0.031 0.05 0.035" pos="-0.069 -0.133 0.3"/>
    <geom name="head_right" type="box" size="0.031 0.05 0.035" pos="0.069 -0.133 0.3"/>
    <geom name="head_top" type="box" size="0.1 0.05 0.018" pos="0 -0.133 0.352"/>
    <geom name="head_bottom" type="box" size="0.1 0.05 0.018" pos="0 -0.133 0.248"/>
    <geom name="spout_neck" type="cylinder" size="0.009 0.018" pos="0 -0.109 0.135"
          euler="1.5707963 0 0"/>
    <geom name="spout" type="cylinder" size="0.016 0.041" pos="0 -0.141 0.152"/>
    <site name="hole" pos="0 -0.19 0.3"/>
    <body name="button" pos="0 0 0" mass="0.1">
      <joint name="button" type="slide" axis="0 1 0" range="0 0.03" damping="1"/>
      <geom name="button" type="cylinder" size="0.032 0.03" pos="0 -0.19 0.3"
            euler="1.5707963 0 0"/>
      <site name="button_face" pos="0 -0.22 0.3"/>
    </body>
  </body>
  <body name="mug" pos="0 0.68 0" mass="0.11">
    <joint type="free"/>
    <geom name="cup" type="cylinder" size="0.028 0.033" pos="0 0 0.035"/>
    <geom name="mug_handle" type="cylinder" size="0.02 0.005" pos="0.034 0 0.042"
          euler="1.5707963 0 0"/>
    <site name="mug_com" pos="0.0031 0 0.0356"/>
  </body>
</scene>
