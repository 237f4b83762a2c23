<!-- Meta-World bin-picking (docs/metaworld-definitions.md): two open bins side by
     side on the table, bin A (source) centred at (-0.12, 0.7) and bin B (target) at (0.12, 0.7);
     each a thin floor with walls 0.06 m high and 0.005 m thick. Meta-World's bins have 0.2 x 0.2 m
     floors, but its cube range (tasks/metaworld/task_ranges.hpp), for a cube of half size 0.02,
     needs 0.23 m inside in x, so the bins are 0.23 m wide in x (0.2 m in y) and nearly touch in the
     middle. The cube (half size 0.02 m, 0.1 kg) starts in bin A. -->
<scene name="metaworld/bin-picking">
  <include file="sawyer_table.xml"/>
  <body name="binA" pos="-0.12 0.7 0">
    <geom name="binA_floor" type="box" size="0.115 0.1 0.002" pos="0 0 0.002"/>
    <geom name="binA_wall_near" type="box" size="0.115 0.0025 0.03" pos="0 -0.0975 0.03"/>
    <geom name="binA_wall_far" type="box" size="0.115 0.0025 0.03" pos="0 0.0975 0.03"/>
    <geom name="binA_wall_left" type="box" size="0.0025 0.1 0.03" pos="-0.1125 0 0.03"/>
    <geom name="binA_wall_right" type="box" size="0.0025 0.1 0.03" pos="0.1125 0 0.03"/>
  </body>
  <body name="binB" pos="0.12 0.7 0">
    <geom name="binB_floor" type="box" size="0.115 0.1 0.002" pos="0 0 0.002"/>
    <geom name="binB_wall_near" type="box" size="0.115 0.0025 0.03" pos="0 -0.0975 0.03"/>
    <geom name="binB_wall_far" type="box" size="0.115 0.0025 0.03" pos="0 0.0975 0.03"/>
    <geom name="binB_wall_left" type="box" size="0.0025 0.1 0.03" pos="-0.1125 0 0.03"/>
    <geom name="binB_wall_right" type="box" size="0.0025 0.1 0.03" pos="0.1125 0 0.03"/>
    <!-- the target: where the cube's centre rests on bin B's floor -->
    <site name="bin_goal" pos="0 0 0.024"/>
  </body>
  <body name="cube" pos="-0.12 0.7 0.024" mass="0.1">
    <joint type="free"/>
    <geom name="cube" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
