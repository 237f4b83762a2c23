# world_model/openai: OpenAI-compatible chat completions over libcurl (Debian libcurl4-openssl-dev).
find_package(CURL REQUIRED)
lwm_add_plugin(world_model_openai KIND world_model NAME openai
  SOURCES openai_world_model.cpp http_client.cpp chat_protocol.cpp reply_parser.cpp prompts.cpp
  LIBS CURL::libcurl nlohmann_json::nlohmann_json)
