<?xml version="1.0"?>
<!-- The paper's LWM method with a real LLM as the world model: any OpenAI-compatible
     chat-completions endpoint (see docs/llm.md). Every exchange is recorded in
     results/llm-cache, so the run can be replayed offline with
       lwm run --pipeline lwm-llm --task metaworld/reach --set world_model.cache=replay-only
     The key is read from the environment variable named by api_key_env, never from this file. -->
<pipeline name="lwm-llm">
  <run episodes="10" seed="0"/>
  <world_model plugin="openai" base_url="http://127.0.0.1:8080/v1" model="default"
               api_key_env="OPENAI_API_KEY" prompt="terse" few_shot="2"
               cache="read-write" cache_dir="results/llm-cache"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
</pipeline>
