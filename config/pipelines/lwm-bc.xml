<?xml version="1.0"?>
<!-- The paper's BC ablation: the same planner demonstrations, SAC with a plain BC loss on D_p
     (weight kl_weight) instead of the distillation term, from as many demonstrations as lwm-dpo.
     Its weight stays 1: the BC loss is on another scale than the KL, and it was not re-tuned when
     dpo's default became 10. -->
<pipeline name="lwm-bc">
  <run episodes="20" seed="0" budget="10000"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <learner plugin="sac_dpo" method="bc" learning_starts="0" kl_weight="1"/>
</pipeline>
