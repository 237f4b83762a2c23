<!-- Meta-World handle-press-side (docs/metaworld-definitions.md): the handle press
     (handle.xml) turned +90 degrees about z, on the table's -x side with its handle pointing +x;
     tasks/metaworld/task_ranges.hpp draws where it stands. -->
<scene name="metaworld/handle-press-side">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="-0.3 0.7 0" euler="0 0 1.5707963267948966"/>
  <include file="handle.xml"/>
</scene>
