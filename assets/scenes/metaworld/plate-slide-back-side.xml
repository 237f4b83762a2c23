<!-- Meta-World plate-slide-back-side (docs/metaworld-definitions.md): the plate
     and the goal net (plate_slide.xml); the net stands on the -x side, its mouth towards +x; the
     plate starts half in it and slides out along +x. tasks/metaworld/task_ranges.hpp draws the
     goal. -->
<scene name="metaworld/plate-slide-back-side">
  <include file="sawyer_table.xml"/>
  <body name="puck_goal" pos="-0.25 0.6 0" euler="0 0 1.5707963267948966"/>
  <include file="plate_slide.xml"/>
</scene>
