<?xml version="1.0"?>
<!-- The paper's LWM method: the world model's program drives the robot through the action
     planner; no learning. With the reference world model it runs offline. -->
<pipeline name="lwm">
  <run episodes="10" seed="0"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
</pipeline>
