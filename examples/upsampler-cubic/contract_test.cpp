// Checks upsample/cubic, loaded as lwm loads it, on random plans with stops (a waypoint repeated
// in place, as the reference programs close the gripper): the upsampler's contract as the engine
// checks it (lwm::upsample_contract_breach, lwm/stage.hpp: one waypoint index per sub-state, from
// 0 to the last, never decreasing), and this upsampler's own promises: the first sub-state is the
// first waypoint, the last sub-state heading for each waypoint is that waypoint, consecutive
// sub-states are at most max_step apart, the gripper stays within its waypoints' range; and
// tension 1 keeps every sub-state on the straight leg between its waypoints.
//   cubic_contract <folder holding lwm_upsample_cubic.so>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

namespace {

int failures = 0;

void expect(bool ok, const std::string& what, int plan) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "plan %d: %s\n", plan, what.c_str());
}

lwm::Trajectory random_plan(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-0.2, 0.2), y(0.5, 0.9), z(0.02, 0.3), grip(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 12), stop(0, 3);
  lwm::Trajectory w;
  for (int k = count(rng); k > 0; --k) {
    lwm::Waypoint p;
    p.ee = {x(rng), y(rng), z(rng)};
    p.obj = p.ee - lwm::Vec3(0, 0, 0.005);
    p.goal = {0.0, 0.8, 0.1};
    p.gripper = grip(rng);
    w.push_back(p);
    if (stop(rng) == 0) {  // a stop: the same place, another closure
      p.gripper = grip(rng);
      w.push_back(p);
    }
  }
  return w;
}

/// Checks one upsampled plan; `straight`: every sub-state must lie on its leg's chord.
void check(const lwm::Trajectory& w, const lwm::Upsampled& up, double max_step, bool straight, int plan) {
  const std::string breach = lwm::upsample_contract_breach(up, w.size());
  expect(breach.empty(), "the upsampler's contract: " + breach, plan);
  if (!breach.empty()) return;
  const lwm::Trajectory& subs = up.substates;
  expect(subs.front().ee == w.front().ee && subs.front().gripper == w.front().gripper,
         "the first sub-state is not the first waypoint", plan);
  for (std::size_t j = 1; j < subs.size(); ++j) {
    const double step = (subs[j].ee - subs[j - 1].ee).norm();
    expect(step <= max_step * (1 + 1e-12), "sub-states " + std::to_string(step) + " m apart", plan);
    const std::size_t k = static_cast<std::size_t>(up.waypoint_of[j]);  // the leg from k - 1 to k
    const lwm::Waypoint& b = w[k];
    if (j + 1 == subs.size() || up.waypoint_of[j + 1] != up.waypoint_of[j])
      expect(subs[j].ee == b.ee && subs[j].gripper == b.gripper,
             "the last sub-state heading for waypoint " + std::to_string(k) + " is not that waypoint", plan);
    if (k == 0) continue;
    const lwm::Waypoint& a = w[k - 1];
    const double lo = std::min(a.gripper, b.gripper), hi = std::max(a.gripper, b.gripper);
    expect(subs[j].gripper >= lo && subs[j].gripper <= hi, "the gripper leaves its waypoints' range", plan);
    if (straight && (b.ee - a.ee).norm() > 0) {
      const lwm::Vec3 d = (b.ee - a.ee).normalized();
      const lwm::Vec3 off = (subs[j].ee - a.ee) - d * d.dot(subs[j].ee - a.ee);
      expect(off.norm() < 1e-9, "tension 1 leaves the straight leg", plan);
    }
  }
  for (std::size_t k = 1; k < w.size(); ++k)
    expect(std::count(up.waypoint_of.begin(), up.waypoint_of.end(), static_cast<int>(k)) > 0,
           "no sub-state heads for waypoint " + std::to_string(k), plan);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cubic_contract <plugin folder>\n");
    return 2;
  }
  lwm::PluginHost host({argv[1]});
  std::mt19937_64 rng(1);
  for (const char* tension : {"0", "0.5", "1"}) {
    auto up = host.create<lwm::Upsampler>("upsample", "cubic", {{"max_step", "0.01"}, {"tension", tension}});
    for (int plan = 0; plan < 300; ++plan) {
      const lwm::Trajectory w = random_plan(rng);
      check(w, up->upsample(w), 0.01, std::string(tension) == "1", plan);
    }
  }
  std::printf("upsample/cubic: %s\n", failures == 0 ? "contract kept on 900 plans" : "contract broken");
  return failures == 0 ? 0 : 1;
}
