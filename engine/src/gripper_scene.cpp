#include <lwm/demand.hpp>
#include <lwm/error.hpp>
#include <lwm/physics.hpp>
#include <lwm/planning.hpp>

#include <algorithm>
#include <cmath>

namespace lwm {

namespace {

Pose pose_of(const Eigen::Isometry3d& t) {
  Pose p;
  p.pos = t.translation();
  p.rot = Eigen::Quaterniond(t.linear()).normalized();
  return p;
}

/// m: a held object this close to a body counts as resting on it.
constexpr double kRestingGap = 0.003;

Eigen::Isometry3d at(const Vec3& tcp) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = tcp;
  return t;
}

void append_unique(std::vector<std::string>& to, const std::vector<std::string>& from) {
  for (const std::string& s : from)
    if (std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
}

}  // namespace

std::vector<Shape> inflate(std::vector<Shape> shapes, double margin) {
  constexpr double kSmallest = 1e-4;  // FCL refuses degenerate primitives
  for (Shape& s : shapes) {
    switch (s.type) {
      case Shape::Type::box:
        s.size = (s.size.array() + margin).cwiseMax(kSmallest);
        break;
      case Shape::Type::sphere:
        s.size.x() = std::max(kSmallest, s.size.x() + margin);
        break;
      case Shape::Type::cylinder:
        s.size.x() = std::max(kSmallest, s.size.x() + margin);
        s.size.y() = std::max(kSmallest, s.size.y() + margin);
        break;
      case Shape::Type::capsule:  // the radius grows the caps too
        s.size.x() = std::max(kSmallest, s.size.x() + margin);
        break;
    }
  }
  return shapes;
}

Box bounding_box(const std::vector<Shape>& shapes, const Eigen::Isometry3d& world_from_frame) {
  Box box;
  bool first = true;
  for (const Shape& s : shapes) {
    Vec3 half = Vec3::Zero();
    switch (s.type) {
      case Shape::Type::box: half = s.size; break;
      case Shape::Type::sphere: half = Vec3::Constant(s.size.x()); break;
      case Shape::Type::cylinder: half = Vec3(s.size.x(), s.size.x(), s.size.y()); break;
      case Shape::Type::capsule: half = Vec3(s.size.x(), s.size.x(), s.size.y() + s.size.x()); break;
    }
    const Eigen::Isometry3d t = world_from_frame * s.pose.iso();
    const Vec3 c = t.translation();
    const Vec3 h = t.linear().cwiseAbs() * half;
    if (first) {
      box = {c - h, c + h};
      first = false;
    } else {
      box.lo = box.lo.cwiseMin(c - h);
      box.hi = box.hi.cwiseMax(c + h);
    }
  }
  return box;
}

struct GripperScene::Impl {
  explicit Impl(const SceneDesc& scene) : mirror(scene), scene(scene) {}
  CollisionMirror mirror;
  SceneDesc scene;
  GripperSceneOptions options;
  std::vector<std::string> gripper_bodies, allowed, ignored;
  std::vector<Shape> gripper;
  Vec3 tcp = Vec3::Zero();
  std::string held;
  std::vector<Shape> held_shapes;          // tcp frame, empty when nothing is held
  std::vector<std::string> held_ignored;   // ignored, plus what the held object rests on now
  std::string task_name;

  /// Shapes of `body` at its mirrored pose, in a frame at `tcp` with world axes.
  void add_shapes(const std::string& body, const std::string& prefix, double margin,
                  std::vector<Shape>& to) const {
    const Eigen::Isometry3d tcp_from_body = at(-tcp) * mirror.body_pose(body);
    std::vector<Shape> shapes = mirror.shapes_of(body);
    if (margin != 0.0) shapes = inflate(std::move(shapes), margin);
    for (Shape s : shapes) {
      s.pose = pose_of(tcp_from_body * s.pose.iso());
      s.name = prefix + body + (s.name.empty() ? "" : "/" + s.name);
      to.push_back(std::move(s));
    }
  }

  /// Contacts deeper than the tolerance of `shapes` (tcp frame) with the tcp at `p`.
  void query(const std::vector<Shape>& shapes, const std::vector<std::string>& skip, const Vec3& p,
             int max_contacts, std::vector<CollisionContact>& out) const {
    if (shapes.empty()) return;
    SweepOptions o;
    o.max_contacts = std::max(1, max_contacts);
    SweepHit hit = mirror.sweep(shapes, {at(p)}, skip, o);
    for (CollisionContact& c : hit.contacts)
      if (c.depth > options.tolerance) out.push_back(std::move(c));
  }
};

namespace {

/// The gripper bodies (or, `allowed`, the allowed contacts) of `task` with `options`' extras.
std::vector<std::string> named_bodies(const Task& task, const GripperSceneOptions& options, bool allowed) {
  std::vector<std::string> out = allowed ? task.spec().allowed_contacts : task.spec().gripper_bodies;
  append_unique(out, allowed ? options.extra_allowed : options.extra_gripper_bodies);
  return out;
}

}  // namespace

void GripperScene::check(const Task& task, const GripperSceneOptions& options) {
  const TaskSpec& spec = task.spec();
  const PhysicsWorld* physics = task.physics();
  if (physics == nullptr)
    throw Error("task " + spec.full_name() + " has no physics world to mirror (Task::physics())");
  const std::vector<std::string> gripper = named_bodies(task, options, false);
  if (gripper.empty())
    throw Error("task " + spec.full_name() + " names no gripper bodies (TaskSpec::gripper_bodies)");
  // The mirror's bodies are the scene's bodies, then its robots' links (collision_mirror.cpp).
  const SceneDesc& scene = physics->scene();
  std::vector<std::string> bodies;
  for (const Body& b : scene.bodies) bodies.push_back(b.name);
  for (const RobotRef& r : scene.robots)
    for (const Body& link : r.links) bodies.push_back(link.name);
  auto require = [&](const std::string& body, const char* role) {
    if (std::find(bodies.begin(), bodies.end(), body) != bodies.end()) return;
    std::string known;
    for (const std::string& n : bodies) known += " " + n;
    std::string c = closest_name(body, bodies);
    throw Error("task " + spec.full_name() + ": " + role + " '" + body + "' is not a body of scene '" + scene.name +
                "'" + (c.empty() ? "" : "; did you mean '" + c + "'?") + " (bodies:" + known + ")");
  };
  for (const std::string& b : gripper) require(b, "gripper body");
  for (const std::string& b : named_bodies(task, options, true)) require(b, "allowed contact");
}

GripperScene::GripperScene(const Task& task, GripperSceneOptions options) {
  check(task, options);
  impl_ = std::make_unique<Impl>(task.physics()->scene());
  Impl& m = *impl_;
  m.options = std::move(options);
  m.task_name = task.spec().full_name();
  m.gripper_bodies = named_bodies(task, m.options, false);
  m.allowed = named_bodies(task, m.options, true);
  for (const RobotRef& r : m.scene.robots) append_unique(m.ignored, m.mirror.robot_links(r.name));
  append_unique(m.ignored, m.allowed);
  update(task);
}

GripperScene::GripperScene(const SceneDesc& scene, std::vector<Shape> gripper,
                           std::vector<std::string> ignored, GripperSceneOptions options)
    : impl_(std::make_unique<Impl>(scene)) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.task_name = scene.name;
  m.gripper = m.options.padding != 0.0 ? inflate(std::move(gripper), m.options.padding) : std::move(gripper);
  m.ignored = std::move(ignored);
  append_unique(m.ignored, m.options.extra_allowed);
  m.allowed = m.options.extra_allowed;
}

GripperScene::~GripperScene() = default;
GripperScene::GripperScene(GripperScene&&) noexcept = default;
GripperScene& GripperScene::operator=(GripperScene&&) noexcept = default;

void GripperScene::update(const Task& task) {
  Impl& m = *impl_;
  const PhysicsWorld* physics = task.physics();
  LWM_DEMAND(physics != nullptr && !m.gripper_bodies.empty());  // built from a task with physics
  for (int id = 0; id < physics->body_count(); ++id) {
    const std::string& name = physics->body_name(id);
    if (m.mirror.has_body(name)) m.mirror.set_body_pose(name, physics->body_pose(id).iso());
  }
  const State s = task.state();
  m.tcp = s.ee;
  m.gripper.clear();
  for (const std::string& b : m.gripper_bodies) m.add_shapes(b, "", m.options.padding, m.gripper);
  // A held object is swept along: it moves with the gripper and can hit things itself. What it
  // rests on now (the table under a ball being grasped) it may go on touching.
  m.held.clear();
  m.held_shapes.clear();
  m.held_ignored.clear();
  if (m.options.carry_held_object && s.gripper >= m.options.hold_closure) {
    double best = m.options.hold_radius;
    for (const std::string& b : m.allowed) {
      const Body* desc = m.scene.find(b);
      if (desc == nullptr || desc->joint.type != Joint::Type::free) continue;
      const double d = (m.mirror.body_pose(b).translation() - m.tcp).norm();
      if (d < best) {
        best = d;
        m.held = b;
      }
    }
    if (!m.held.empty()) {
      m.add_shapes(m.held, "held:", 0.0, m.held_shapes);
      m.held_ignored = m.ignored;
      SweepOptions o;
      o.max_contacts = 16;
      const SweepHit resting = m.mirror.sweep(inflate(m.held_shapes, kRestingGap), {at(m.tcp)}, m.ignored, o);
      for (const std::string& b : resting.bodies) append_unique(m.held_ignored, {b});
    }
  }
}

std::vector<CollisionContact> GripperScene::contacts(const std::vector<Shape>& shapes, const Vec3& tcp,
                                                     int max_contacts) const {
  const Impl& m = *impl_;
  std::vector<CollisionContact> out;
  m.query(shapes, m.ignored, tcp, max_contacts, out);
  m.query(m.held_shapes, m.held_ignored, tcp, max_contacts, out);
  std::stable_sort(out.begin(), out.end(),
                   [](const CollisionContact& a, const CollisionContact& b) { return a.depth > b.depth; });
  if (out.size() > static_cast<std::size_t>(std::max(1, max_contacts)))
    out.resize(static_cast<std::size_t>(std::max(1, max_contacts)));
  return out;
}

std::vector<CollisionContact> GripperScene::contacts(const Vec3& tcp, int max_contacts) const {
  return contacts(impl_->gripper, tcp, max_contacts);
}

bool GripperScene::collides(const std::vector<Shape>& shapes, const Vec3& tcp) const {
  return !contacts(shapes, tcp, 4).empty();
}

bool GripperScene::collides(const Vec3& tcp) const { return collides(impl_->gripper, tcp); }

PathHit GripperScene::sweep(const std::vector<Vec3>& path, double max_step, bool leave_start_contacts) const {
  PathHit hit;
  std::vector<std::string> start_bodies;
  bool leaving = false;
  if (leave_start_contacts && !path.empty()) {
    for (const CollisionContact& c : contacts(path[0], 16)) start_bodies.push_back(c.body_b);
    leaving = !start_bodies.empty();
  }
  auto check = [&](int index, const Vec3& p) {
    std::vector<CollisionContact> c = contacts(p, 8);
    if (c.empty()) {
      leaving = false;
      return false;
    }
    if (leaving && std::all_of(c.begin(), c.end(), [&](const CollisionContact& k) {
          return std::find(start_bodies.begin(), start_bodies.end(), k.body_b) != start_bodies.end();
        }))
      return false;
    hit.hit = true;
    hit.index = index;
    hit.tcp = p;
    hit.depth = c.front().depth;
    hit.point = c.front().point;
    hit.gripper_part = c.front().shape_a;
    for (const CollisionContact& k : c) hit.bodies.push_back(k.body_b);
    std::sort(hit.bodies.begin(), hit.bodies.end());
    hit.bodies.erase(std::unique(hit.bodies.begin(), hit.bodies.end()), hit.bodies.end());
    return true;
  };
  if (path.empty()) return hit;
  if (check(0, path[0])) return hit;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3& a = path[i - 1];
    const Vec3& b = path[i];
    int steps = 1;
    if (max_step > 0) steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_step - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const Vec3 p = k == steps ? b : Vec3(a + (b - a) * (static_cast<double>(k) / steps));
      if (check(static_cast<int>(i), p)) return hit;
    }
  }
  return hit;
}

Box GripperScene::body_box(const std::string& body) const {
  return bounding_box(impl_->mirror.shapes_of(body), impl_->mirror.body_pose(body));
}

const CollisionMirror& GripperScene::mirror() const { return impl_->mirror; }
CollisionMirror& GripperScene::mirror() { return impl_->mirror; }
const std::vector<Shape>& GripperScene::gripper() const { return impl_->gripper; }
const std::vector<std::string>& GripperScene::ignored() const { return impl_->ignored; }
const std::vector<std::string>& GripperScene::gripper_bodies() const { return impl_->gripper_bodies; }
const std::vector<std::string>& GripperScene::allowed() const { return impl_->allowed; }
const GripperSceneOptions& GripperScene::options() const { return impl_->options; }
Vec3 GripperScene::tcp() const { return impl_->tcp; }
const std::string& GripperScene::held() const { return impl_->held; }
const std::vector<Shape>& GripperScene::held_shapes() const { return impl_->held_shapes; }

}  // namespace lwm
