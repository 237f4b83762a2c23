<!-- Meta-World drawer-open (docs/metaworld-definitions.md): the drawer
     (drawer.xml) on the table, closed; tasks/metaworld/task_ranges.hpp draws where the cabinet
     stands. -->
<scene name="metaworld/drawer-open">
  <include file="sawyer_table.xml"/>
  <include file="drawer.xml"/>
</scene>
