<!-- Meta-World drawer-close (docs/metaworld-definitions.md): the drawer
     (drawer.xml) on the table; the task pulls it out by 0.15 m on every reset, and
     tasks/metaworld/task_ranges.hpp draws where the cabinet stands. -->
<scene name="metaworld/drawer-close">
  <include file="sawyer_table.xml"/>
  <include file="drawer.xml"/>
</scene>
