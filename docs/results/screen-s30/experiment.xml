<?xml version="1.0"?>
<!-- The screening experiment for learner changes (docs/learning.md, "Screening a change"): the
     improved learner on all 32 manipulation tasks, one seed, 10k environment steps. Judge a
     change by this whole screen, never by one task. Only the first and the last evaluation run
     (eval_every 0), the last on 20 starts; nothing here is task-specific.
       lwm batch screen --jobs 2
       lwm report results/batch/screen -->
<experiment name="screen">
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
  <task name="robosuite/lift"/>
  <task name="robosuite/door"/>
  <task name="robosuite/pick-place-bread"/>
  <task name="robosuite/pick-place-cereal"/>
  <task name="robosuite/pick-place-can"/>
  <task name="robosuite/pick-place-milk"/>
  <!-- the seven single-element kitchen tasks; kitchen/multi is not one of the paper's 32 -->
  <task name="kitchen/microwave"/>
  <task name="kitchen/kettle"/>
  <task name="kitchen/light-switch"/>
  <task name="kitchen/slide-cabinet"/>
  <task name="kitchen/bottom-burner"/>
  <task name="kitchen/top-burner"/>
  <task name="kitchen/hinge-cabinet"/>
  <pipeline name="lwm-dpo-plus"/>
  <seeds first="0" count="1"/>
  <set key="run.budget" value="10000"/>
  <set key="learner.eval_every" value="0"/>
  <set key="learner.final_eval_episodes" value="20"/>
  <set key="learner.checkpoint_every" value="0"/>
  <limits unit_timeout_s="3600"/>
</experiment>
