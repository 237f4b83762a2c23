// Built twice under two file names: both libraries declare world_model/duplicate.
#include "test_world_model.hpp"

class DuplicateWorldModel : public TestWorldModel {
 public:
  DuplicateWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("duplicate") {}
};

LWM_PLUGIN(DuplicateWorldModel, "world_model", "duplicate", "1.0.0", "declared by two libraries");
