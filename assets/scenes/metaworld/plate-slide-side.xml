<!-- Meta-World plate-slide-side (docs/metaworld-definitions.md): the plate and the
     goal net (plate_slide.xml); the net stands on the -x side, its mouth towards +x, and stays
     there; the plate slides -x into it. tasks/metaworld/task_ranges.hpp draws the goal. -->
<scene name="metaworld/plate-slide-side">
  <include file="sawyer_table.xml"/>
  <body name="puck_goal" pos="-0.3 0.6 0" euler="0 0 1.5707963267948966"/>
  <include file="plate_slide.xml"/>
</scene>
