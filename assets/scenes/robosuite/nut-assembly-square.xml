<!-- Robosuite NutAssemblySquare (single-object mode; docs/robosuite.md, "Robosuite's definitions"):
     the pegs' table with the square nut alone (robosuite removes the other nut from the scene);
     reset places it on the table, its handle turned towards the robot
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/nut-assembly-square">
  <include file="pegs.xml"/>
  <include file="square_nut.xml"/>
</scene>
