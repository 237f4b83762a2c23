<!-- Meta-World stick-push (docs/metaworld-definitions.md): grip the stick and push
     the thermos (stick_and_thermos.xml) with its end along +x to the goal;
     tasks/metaworld/task_ranges.hpp draws where the stick lies and where the goal is. -->
<scene name="metaworld/stick-push">
  <include file="sawyer_table.xml"/>
  <include file="stick_and_thermos.xml"/>
</scene>
