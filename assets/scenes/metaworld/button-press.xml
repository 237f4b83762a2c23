<!-- Meta-World button-press (docs/metaworld-definitions.md): a button box on the
     table, the button facing the robot (-y). The box's centre is drawn
     as tasks/metaworld/task_ranges.hpp says. The button slides along +y into the box by up
     to 0.06 m (joint range -0.06..0 along -y, a weak spring towards springref 0.5 holds it out).
     Its cap, a disc of radius 0.043 m, faces the robot 0.194 m in front of the box centre; site
     "hole" marks where the cap face sits when the button is fully pressed. -->
<scene name="metaworld/button-press">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="0 0.9 0.115">
    <geom name="housing" type="box" size="0.12 0.087 0.115" pos="0 0.027 0"/>
    <site name="hole" pos="0 -0.134 0"/>
    <body name="button" pos="0 0 0" mass="0.01">
      <joint name="button" type="slide" axis="0 -1 0" range="-0.06 0" damping="1" stiffness="0.5"
             springref="0.5"/>
      <geom name="rod" type="cylinder" size="0.021 0.0575" pos="0 -0.1145 0" euler="1.5707963 0 0"/>
      <geom name="cap" type="cylinder" size="0.043 0.011" pos="0 -0.183 0" euler="1.5707963 0 0"/>
      <site name="button_face" pos="0 -0.194 0"/>
    </body>
  </body>
</scene>
