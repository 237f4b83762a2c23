<!-- Meta-World button-press-topdown (docs/metaworld-definitions.md): the button box
     turned to face up. Its centre is drawn as tasks/metaworld/task_ranges.hpp says; the
     housing's top is at z 0.175. The button slides down by up to 0.06 m (joint range -0.06..0 along
     +z, a weak spring towards springref 0.5 holds it up); its cap, a disc of radius 0.043 m, has
     its top face 0.194 m above the box centre. Site "hole" marks where the cap face sits when fully
     pressed. -->
<scene name="metaworld/button-press-topdown">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="0 0.85 0.115">
    <geom name="housing" type="box" size="0.12 0.085 0.0875" pos="0 0 -0.0275"/>
    <site name="hole" pos="0 0 0.134"/>
    <body name="button" pos="0 0 0" mass="0.01">
      <joint name="button" type="slide" axis="0 0 1" range="-0.06 0" damping="1" stiffness="0.5"
             springref="0.5"/>
      <geom name="rod" type="cylinder" size="0.021 0.0575" pos="0 0 0.1145"/>
      <geom name="cap" type="cylinder" size="0.043 0.011" pos="0 0 0.183"/>
      <site name="button_face" pos="0 0 0.194"/>
    </body>
  </body>
</scene>
