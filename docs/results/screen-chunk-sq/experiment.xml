<?xml version="1.0"?>
<!-- The screen of expert_chunk 16 with bc_loss squared-error (docs/notes/learning-log-11.md): config/experiments/screen.xml
     with the BC expert predicting 16-action chunks and acting with their temporal ensemble;
     Robosuite and Kitchen first.
       lwm batch docs/results/screen-chunk-sq/experiment.xml --jobs 2 -->
<experiment name="screen-chunk-sq">
  <task name="robosuite/lift"/>
  <task name="robosuite/door"/>
  <task name="robosuite/pick-place-bread"/>
  <task name="robosuite/pick-place-cereal"/>
  <task name="robosuite/pick-place-can"/>
  <task name="robosuite/pick-place-milk"/>
  <task name="kitchen/microwave"/>
  <task name="kitchen/kettle"/>
  <task name="kitchen/light-switch"/>
  <task name="kitchen/slide-cabinet"/>
  <task name="kitchen/bottom-burner"/>
  <task name="kitchen/top-burner"/>
  <task name="kitchen/hinge-cabinet"/>
  <task name="metaworld/reach"/>
  <task name="metaworld/push"/>
  <task name="metaworld/pick-place"/>
  <task name="metaworld/assembly"/>
  <task name="metaworld/basketball"/>
  <task name="metaworld/bin-picking"/>
  <task name="metaworld/box-close"/>
  <task name="metaworld/hammer"/>
  <task name="metaworld/button-press"/>
  <task name="metaworld/button-press-topdown"/>
  <task name="metaworld/button-press-topdown-wall"/>
  <task name="metaworld/button-press-wall"/>
  <task name="metaworld/door-lock"/>
  <task name="metaworld/door-open"/>
  <task name="metaworld/drawer-open"/>
  <task name="metaworld/hand-insert"/>
  <task name="metaworld/reach-wall"/>
  <task name="metaworld/push-wall"/>
  <task name="metaworld/pick-place-wall"/>
  <pipeline name="lwm-dpo-plus"/>
  <seeds first="0" count="1"/>
  <set key="run.budget" value="10000"/>
  <set key="learner.eval_every" value="0"/>
  <set key="learner.final_eval_episodes" value="20"/>
  <set key="learner.checkpoint_every" value="0"/>
  <set key="learner.expert_chunk" value="16"/>
  <set key="learner.bc_loss" value="squared-error"/>
  <limits unit_timeout_s="3600"/>
</experiment>
