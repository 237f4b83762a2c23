<!-- Meta-World plate-slide (docs/metaworld-definitions.md): the plate and the goal
     net (plate_slide.xml); the plate starts in front of the net and slides +y into it; the task
     puts the net at the goal on every reset. tasks/metaworld/task_ranges.hpp draws the goal. -->
<scene name="metaworld/plate-slide">
  <include file="sawyer_table.xml"/>
  <body name="puck_goal" pos="0 0.85 0"/>
  <include file="plate_slide.xml"/>
</scene>
