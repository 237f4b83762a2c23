// Built with -fno-gnu-unique: nothing keeps the library mapped except what the host holds, so a
// product used after the host is gone works only if the product itself holds the library.
#include <memory>

#include "test_world_model.hpp"

class OutliveWorldModel : public TestWorldModel {
 public:
  OutliveWorldModel(const lwm::Params&, const lwm::HostContext&)
      : TestWorldModel("outlive"), state_(std::make_shared<std::string>("still here")) {}
  lwm::WorldModelReply propose(const lwm::ProgramRequest& r) override {
    auto reply = TestWorldModel::propose(r);
    reply.program.source += ": " + *state_;
    return reply;
  }

 private:
  std::shared_ptr<std::string> state_;
};

LWM_PLUGIN(OutliveWorldModel, "world_model", "outlive", "1.0.0", "products outlive the host");
