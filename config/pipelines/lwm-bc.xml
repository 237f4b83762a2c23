<?xml version="1.0"?>
<!-- The paper's BC ablation: the same planner demonstrations, SAC with a plain BC loss on D_p
     (weight kl_weight) instead of the distillation term. -->
<pipeline name="lwm-bc">
  <run episodes="10" seed="0" budget="10000"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <learner plugin="sac_dpo" method="bc" learning_starts="0"/>
</pipeline>
