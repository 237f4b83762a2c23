// Segfaults when asked for a program: the batch runner must record the unit as crashed and go on.
#include <csignal>

#include "test_world_model.hpp"

class CrashingWorldModel : public TestWorldModel {
 public:
  CrashingWorldModel(const lwm::Params&, const lwm::HostContext&) : TestWorldModel("crashing") {}
  lwm::WorldModelReply propose(const lwm::ProgramRequest& r) override {
    std::raise(SIGSEGV);
    return TestWorldModel::propose(r);
  }
};

LWM_PLUGIN(CrashingWorldModel, "world_model", "crashing", "1.0.0", "segfaults in propose()");
