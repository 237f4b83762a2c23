<!-- Meta-World window-close (docs/metaworld-definitions.md): the sliding window
     (window.xml) on the table; tasks/metaworld/task_ranges.hpp draws where it stands. -->
<scene name="metaworld/window-close">
  <include file="sawyer_table.xml"/>
  <include file="window.xml"/>
</scene>
