// Replanning without an LLM: from the current tool centre point, OMPL detours around whatever
// the FCL mirror shows in the way of the rest of the plan, spliced into the remaining waypoints.
#include "../ompl_detour.hpp"

namespace {

class OmplReplanner final : public lwm::Replanner {
 public:
  OmplReplanner(const lwm::Params& p, const lwm::HostContext&) : detour_(lwm::replan::detour_table().parse(p)) {}

  lwm::ReplanResult replan(const lwm::ReplanRequest& request) override { return detour_.replan(request); }

 private:
  lwm::replan::OmplDetour detour_;
};

}  // namespace

LWM_PLUGIN_TABLE(OmplReplanner, "replan", "ompl", "1.0.0",
                 "Collision-free end-effector detours (OMPL in the FCL mirror) spliced into the remaining waypoints",
                 lwm::replan::detour_table());
