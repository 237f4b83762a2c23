// detour_waypoints (planning.hpp): the rest of a plan, with every segment the gripper cannot
// follow straight replaced by an OMPL path.
#include <lwm/planning.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <sstream>

namespace lwm {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string colliding_bodies(const GripperScene& scene, const Vec3& p) {
  std::vector<std::string> names;
  for (const CollisionContact& c : scene.contacts(p, 8)) names.push_back(c.body_b);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return joined(names);
}

}  // namespace

DetourResult detour_waypoints(const GripperScene& scene, const State& now, const Trajectory& waypoints,
                              int at_waypoint, const Box& bounds, const DetourOptions& o) {
  DetourResult r;
  const int n = static_cast<int>(waypoints.size());
  if (n == 0) {
    r.note = "there are no waypoints to repair";
    return r;
  }
  if (at_waypoint >= n) {
    r.note = "the plan has no waypoints left to repair";
    return r;
  }
  const int at = std::max(0, at_waypoint);
  std::ostringstream note;
  auto fail = [&](const std::string& why) {
    r.ok = false;
    r.note = note.str() + why;
    return r;
  };

  Waypoint start = waypoints[static_cast<std::size_t>(std::max(0, at - 1))];
  start.ee = now.ee;
  start.obj = now.obj;
  start.goal = now.goal;
  r.waypoints.push_back(start);
  Vec3 cur = now.ee;

  if (scene.collides(cur)) {
    // Stuck in something (e.g. pressed against a wall): back out to the nearest free point,
    // up first (the usual way over an obstacle on the table), then sideways, down last.
    const Vec3 dirs[] = {Vec3::UnitZ(), Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), -Vec3::UnitZ()};
    const double step = std::max(1e-3, o.check_step);
    bool found = false;
    for (double d = step; d <= o.escape_distance + 1e-12 && !found; d += step)
      for (const Vec3& dir : dirs) {
        const Vec3 p = cur + d * dir;
        if (!bounds.contains(p, 1e-9) || scene.collides(p)) continue;
        note << "escaped from " << fmt_fixed(cur, 3) << " (in collision with " << colliding_bodies(scene, cur)
             << ") to " << fmt_fixed(p, 3) << "; ";
        Waypoint e = r.waypoints.back();
        e.ee = p;
        r.waypoints.push_back(e);
        cur = p;
        found = r.escaped = true;
        break;
      }
    if (!found)
      return fail("the gripper is in collision with " + colliding_bodies(scene, cur) + " at " + fmt_fixed(cur, 3) +
                  " and no free point lies within " + std::to_string(o.escape_distance) + " m");
  }

  for (int k = at; k < n; ++k) {
    const Waypoint& w = waypoints[static_cast<std::size_t>(k)];
    if (scene.collides(w.ee)) {
      const std::string with = colliding_bodies(scene, w.ee);
      if (k == n - 1)
        return fail("the last waypoint " + std::to_string(k) + " " + fmt_fixed(w.ee, 3) +
                    " puts the gripper into " + with);
      ++r.dropped;
      note << "dropped waypoint " << k << " " << fmt_fixed(w.ee, 3) << " (the gripper would be in " << with << "); ";
      continue;
    }
    const PathHit hit = scene.sweep({cur, w.ee}, o.check_step);
    if (hit.hit) {
      if (r.detours >= o.max_detours)
        return fail("more than " + std::to_string(o.max_detours) + " segments need a detour");
      PathPlanResult p = plan_path(scene, cur, w.ee, bounds, o.planner);
      r.plan_s += p.plan_s + p.simplify_s;
      r.plans.push_back(p);
      if (!p.ok)
        return fail("no detour from " + fmt_fixed(cur, 3) + " to waypoint " + std::to_string(k) + " " +
                    fmt_fixed(w.ee, 3) + " around " + joined(hit.bodies) + ": " +
                    std::string(to_string(p.status)) + ": " + p.error);
      ++r.detours;
      note << "detour around " << joined(hit.bodies) << " to waypoint " << k << " through "
           << (p.path.size() - 2) << " new point(s) (" << o.planner.planner << ", " << p.status << ", "
           << static_cast<int>(p.length * 1000 + 0.5) / 1000.0 << " m); ";
      const Waypoint before = r.waypoints.back();
      for (std::size_t i = 1; i + 1 < p.path.size(); ++i) {
        Waypoint d = before;
        d.ee = p.path[i];
        r.waypoints.push_back(d);
      }
    }
    r.waypoints.push_back(w);
    cur = w.ee;
  }
  r.ok = true;
  std::string text = note.str();
  if (text.size() >= 2) text.resize(text.size() - 2);
  r.note = text.empty() ? "the rest of the plan is collision-free as it is" : text;
  return r;
}

}  // namespace lwm
