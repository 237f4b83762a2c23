<pipeline name="all">
  <task name="metaworld/reach" variant="dynamic"/>
  <run episodes="3" seed="18446744073709551615" budget="0" terminate_on_success="false"
       advance_tolerance="1e-3" substate_steps="1" gripper_steps="1" gripper_still="0.01" max_replans="0"/>
  <world_model plugin="reference"/><codespace plugin="lua"/><upsample plugin="linear"/><action plugin="newton"/>
</pipeline>
