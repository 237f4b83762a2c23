<?xml version="1.0"?>
<!-- The paper's Table 2 ablation: lwm-llm without the code space. The LLM returns the waypoint
     list itself (prompt="direct", assets/prompts/*_direct.txt) instead of a program; the list is
     checked by the same code space before it runs. Endpoint, key and cache as in lwm-llm.xml. -->
<pipeline name="lwm-llm-direct">
  <run episodes="10" seed="0"/>
  <world_model plugin="openai" base_url="http://127.0.0.1:8080/v1" model="default"
               api_key_env="OPENAI_API_KEY" prompt="direct" few_shot="2"
               cache="read-write" cache_dir="results/llm-cache"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
</pipeline>
