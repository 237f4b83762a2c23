// A well-formed plugin with typed parameters, for validation tests.
#include "test_world_model.hpp"

class GoodWorldModel : public TestWorldModel {
 public:
  GoodWorldModel(const lwm::Params& p, const lwm::HostContext&)
      : TestWorldModel("good:" + p.str("greeting") + ":" + std::to_string(p.integer("count"))) {}
};

LWM_PLUGIN(GoodWorldModel, "world_model", "good", "2.3.4", "a well-formed test plugin",
           {"greeting", "string", "hello", "text put into the label"},
           {"count", "int", "3", "a number"},
           {"ratio", "double", "0.5", "a fraction", "[0, 1]"},
           {"enabled", "bool", "true", "a switch"});
