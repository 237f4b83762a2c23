<!-- Meta-World assembly (docs/metaworld-definitions.md), "nut on peg": the round nut
     with a handle (nut_and_peg.xml) lies on the table at a fixed place, and the peg stands where
     the goal, its top, is drawn (both in tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/assembly">
  <include file="sawyer_table.xml"/>
  <include file="nut_and_peg.xml"/>
</scene>
