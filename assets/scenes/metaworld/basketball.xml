<!-- Meta-World basketball (docs/metaworld-definitions.md): the ball (a sphere of
     radius 0.03 m, 0.1 kg) on the table, and a hoop: a post and a backboard standing at the hoop
     body's origin (drawn on the table, tasks/metaworld/task_ranges.hpp), with a rim, a ring of
     radius 0.05 m (12 capsules of radius 0.005 m, so 0.09 m clear inside), 0.25 m above the table
     and 0.083 m in front of the board. The goal is site "goal", the rim's centre. -->
<scene name="metaworld/basketball">
  <include file="sawyer_table.xml"/>
  <body name="basket_goal" pos="0 0.875 0">
    <geom name="post" type="box" size="0.01 0.01 0.11" pos="0 0.015 0.11"/>
    <geom name="board" type="box" size="0.1 0.005 0.07" pos="0 0 0.29"/>
    <geom name="bracket" type="box" size="0.01 0.014 0.004" pos="0 -0.019 0.25"/>
    <geom name="rim0" type="capsule" size="0.005 0.0134" pos="0.0483 -0.0701 0.25" euler="1.5707963 0 0.26180"/>
    <geom name="rim1" type="capsule" size="0.005 0.0134" pos="0.0354 -0.0476 0.25" euler="1.5707963 0 0.78540"/>
    <geom name="rim2" type="capsule" size="0.005 0.0134" pos="0.0129 -0.0347 0.25" euler="1.5707963 0 1.30900"/>
    <geom name="rim3" type="capsule" size="0.005 0.0134" pos="-0.0129 -0.0347 0.25" euler="1.5707963 0 1.83260"/>
    <geom name="rim4" type="capsule" size="0.005 0.0134" pos="-0.0354 -0.0476 0.25" euler="1.5707963 0 2.35619"/>
    <geom name="rim5" type="capsule" size="0.005 0.0134" pos="-0.0483 -0.0701 0.25" euler="1.5707963 0 2.87979"/>
    <geom name="rim6" type="capsule" size="0.005 0.0134" pos="-0.0483 -0.0959 0.25" euler="1.5707963 0 3.40339"/>
    <geom name="rim7" type="capsule" size="0.005 0.0134" pos="-0.0354 -0.1184 0.25" euler="1.5707963 0 3.92699"/>
    <geom name="rim8" type="capsule" size="0.005 0.0134" pos="-0.0129 -0.1313 0.25" euler="1.5707963 0 4.45059"/>
    <geom name="rim9" type="capsule" size="0.005 0.0134" pos="0.0129 -0.1313 0.25" euler="1.5707963 0 4.97419"/>
    <geom name="rim10" type="capsule" size="0.005 0.0134" pos="0.0354 -0.1184 0.25" euler="1.5707963 0 5.49779"/>
    <geom name="rim11" type="capsule" size="0.005 0.0134" pos="0.0483 -0.0959 0.25" euler="1.5707963 0 6.02139"/>
    <site name="goal" pos="0 -0.083 0.25"/>
  </body>
  <body name="ball" pos="0 0.6 0.03" mass="0.1">
    <joint type="free"/>
    <geom name="ball" type="sphere" size="0.03" friction="1"/>
  </body>
</scene>
