<!-- Robosuite PickPlaceMilk (single-object mode; docs/robosuite.md, "Robosuite's definitions"): the
     milk carton, a 0.046 x 0.046 x 0.16 m box of density 100 kg/m^3. Reset re-places it in bin1
     within x 0.1 +- 0.145, y -0.25 +- 0.195, yaw within 5 degrees; its target is
     the x [-0.095, 0.1], y [0.035, 0.28] quadrant of bin2. -->
<scene name="robosuite/pick-place-milk">
  <include file="bins.xml"/>
  <body name="milk" pos="0.1 -0.25 0.88" mass="0.0339">
    <joint type="free"/>
    <geom name="milk" type="box" size="0.023 0.023 0.08" friction="0.95"/>
  </body>
</scene>
