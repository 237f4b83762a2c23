// Its factory throws, as a plugin does for a configuration it cannot accept.
#include <lwm/error.hpp>

#include "test_world_model.hpp"

class ThrowingWorldModel : public TestWorldModel {
 public:
  ThrowingWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("throwing") {
    throw lwm::Error("deliberate failure in the constructor");
  }
};

LWM_PLUGIN(ThrowingWorldModel, "world_model", "throwing", "1.0.0", "its factory throws");
