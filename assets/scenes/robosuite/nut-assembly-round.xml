<!-- Robosuite NutAssemblyRound (single-object mode; docs/robosuite.md, "Robosuite's definitions"):
     the pegs' table with the round nut alone (robosuite removes the other nut from the scene);
     reset places it on the table, its handle turned towards the robot
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/nut-assembly-round">
  <include file="pegs.xml"/>
  <include file="round_nut.xml"/>
</scene>
