<!-- tabletop/cube-on-pedestal: what the family adds to lwm's Sawyer table scene
     (<assets>/scenes/metaworld/sawyer_table.xml: the table, whose surface is z = 0, and the arm).
     The cube (half size 0.02 m, 0.1 kg) and the pedestal (a static block 0.08 x 0.08 m, 0.06 m
     high) are moved on every reset (cube_on_pedestal_task.cpp). -->
<scene name="tabletop/cube-on-pedestal">
  <body name="pedestal" pos="0.1 0.7 0.03">
    <geom name="pedestal" type="box" size="0.04 0.04 0.03" friction="1"/>
  </body>
  <body name="cube" pos="-0.05 0.65 0.02" mass="0.1">
    <joint type="free"/>
    <geom name="cube" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
