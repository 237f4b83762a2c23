// The FCL mirror against analytic answers: box–sphere penetration depth, separation distance,
// moved bodies, allowed lists, and a sweep through a wall.
#include <lwm/collision.hpp>
#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <cmath>

using lwm::Vec3;

namespace {

lwm::Shape box(Vec3 half, std::string name = "") {
  lwm::Shape s;
  s.type = lwm::Shape::Type::box;
  s.size = half;
  s.name = std::move(name);
  return s;
}

lwm::Shape sphere(double r, std::string name = "") {
  lwm::Shape s;
  s.type = lwm::Shape::Type::sphere;
  s.size = Vec3(r, 0, 0);
  s.name = std::move(name);
  return s;
}

lwm::Body body(std::string name, Vec3 pos, std::vector<lwm::Shape> shapes, bool free = false) {
  lwm::Body b;
  b.name = std::move(name);
  b.pose.pos = pos;
  b.shapes = std::move(shapes);
  if (free) {
    b.joint.type = lwm::Joint::Type::free;
    b.mass = 0.1;
  }
  return b;
}

Eigen::Isometry3d at(Vec3 p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(p);
  return t;
}

/// A table top (static box, top face at z = 0), a free ball, a static wall at x = 0.5 and an
/// arm with two links.
lwm::SceneDesc scene() {
  lwm::SceneDesc s;
  s.name = "test";
  s.bodies.push_back(body("table", Vec3(0, 0, -0.05), {box(Vec3(1, 1, 0.05), "top")}));
  s.bodies.push_back(body("ball", Vec3(0, 0, 0.2), {sphere(0.05, "ball")}, true));
  s.bodies.push_back(body("wall", Vec3(0.5, 0, 0.3), {box(Vec3(0.01, 0.5, 0.3), "panel")}));
  lwm::Shape marker = sphere(0.5, "marker");
  marker.collide = false;  // visual only: must not be mirrored
  s.bodies.push_back(body("goal", Vec3(0, 0, 0.5), {marker}));
  lwm::RobotRef arm;
  arm.name = "arm";
  lwm::Body base = body("arm_base", Vec3(-0.8, 0, 0), {box(Vec3(0.05, 0.05, 0.05))});
  lwm::Body link = body("arm_link1", Vec3(0, 0, 0.3), {box(Vec3(0.02, 0.02, 0.1))});
  link.parent = "arm_base";
  link.joint.type = lwm::Joint::Type::hinge;
  arm.links = {base, link};
  s.robots.push_back(arm);
  return s;
}

}  // namespace

TEST(CollisionMirror, MirrorsBodiesAndRobotLinks) {
  lwm::CollisionMirror m(scene());
  EXPECT_EQ(m.body_names(), (std::vector<std::string>{"table", "ball", "wall", "goal", "arm_base",
                                                      "arm_link1"}));
  EXPECT_EQ(m.robot_links("arm"), (std::vector<std::string>{"arm_base", "arm_link1"}));
  EXPECT_TRUE(m.shapes_of("goal").empty());
  // Child poses compose with the parent: link1 sits 0.3 above the base.
  EXPECT_TRUE(m.body_pose("arm_link1").translation().isApprox(Vec3(-0.8, 0, 0.3)));
  EXPECT_THROW(m.set_body_pose("nosuch", at(Vec3::Zero())), lwm::Error);
  EXPECT_THROW(m.collide({"nosuch"}), lwm::Error);
}

TEST(CollisionMirror, BoxSphereContactDepth) {
  lwm::CollisionMirror m(scene());
  m.set_body_pose("ball", at(Vec3(0.1, 0.2, 0.03)));  // radius 0.05, table top at 0: 2 cm deep
  std::vector<lwm::CollisionContact> c = m.collide({"ball"});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].body_a, "ball");
  EXPECT_EQ(c[0].body_b, "table");
  EXPECT_EQ(c[0].shape_b, "top");
  EXPECT_NEAR(c[0].depth, 0.02, 1e-6);
  EXPECT_NEAR(c[0].normal.z(), -1.0, 1e-6);  // from the ball (a) towards the table (b)
  EXPECT_NEAR(c[0].point.x(), 0.1, 1e-6);
  EXPECT_NEAR(c[0].point.y(), 0.2, 1e-6);
  EXPECT_TRUE(m.in_collision({"ball"}));
  // Signed distance is minus the depth.
  lwm::Proximity p = m.distance("ball");
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.other, "table");
  EXPECT_NEAR(p.distance, -0.02, 1e-6);
  EXPECT_EQ(m.distance("ball", {}, false).distance, 0.0);
}

TEST(CollisionMirror, SeparatedDistanceMatchesAnalyticValue) {
  lwm::CollisionMirror m(scene());
  // Ball centre 0.2 above the table top, radius 0.05: 0.15 to the table; wall face at x = 0.49.
  m.set_body_pose("ball", at(Vec3(0.0, 0.0, 0.2)));
  lwm::Proximity p = m.distance("ball");
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.other, "table");
  EXPECT_NEAR(p.distance, 0.15, 1e-6);
  EXPECT_NEAR(p.point_on_body.z(), 0.15, 1e-4);
  EXPECT_NEAR(p.point_on_other.z(), 0.0, 1e-4);
  // Ignoring the table, the wall is next: 0.49 - 0.05.
  lwm::Proximity w = m.distance("ball", {"table"});
  EXPECT_EQ(w.other, "wall");
  EXPECT_NEAR(w.distance, 0.44, 1e-6);
  EXPECT_FALSE(m.distance("ball", {"table", "wall", "arm_base", "arm_link1"}).found);
  EXPECT_TRUE(m.collide({"ball"}).empty());
  EXPECT_FALSE(m.in_collision({"ball"}));
}

TEST(CollisionMirror, MovedBodyIsSeen) {
  lwm::CollisionMirror m(scene());
  EXPECT_TRUE(m.collide({"arm_link1"}).empty());
  // Drive the link into the wall (a dynamic body against the static world) ...
  m.set_body_pose("arm_link1", at(Vec3(0.5, 0.0, 0.3)));
  std::vector<lwm::CollisionContact> c = m.collide({"arm_link1"});
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].body_b, "wall");
  // ... then the ball onto the link (two moving bodies), then everything apart again.
  m.set_body_pose("ball", at(Vec3(0.5, 0.0, 0.43)));
  bool ball_hits_link = false;
  for (const auto& k : m.collide({"ball"})) ball_hits_link |= k.body_b == "arm_link1";
  EXPECT_TRUE(ball_hits_link);
  m.set_body_pose("arm_link1", at(Vec3(-0.8, 0.0, 0.3)));
  m.set_body_pose("ball", at(Vec3(0.0, 0.0, 0.2)));
  EXPECT_TRUE(m.collide({"arm_link1", "ball"}).empty());
  // A static body can be moved too (its broadphase tree is refitted).
  m.set_body_pose("wall", at(Vec3(0.0, 0.0, 0.2)));
  c = m.collide({"ball"});
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].body_b, "wall");
}

TEST(CollisionMirror, AllowedListSuppressesAContact) {
  lwm::CollisionMirror m(scene());
  m.set_body_pose("ball", at(Vec3(0.46, 0.0, 0.03)));  // in the table and touching the wall
  std::vector<lwm::CollisionContact> both = m.collide({"ball"});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_GE(both[0].depth, both[1].depth);  // deepest first
  std::vector<lwm::CollisionContact> c = m.collide({"ball"}, {"table"});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].body_b, "wall");
  EXPECT_NEAR(c[0].depth, 0.46 + 0.05 - 0.49, 1e-6);
  EXPECT_TRUE(m.collide({"ball"}, {"table", "wall", "not_in_this_scene"}).empty());
  EXPECT_EQ(m.collide({"ball"}, {}, 1).size(), 1u);  // max_contacts is a total
  EXPECT_TRUE(m.collide({"ball"}, {}, 0).empty());
  // Pairs inside the query set are not contacts with "the rest".
  m.set_body_pose("arm_link1", at(Vec3(0.46, 0.0, 0.1)));
  for (const auto& k : m.collide({"ball", "arm_link1"}, {"table", "wall"}))
    ADD_FAILURE() << k.body_a << " vs " << k.body_b;
}

TEST(CollisionMirror, SweepFindsFirstCollidingIndexAcrossAWall) {
  lwm::CollisionMirror m(scene());
  // A 2 cm gripper block carried along x at z = 0.3, in 10 cm steps: the wall spans
  // x in [0.49, 0.51], so pose 5 (x = 0.5) is the first to touch it.
  std::vector<lwm::Shape> gripper = {box(Vec3(0.01, 0.01, 0.01), "finger")};
  std::vector<Eigen::Isometry3d> path;
  for (int i = 0; i <= 8; ++i) path.push_back(at(Vec3(0.1 * i, 0.0, 0.3)));
  lwm::SweepHit h = m.sweep(gripper, path);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.index, 5);
  EXPECT_EQ(h.bodies, std::vector<std::string>{"wall"});
  ASSERT_FALSE(h.contacts.empty());
  EXPECT_EQ(h.contacts[0].body_a, "<swept>");
  EXPECT_EQ(h.contacts[0].shape_a, "finger");
  // Steps of 25 cm jump over the 2 cm wall; subdividing finds it on the segment into pose 2.
  std::vector<Eigen::Isometry3d> coarse = {at(Vec3(0.1, 0, 0.3)), at(Vec3(0.35, 0, 0.3)),
                                           at(Vec3(0.6, 0, 0.3)), at(Vec3(0.85, 0, 0.3))};
  EXPECT_FALSE(m.sweep(gripper, coarse).hit);
  lwm::SweepOptions fine;
  fine.max_step = 0.01;
  lwm::SweepHit f = m.sweep(gripper, coarse, {}, fine);
  ASSERT_TRUE(f.hit);
  EXPECT_EQ(f.index, 2);
  EXPECT_GT(f.fraction, 0.0);
  EXPECT_LT(f.fraction, 1.0);
  EXPECT_NEAR(f.pose.translation().x(), 0.48, 0.011);
  // Allowed bodies are passed through.
  EXPECT_FALSE(m.sweep(gripper, path, {"wall"}).hit);
  // A path starting inside the table collides at index 0.
  lwm::SweepHit low = m.sweep(gripper, {at(Vec3(0, 0, 0.005)), at(Vec3(0, 0, 0.3))});
  EXPECT_TRUE(low.hit);
  EXPECT_EQ(low.index, 0);
  EXPECT_EQ(low.bodies, std::vector<std::string>{"table"});
}

TEST(CollisionMirror, CylindersAndCapsulesLieAlongZ) {
  lwm::SceneDesc s;
  lwm::Shape cyl;
  cyl.type = lwm::Shape::Type::cylinder;
  cyl.size = Vec3(0.05, 0.2, 0);  // radius 5 cm, half length 20 cm
  lwm::Shape cap = cyl;
  cap.type = lwm::Shape::Type::capsule;
  s.bodies.push_back(body("post", Vec3(0, 0, 0), {cyl}));
  s.bodies.push_back(body("rod", Vec3(1, 0, 0), {cap}));
  s.bodies.push_back(body("probe", Vec3(0, 0, 1), {sphere(0.01)}, true));
  lwm::CollisionMirror m(s);
  m.set_body_pose("probe", at(Vec3(0, 0, 0.3)));  // 0.1 above the cylinder's end cap
  EXPECT_NEAR(m.distance("probe").distance, 0.09, 1e-6);
  m.set_body_pose("probe", at(Vec3(1, 0, 0.3)));  // 0.1 above the capsule's straight part,
  EXPECT_NEAR(m.distance("probe").distance, 0.04, 1e-6);  // whose hemisphere adds 5 cm
  lwm::Shape bad = box(Vec3(0.1, 0, 0.1));
  lwm::SceneDesc broken;
  broken.bodies.push_back(body("flat", Vec3::Zero(), {bad}));
  EXPECT_THROW(lwm::CollisionMirror{broken}, lwm::Error);
}
