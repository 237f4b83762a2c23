<!-- Meta-World door-open (docs/metaworld-definitions.md): the safe (door.xml),
     its door shut, to be swung open towards the robot. -->
<scene name="metaworld/door-open">
  <include file="sawyer_table.xml"/>
  <include file="door.xml"/>
</scene>
