<!-- The Sawyer-like arm every Meta-World scene shares, on a 0.15 m riser at the table's near edge
     (docs/robots.md says why it is not at Meta-World's origin). sawyer_table.xml adds the table;
     a task that needs its own table (hand-insert's has a hole) includes this file instead. -->
<scene name="metaworld/sawyer_arm">
  <robot name="sawyer" urdf="robots/sawyer.urdf" pos="0 0.25 0.15"/>
  <body name="riser" pos="0 0.25 0">
    <geom name="riser" type="box" size="0.09 0.08 0.075" pos="0 0 0.075"/>
  </body>
</scene>
