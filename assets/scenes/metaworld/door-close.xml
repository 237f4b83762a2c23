<!-- Meta-World door-close (docs/metaworld-definitions.md): the safe (door.xml);
     the task opens its door by a quarter turn on every reset, to be swung shut. -->
<scene name="metaworld/door-close">
  <include file="sawyer_table.xml"/>
  <include file="door.xml"/>
</scene>
