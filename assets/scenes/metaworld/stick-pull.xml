<!-- Meta-World stick-pull (docs/metaworld-definitions.md): grip the stick, put it
     through the thermos's loop (stick_and_thermos.xml) and drag the thermos to the goal;
     tasks/metaworld/task_ranges.hpp draws where the stick lies and where the goal is. -->
<scene name="metaworld/stick-pull">
  <include file="sawyer_table.xml"/>
  <include file="stick_and_thermos.xml"/>
</scene>
