// A well-formed plugin built against another lwm's headers: tests/test_plugins/CMakeLists.txt puts
// a copy of lwm/plugin.hpp with the next plugin ABI number first on its include path, as
// find_package(lwm) of another version would. The host must refuse it before creating anything.
#include "test_world_model.hpp"

class OtherAbiWorldModel : public TestWorldModel {
 public:
  OtherAbiWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("other_abi") {}
};

static_assert(lwm::kPluginAbi == LWM_OTHER_ABI, "the copied lwm/plugin.hpp must come first");

LWM_PLUGIN(OtherAbiWorldModel, "world_model", "other_abi", "1.0.0", "built with the next plugin ABI number");
