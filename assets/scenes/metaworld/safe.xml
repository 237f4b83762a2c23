<!-- The locked safe that door-lock and door-unlock share (docs/metaworld-definitions.md): body
     "door" (the safe's centre) is drawn as tasks/metaworld/task_ranges.hpp says; the door itself
     does not move, its front at centre y - 0.11. The task scenes hang the lock lever's pin and the
     lever from it. -->
<scene name="metaworld/safe">
  <body name="door" pos="0 0.85 0.15">
    <geom name="safe" type="box" size="0.22 0.097 0.15" pos="0 0.009 0"/>
    <geom name="panel" type="box" size="0.184 0.01 0.124" pos="0 -0.1 0"/>
  </body>
</scene>
