<?xml version="1.0"?>
<!-- The paper's Fig. 8/9 ablation: lwm-llm with the detailed task description, which adds the
     geometry that matters (assets/prompts/task_detailed.txt). Endpoint, key and cache as in
     lwm-llm.xml. -->
<pipeline name="lwm-llm-detailed">
  <run episodes="10" seed="0"/>
  <world_model plugin="openai" base_url="http://127.0.0.1:8080/v1" model="default"
               api_key_env="OPENAI_API_KEY" prompt="detailed" few_shot="2"
               cache="read-write" cache_dir="results/llm-cache"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
</pipeline>
