<!-- Robosuite NutAssembly (docs/robosuite.md, "Robosuite's definitions"): the pegs' table with
     both nuts, the square one to go onto peg1 and the round one onto peg2; reset places both
     on the table, apart, their handles turned towards the robot
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/nut-assembly">
  <include file="pegs.xml"/>
  <include file="square_nut.xml"/>
  <include file="round_nut.xml"/>
</scene>
