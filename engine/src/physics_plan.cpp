// The body-tree plan of a PhysicsWorld (engine/src/physics_world.cpp has the overview): bodies
// lumped into nodes, nodes grouped into multibody trees, and each node's mass properties, Bullet
// frame and collision children. Fixed for the life of the world.
#include "physics_world_impl.hpp"

#include "bullet_conversions.hpp"
#include "mass_properties.hpp"

#include <algorithm>

namespace lwm {

using physics_detail::frame;

void PhysicsWorld::Impl::plan() {
  for (const Body& x : scene.bodies) bodies.push_back(&x);
  for (const RobotRef& r : scene.robots)
    for (const Body& x : r.links) bodies.push_back(&x);
  const int n = static_cast<int>(bodies.size());
  std::vector<int> parent(n, -1), node_of(n, -1);
  for (int i = 0; i < n; ++i) {
    const Body& x = *bodies[i];
    if (!body_ids.emplace(x.name, i).second) fail("duplicate body name '" + x.name + "'");
    if (!x.parent.empty()) {
      auto it = body_ids.find(x.parent);
      if (it == body_ids.end())
        fail("body '" + x.name + "': parent '" + x.parent + "' is not declared before it");
      parent[i] = it->second;
    }
    for (const Site& s : x.sites) {
      if (!site_ids.emplace(s.name, static_cast<int>(sites.size())).second)
        fail("duplicate site name '" + s.name + "'");
      sites.emplace_back(i, s.pos);
    }
  }

  // Nodes: roots, moving bodies and free bodies start one; fixed children join their parent's.
  places.resize(n);
  for (int i = 0; i < n; ++i) {
    const Body& x = *bodies[i];
    const bool moving = x.joint.type == Joint::Type::hinge || x.joint.type == Joint::Type::slide;
    if (x.joint.type == Joint::Type::free && parent[i] >= 0)
      fail("body '" + x.name + "': a free joint only hangs from the world");
    if (parent[i] < 0 || moving) {
      Node nd;
      nd.body = i;
      nd.members = {i};
      nd.member_pose = {Eigen::Isometry3d::Identity()};
      nd.kind = parent[i] < 0 ? (x.joint.type == Joint::Type::free ? Kind::rigid : Kind::fixed)
                              : Kind::link;
      nd.parent = parent[i] < 0 ? -1 : node_of[parent[i]];
      nd.world = parent[i] < 0 ? x.pose.iso()
                               : nodes[node_of[parent[i]]].world *
                                     nodes[node_of[parent[i]]].member_pose[0] *
                                     pose_in_node(parent[i], node_of) * x.pose.iso();
      node_of[i] = static_cast<int>(nodes.size());
      nodes.push_back(nd);
      if (moving) {
        if (x.mass <= 0) fail("body '" + x.name + "' moves and needs a mass > 0");
        joint_ids.emplace(x.joint.name, static_cast<int>(joints.size()));
        joints.push_back({i, node_of[i]});
      }
    } else {
      const int nd = node_of[parent[i]];
      node_of[i] = nd;
      nodes[nd].members.push_back(i);
      nodes[nd].member_pose.push_back(pose_in_node(parent[i], node_of) * x.pose.iso());
    }
  }
  if (joint_ids.size() != joints.size()) fail("two joints share a name");

  // Trees: a fixed root with moving descendants is a multibody base.
  std::vector<int> root_of(nodes.size(), -1);
  for (std::size_t k = 0; k < nodes.size(); ++k)
    root_of[k] = nodes[k].parent < 0 ? static_cast<int>(k) : root_of[nodes[k].parent];
  std::map<int, int> tree_of_root;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    Node& nd = nodes[k];
    if (nd.kind != Kind::link) continue;
    Node& root = nodes[root_of[k]];
    if (root.kind == Kind::rigid)
      fail("body '" + bodies[nd.body]->name + "' hangs by a joint from free body '" +
           bodies[root.body]->name + "' (not supported: give the free body a fixed root)");
    auto [it, fresh] = tree_of_root.emplace(root_of[k], static_cast<int>(trees.size()));
    if (fresh) {
      trees.push_back({root_of[k], {}});
      root.kind = Kind::base;
      root.tree = it->second;
    }
    nd.tree = it->second;
    nd.link = static_cast<int>(trees[it->second].links.size());
    trees[it->second].links.push_back(static_cast<int>(k));
  }

  for (std::size_t k = 0; k < nodes.size(); ++k) finish_node(static_cast<int>(k));
  for (int i = 0; i < n; ++i) {
    const Node& nd = nodes[node_of[i]];
    places[i].node = node_of[i];
    const auto it = std::find(nd.members.begin(), nd.members.end(), i);
    places[i].frame_from_body =
        nd.body_from_frame.inverse() * nd.member_pose[it - nd.members.begin()];
  }
  torque.assign(joints.size(), 0.0);
  inv_mass.assign(joints.size(), 0.0);
}

// Pose of body i in the frame of its node's own body.
Eigen::Isometry3d PhysicsWorld::Impl::pose_in_node(int i, const std::vector<int>& node_of) const {
  const Node& nd = nodes[node_of[i]];
  const auto it = std::find(nd.members.begin(), nd.members.end(), i);
  return nd.member_pose[it - nd.members.begin()];
}

// Mass properties, the Bullet frame and the collision children of a node.
void PhysicsWorld::Impl::finish_node(int k) {
  Node& nd = nodes[k];
  MassProps sum;
  for (std::size_t m = 0; m < nd.members.size(); ++m)
    sum = combined(sum, transformed(body_mass_props(*bodies[nd.members[m]]), nd.member_pose[m]));
  nd.mass = sum.mass;
  if (nd.kind == Kind::rigid || nd.kind == Kind::link) {
    if (sum.mass <= 0) fail("body '" + bodies[nd.body]->name + "' has no mass");
    Eigen::Quaterniond rot;
    principal_axes(sum.inertia, nd.moments, rot);
    // Featherstone needs positive moments; a point mass gets a tiny sphere's.
    nd.moments = nd.moments.cwiseMax(1e-9 + 1e-6 * sum.mass);
    nd.body_from_frame = frame(sum.com, rot);
  } else {
    nd.moments = Vec3::Zero();
    nd.body_from_frame = Eigen::Isometry3d::Identity();  // fixed: frame = body frame
  }
  for (std::size_t m = 0; m < nd.members.size(); ++m) {
    const Body& x = *bodies[nd.members[m]];
    for (std::size_t s = 0; s < x.shapes.size(); ++s) {
      if (!x.shapes[s].collide) continue;
      nd.collider.friction.push_back(x.shapes[s].friction);
      nd.collider.body.push_back(nd.members[m]);
      nd.collider.shape.push_back(static_cast<int>(s));
    }
  }
}

}  // namespace lwm
