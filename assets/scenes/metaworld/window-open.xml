<!-- Meta-World window-open (docs/metaworld-definitions.md): the sliding window
     (window.xml) on the table; tasks/metaworld/task_ranges.hpp draws where it stands. -->
<scene name="metaworld/window-open">
  <include file="sawyer_table.xml"/>
  <include file="window.xml"/>
</scene>
