// upsample/off_waypoints: breaks the contract of lwm::Upsampled (engine/include/lwm/stage.hpp)
// the way an upsampler written for the old interface would: sub-states (here the waypoints
// themselves) without the waypoint each heads for. The engine must name it, not act on it.
#include <lwm/stage.hpp>

namespace {

class OffWaypoints final : public lwm::Upsampler {
 public:
  OffWaypoints(const lwm::Params&, const lwm::HostContext&) {}
  lwm::Upsampled upsample(const lwm::Trajectory& waypoints) const override {
    lwm::Upsampled out;
    out.substates = waypoints;  // and no waypoint_of
    return out;
  }
};

}  // namespace

LWM_PLUGIN(OffWaypoints, "upsample", "off_waypoints", "1.0.0", "sub-states without their waypoints");
