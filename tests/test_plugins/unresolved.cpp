// Calls a function that no library defines. Under RTLD_NOW the load itself must fail.
#include "test_world_model.hpp"

void lwm_test_function_that_does_not_exist();

class UnresolvedWorldModel : public TestWorldModel {
 public:
  UnresolvedWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("unresolved") {
    lwm_test_function_that_does_not_exist();
  }
};

LWM_PLUGIN(UnresolvedWorldModel, "world_model", "unresolved", "1.0.0", "links against nothing");
