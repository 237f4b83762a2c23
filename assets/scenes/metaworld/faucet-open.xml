<!-- Meta-World faucet-open (docs/metaworld-definitions.md): the faucet
     (faucet.xml) on the table; tasks/metaworld/task_ranges.hpp draws where it stands. -->
<scene name="metaworld/faucet-open">
  <include file="sawyer_table.xml"/>
  <include file="faucet.xml"/>
</scene>
