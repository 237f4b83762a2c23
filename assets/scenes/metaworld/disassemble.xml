<!-- Meta-World disassemble (docs/metaworld-definitions.md): the round nut
     (nut_and_peg.xml) starts around the peg, which stands where the nut is drawn
     (tasks/metaworld/task_ranges.hpp); lift the nut off the peg. -->
<scene name="metaworld/disassemble">
  <include file="sawyer_table.xml"/>
  <include file="nut_and_peg.xml"/>
</scene>
