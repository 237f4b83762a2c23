<!-- Meta-World plate-slide-back (docs/metaworld-definitions.md): the plate and the
     goal net (plate_slide.xml); the plate starts half in the net, which stays where it is, and
     slides back out along -y. tasks/metaworld/task_ranges.hpp draws the goal. -->
<scene name="metaworld/plate-slide-back">
  <include file="sawyer_table.xml"/>
  <body name="puck_goal" pos="0 0.85 0"/>
  <include file="plate_slide.xml"/>
</scene>
