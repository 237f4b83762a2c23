<!-- Meta-World coffee-button (docs/metaworld-definitions.md): press the coffee
     machine's button (coffee_machine.xml); tasks/metaworld/task_ranges.hpp draws where the
     machine stands. -->
<scene name="metaworld/coffee-button">
  <include file="sawyer_table.xml"/>
  <include file="coffee_machine.xml"/>
</scene>
