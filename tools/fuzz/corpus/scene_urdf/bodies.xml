<scene name="bodies" gravity="0 0 -9.81">
  <body name="base" pos="0 0 0.1" euler="0 0 1.57">
    <geom type="box" size="0.1 0.1 0.1" collide="false"/>
    <site name="tip" pos="0 0 0.2"/>
    <body name="lid" pos="0 0 0.1" mass="0.2" inertia="0.01 0.01 0.01" com="0 0 0.01">
      <joint type="hinge" axis="1 0 0" range="-1 1" damping="0.1" stiffness="2" springref="0.5"
             friction="0.01" maxvel="3" effort="5"/>
      <geom type="capsule" size="0.01 0.05" quat="0.7071 0.7071 0 0" friction="0.5"/>
    </body>
  </body>
  <body name="puck" pos="0 0.6 0.02" mass="0.75"><joint type="free"/>
    <geom type="cylinder" size="0.02 0.02"/></body>
  <body name="slider" parent="base" mass="1"><joint name="s" type="slide" axis="0 1 0"/>
    <geom type="sphere" size="0.03"/></body>
  <robot name="panda" urdf="robots/panda.urdf" pos="0 -0.3 0" quat="1 0 0 0"/>
</scene>
