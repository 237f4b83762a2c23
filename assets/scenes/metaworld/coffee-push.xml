<!-- Meta-World coffee-push (docs/metaworld-definitions.md): slide the mug over the
     table to under the coffee machine's spout (coffee_machine.xml); tasks/metaworld/task_ranges.hpp
     draws where the mug and the goal are, and the machine stands behind the goal. -->
<scene name="metaworld/coffee-push">
  <include file="sawyer_table.xml"/>
  <include file="coffee_machine.xml"/>
</scene>
