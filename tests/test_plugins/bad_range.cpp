// Declares parameters whose ranges are wrong: a default outside its range, and a range that is
// malformed for its type. The host must refuse the library and say which parameter and why.
#include "test_world_model.hpp"

class BadRangeWorldModel : public TestWorldModel {
 public:
  BadRangeWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("bad_range") {}
};

LWM_PLUGIN(BadRangeWorldModel, "world_model", "bad_range", "1.0.0", "a plugin with wrong ranges",
           {"ratio", "double", "5", "a fraction", "[0, 1]"},
           {"count", "int", "1", "a number", "one|two"});
