<?xml version="1.0"?>
<!-- The paper's full loop with a real LLM: feedback text and the previous program go back to
     the LLM for a new program (replan/llm, up to `attempts` per replan); when it cannot fix the
     plan, an OMPL detour is the fallback. Endpoint, cache and key as in lwm-llm.xml
     (docs/llm.md); replay offline with --set world_model.cache=replay-only. -->
<pipeline name="lwm-llm-feedback">
  <run episodes="10" seed="0" max_replans="3"/>
  <world_model plugin="openai" base_url="http://127.0.0.1:8080/v1" model="default"
               api_key_env="OPENAI_API_KEY" prompt="terse" few_shot="2"
               cache="read-write" cache_dir="results/llm-cache"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <feedback plugin="fcl"/>
  <replan plugin="llm" attempts="2" fallback="ompl"/>
</pipeline>
