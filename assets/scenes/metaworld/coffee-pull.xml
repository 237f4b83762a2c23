<!-- Meta-World coffee-pull (docs/metaworld-definitions.md): slide the mug out from
     under the coffee machine's spout (coffee_machine.xml); tasks/metaworld/task_ranges.hpp draws
     where the mug and the goal are, and the machine stands behind the mug. -->
<scene name="metaworld/coffee-pull">
  <include file="sawyer_table.xml"/>
  <include file="coffee_machine.xml"/>
</scene>
