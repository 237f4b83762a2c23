#include <lwm/collision.hpp>
#include <lwm/error.hpp>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace lwm {

namespace {

constexpr const char* kSweptBody = "<swept>";

/// What a CollisionObject stands for; set as its user data.
struct Tag {
  int body = -1;  ///< index into Impl::bodies; -1 for swept geometry
  std::string shape;
};

struct ShapeObject {
  Tag tag;
  Eigen::Isometry3d body_from_shape = Eigen::Isometry3d::Identity();
  std::unique_ptr<fcl::CollisionObjectd> object;
};

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& s, const std::string& body) {
  auto need = [&](bool ok, const char* what) {
    if (!ok)
      throw Error("collision mirror: body '" + body + "', shape '" + s.name + "': " + what +
                  " must be positive");
  };
  switch (s.type) {
    case Shape::Type::box:
      need((s.size.array() > 0).all(), "box half extents");
      return std::make_shared<fcl::Boxd>(2 * s.size.x(), 2 * s.size.y(), 2 * s.size.z());
    case Shape::Type::sphere:
      need(s.size.x() > 0, "sphere radius");
      return std::make_shared<fcl::Sphered>(s.size.x());
    case Shape::Type::cylinder:
      need(s.size.x() > 0 && s.size.y() > 0, "cylinder radius and half length");
      return std::make_shared<fcl::Cylinderd>(s.size.x(), 2 * s.size.y());
    case Shape::Type::capsule:
      need(s.size.x() > 0 && s.size.y() >= 0, "capsule radius");
      return std::make_shared<fcl::Capsuled>(s.size.x(), 2 * s.size.y());
  }
  throw Error("collision mirror: body '" + body + "': unknown shape type");
}

ShapeObject make_object(const Shape& s, int body, const std::string& body_name) {
  ShapeObject o;
  o.tag.body = body;
  o.tag.shape = s.name;
  o.body_from_shape = s.pose.iso();
  o.object = std::make_unique<fcl::CollisionObjectd>(make_geometry(s, body_name));
  return o;
}

void place(ShapeObject& o, const Eigen::Isometry3d& world_from_body) {
  const Eigen::Isometry3d t = world_from_body * o.body_from_shape;
  o.object->setTransform(t.linear(), t.translation());
  o.object->computeAABB();  // FCL does not refresh bounding boxes on its own
}

const Tag& tag_of(const fcl::CollisionObjectd* o) {
  return *static_cast<const Tag*>(o->getUserData());
}

}  // namespace

struct CollisionMirror::Impl {
  struct BodyEntry {
    std::string name;
    std::string robot;  // empty for scene bodies
    bool fixed = true;  // in the static-world manager
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    std::vector<int> objects;
    std::vector<Shape> shapes;
  };
  std::vector<BodyEntry> bodies;
  std::unordered_map<std::string, int> index;
  std::vector<ShapeObject> objects;
  std::map<std::string, std::vector<std::string>> robots;
  // The static world (fixtures, tables, walls) and everything that moves, each in its own
  // broadphase tree, so that moving bodies do not churn the big static tree.
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> fixed_world, moving;

  int body_index(const std::string& name) const {
    auto it = index.find(name);
    if (it == index.end()) throw Error("collision mirror: no body named '" + name + "'");
    return it->second;
  }
  std::vector<char> mask(const std::vector<std::string>& names, bool strict) const {
    std::vector<char> m(bodies.size(), 0);
    for (const std::string& n : names) {
      auto it = index.find(n);
      if (it != index.end())
        m[it->second] = 1;
      else if (strict)
        throw Error("collision mirror: no body named '" + n + "'");
    }
    return m;
  }
  template <class F>
  void for_each_manager(F f) const {
    f(*fixed_world);
    f(*moving);
  }
};

namespace {

using Impl = CollisionMirror::Impl;

// --- contacts ---------------------------------------------------------------------------------

struct CollideQuery {
  const Impl* impl;
  const std::vector<char>* query;    // bodies on the query side (swept geometry is always)
  const std::vector<char>* allowed;  // bodies whose contacts are ignored
  fcl::CollisionRequestd request;
  std::vector<CollisionContact>* out;
  bool stop_at_first = false;
  bool found = false;
};

bool on_query_side(const CollideQuery& q, const Tag& t) {
  return t.body < 0 || (*q.query)[t.body] != 0;
}

bool collide_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto& q = *static_cast<CollideQuery*>(data);
  // The broadphase does not say which object is the query one: orient the pair.
  if (!on_query_side(q, tag_of(o1))) std::swap(o1, o2);
  const Tag& a = tag_of(o1);
  const Tag& b = tag_of(o2);
  if (!on_query_side(q, a) || on_query_side(q, b)) return false;  // not a query-vs-rest pair
  if ((*q.allowed)[b.body] != 0) return false;
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, q.request, result);
  if (!result.isCollision()) return false;
  q.found = true;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    CollisionContact k;
    k.body_a = a.body < 0 ? kSweptBody : q.impl->bodies[a.body].name;
    k.body_b = q.impl->bodies[b.body].name;
    k.shape_a = a.shape;
    k.shape_b = b.shape;
    k.point = c.pos;
    k.normal = c.normal;
    k.depth = std::max(0.0, c.penetration_depth);
    q.out->push_back(std::move(k));
  }
  return q.stop_at_first;
}

void keep_deepest(std::vector<CollisionContact>& contacts, int max_contacts) {
  std::stable_sort(contacts.begin(), contacts.end(),
                   [](const CollisionContact& x, const CollisionContact& y) { return x.depth > y.depth; });
  if (max_contacts >= 0 && contacts.size() > static_cast<std::size_t>(max_contacts))
    contacts.resize(static_cast<std::size_t>(max_contacts));
}

// --- distances --------------------------------------------------------------------------------

struct DistanceQuery {
  const Impl* impl;
  int body;
  const std::vector<char>* ignore;
  bool signed_distance;
  Proximity best;
};

bool distance_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                       double& dist) {
  auto& q = *static_cast<DistanceQuery*>(data);
  if (tag_of(o1).body != q.body) std::swap(o1, o2);
  const Tag& a = tag_of(o1);
  const Tag& b = tag_of(o2);
  if (a.body != q.body || b.body == q.body || (*q.ignore)[b.body] != 0) return false;

  fcl::DistanceRequestd request(true);  // nearest points
  fcl::DistanceResultd result;
  fcl::distance(o1, o2, request, result);
  double d = result.min_distance;
  Vec3 pa = result.nearest_points[0], pb = result.nearest_points[1];
  if (d <= 0.0) {
    // Overlapping: FCL's unsigned answer is implementation-defined here, so measure the
    // penetration through the contact path, which has exact primitive-pair algorithms.
    fcl::CollisionRequestd creq(8, true);
    fcl::CollisionResultd cres;
    fcl::collide(o1, o2, creq, cres);
    d = 0.0;
    for (std::size_t i = 0; i < cres.numContacts(); ++i) {
      const fcl::Contactd& c = cres.getContact(i);
      if (q.signed_distance && -c.penetration_depth < d) d = -c.penetration_depth;
      pa = pb = c.pos;
    }
  }
  if (!q.best.found || d < q.best.distance) {
    q.best.found = true;
    q.best.distance = d;
    q.best.body = q.impl->bodies[a.body].name;
    q.best.other = q.impl->bodies[b.body].name;
    q.best.point_on_body = pa;
    q.best.point_on_other = pb;
  }
  dist = std::min(dist, q.best.distance);  // lets the broadphase prune farther subtrees
  return false;
}

}  // namespace

// --- CollisionMirror --------------------------------------------------------------------------

CollisionMirror::CollisionMirror(const SceneDesc& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto add_body = [&](const Body& b, const std::string& robot) {
    if (m.index.count(b.name) != 0)
      throw Error("collision mirror: scene '" + scene.name + "' has two bodies named '" + b.name +
                  "'");
    Impl::BodyEntry e;
    e.name = b.name;
    e.robot = robot;
    Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
    bool parent_fixed = true;
    if (!b.parent.empty()) {
      auto it = m.index.find(b.parent);
      if (it == m.index.end())
        throw Error("collision mirror: body '" + b.name + "' names parent '" + b.parent +
                    "', which is not an earlier body");
      parent = m.bodies[it->second].pose;
      parent_fixed = m.bodies[it->second].fixed;
    }
    e.pose = parent * b.pose.iso();
    e.fixed = parent_fixed && b.joint.type == Joint::Type::fixed && robot.empty();
    const int bi = static_cast<int>(m.bodies.size());
    for (const Shape& s : b.shapes) {
      if (!s.collide) continue;
      e.objects.push_back(static_cast<int>(m.objects.size()));
      e.shapes.push_back(s);
      m.objects.push_back(make_object(s, bi, b.name));
    }
    m.index.emplace(b.name, bi);
    m.bodies.push_back(std::move(e));
  };
  for (const Body& b : scene.bodies) add_body(b, "");
  for (const RobotRef& r : scene.robots) {
    std::vector<std::string>& names = m.robots[r.name];
    for (const Body& link : r.links) {
      add_body(link, r.name);
      names.push_back(link.name);
    }
  }

  m.fixed_world = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  m.moving = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  std::vector<fcl::CollisionObjectd*> fixed, moving;
  for (const Impl::BodyEntry& e : m.bodies) {
    for (int oi : e.objects) {
      ShapeObject& o = m.objects[oi];
      o.object->setUserData(&o.tag);  // objects no longer move in memory from here on
      place(o, e.pose);
      (e.fixed ? fixed : moving).push_back(o.object.get());
    }
  }
  m.fixed_world->registerObjects(fixed);
  m.moving->registerObjects(moving);
  m.fixed_world->setup();
  m.moving->setup();
}

CollisionMirror::~CollisionMirror() = default;
CollisionMirror::CollisionMirror(CollisionMirror&&) noexcept = default;
CollisionMirror& CollisionMirror::operator=(CollisionMirror&&) noexcept = default;

std::vector<std::string> CollisionMirror::body_names() const {
  std::vector<std::string> names;
  for (const auto& b : impl_->bodies) names.push_back(b.name);
  return names;
}

bool CollisionMirror::has_body(const std::string& name) const {
  return impl_->index.count(name) != 0;
}

std::vector<std::string> CollisionMirror::robot_links(const std::string& robot) const {
  auto it = impl_->robots.find(robot);
  return it == impl_->robots.end() ? std::vector<std::string>{} : it->second;
}

std::vector<Shape> CollisionMirror::shapes_of(const std::string& body) const {
  return impl_->bodies[impl_->body_index(body)].shapes;
}

void CollisionMirror::set_body_pose(const std::string& body,
                                    const Eigen::Isometry3d& world_from_body) {
  Impl& m = *impl_;
  Impl::BodyEntry& e = m.bodies[m.body_index(body)];
  e.pose = world_from_body;
  fcl::DynamicAABBTreeCollisionManagerd& manager = e.fixed ? *m.fixed_world : *m.moving;
  for (int oi : e.objects) {
    place(m.objects[oi], world_from_body);
    manager.update(m.objects[oi].object.get());  // refit the broadphase tree
  }
}

Eigen::Isometry3d CollisionMirror::body_pose(const std::string& body) const {
  return impl_->bodies[impl_->body_index(body)].pose;
}

std::vector<CollisionContact> CollisionMirror::collide(const std::vector<std::string>& bodies,
                                              const std::vector<std::string>& allowed,
                                              int max_contacts) const {
  const Impl& m = *impl_;
  const std::vector<char> query = m.mask(bodies, true);
  const std::vector<char> allow = m.mask(allowed, false);
  std::vector<CollisionContact> out;
  if (max_contacts == 0) return out;
  CollideQuery q{&m, &query, &allow,
                 fcl::CollisionRequestd(static_cast<std::size_t>(std::max(max_contacts, 1)), true),
                 &out};
  for (std::size_t bi = 0; bi < m.bodies.size(); ++bi) {
    if (query[bi] == 0) continue;
    for (int oi : m.bodies[bi].objects) {
      fcl::CollisionObjectd* o = m.objects[oi].object.get();
      m.for_each_manager([&](const fcl::DynamicAABBTreeCollisionManagerd& mgr) {
        mgr.collide(o, &q, collide_callback);
      });
    }
  }
  keep_deepest(out, max_contacts);
  return out;
}

bool CollisionMirror::in_collision(const std::vector<std::string>& bodies,
                                   const std::vector<std::string>& allowed) const {
  const Impl& m = *impl_;
  const std::vector<char> query = m.mask(bodies, true);
  const std::vector<char> allow = m.mask(allowed, false);
  std::vector<CollisionContact> out;
  CollideQuery q{&m, &query, &allow, fcl::CollisionRequestd(1, false), &out};
  q.stop_at_first = true;
  for (std::size_t bi = 0; bi < m.bodies.size() && !q.found; ++bi) {
    if (query[bi] == 0) continue;
    for (int oi : m.bodies[bi].objects) {
      fcl::CollisionObjectd* o = m.objects[oi].object.get();
      m.for_each_manager([&](const fcl::DynamicAABBTreeCollisionManagerd& mgr) {
        if (!q.found) mgr.collide(o, &q, collide_callback);
      });
    }
  }
  return q.found;
}

Proximity CollisionMirror::distance(const std::string& body, const std::vector<std::string>& ignore,
                                    bool signed_distance) const {
  const Impl& m = *impl_;
  const int bi = m.body_index(body);
  const std::vector<char> skip = m.mask(ignore, false);
  DistanceQuery q{&m, bi, &skip, signed_distance, {}};
  for (int oi : m.bodies[bi].objects) {
    fcl::CollisionObjectd* o = m.objects[oi].object.get();
    m.for_each_manager([&](const fcl::DynamicAABBTreeCollisionManagerd& mgr) {
      mgr.distance(o, &q, distance_callback);
    });
  }
  return q.best;
}

SweepHit CollisionMirror::sweep(const std::vector<Shape>& shapes,
                                const std::vector<Eigen::Isometry3d>& path,
                                const std::vector<std::string>& allowed,
                                const SweepOptions& options) const {
  const Impl& m = *impl_;
  SweepHit hit;
  std::vector<ShapeObject> swept;
  for (const Shape& s : shapes)
    if (s.collide) swept.push_back(make_object(s, -1, kSweptBody));
  for (ShapeObject& o : swept) o.object->setUserData(&o.tag);
  if (swept.empty() || path.empty()) return hit;

  const std::vector<char> none(m.bodies.size(), 0);
  const std::vector<char> allow = m.mask(allowed, false);
  std::vector<CollisionContact> contacts;
  CollideQuery q{&m, &none, &allow,
                 fcl::CollisionRequestd(static_cast<std::size_t>(std::max(options.max_contacts, 1)),
                                        true),
                 &contacts};

  auto collides_at = [&](const Eigen::Isometry3d& pose) {
    contacts.clear();
    q.found = false;
    for (ShapeObject& o : swept) {
      place(o, pose);
      m.for_each_manager([&](const fcl::DynamicAABBTreeCollisionManagerd& mgr) {
        mgr.collide(o.object.get(), &q, collide_callback);
      });
    }
    return q.found;
  };
  auto report = [&](int index, double fraction, const Eigen::Isometry3d& pose) {
    hit.hit = true;
    hit.index = index;
    hit.fraction = fraction;
    hit.pose = pose;
    for (const CollisionContact& c : contacts) hit.bodies.push_back(c.body_b);
    std::sort(hit.bodies.begin(), hit.bodies.end());
    hit.bodies.erase(std::unique(hit.bodies.begin(), hit.bodies.end()), hit.bodies.end());
    keep_deepest(contacts, options.max_contacts);
    hit.contacts = contacts;
    return hit;
  };

  if (collides_at(path[0])) return report(0, 1.0, path[0]);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Isometry3d& a = path[i - 1];
    const Eigen::Isometry3d& b = path[i];
    int steps = 1;
    if (options.max_step > 0) {
      const double length = (b.translation() - a.translation()).norm();
      steps = std::max(1, static_cast<int>(std::ceil(length / options.max_step)));
    }
    const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      if (k == steps) {
        pose = b;
      } else {
        pose.translate((1 - t) * a.translation() + t * b.translation());
        pose.rotate(qa.slerp(t, qb));
      }
      if (collides_at(pose)) return report(static_cast<int>(i), t, pose);
    }
  }
  return hit;
}

}  // namespace lwm
