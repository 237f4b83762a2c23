// Scene XML and URDF loading: what comes out, and errors that name file:line:key.
#include <lwm/error.hpp>
#include <lwm/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kAssets = LWM_ASSET_DIR;

// Writes `text` to a fresh file in a per-process temp folder and returns its path.
fs::path write(const std::string& name, const std::string& text) {
  static const lwm_test::TempDir temp("lwm-scene-test");
  const fs::path& dir = temp.path();
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// The ConfigError raised by loading `text`, which the test expects.
lwm::ConfigError scene_error(const std::string& text) {
  const fs::path p = write("bad.xml", text);
  try {
    lwm::load_scene(p, kAssets);
  } catch (const lwm::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return lwm::ConfigError("", 0, "", "");
}

}  // namespace

TEST(SceneLoader, ReadsTheReachScene) {
  const lwm::SceneDesc s = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  EXPECT_EQ(s.name, "metaworld/reach");
  const lwm::Body* table = s.find("table");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->joint.type, lwm::Joint::Type::fixed);
  ASSERT_FALSE(table->shapes.empty());
  const lwm::Shape& top = table->shapes.front();
  EXPECT_EQ(top.type, lwm::Shape::Type::box);
  EXPECT_TRUE(top.size.isApprox(lwm::Vec3(0.7, 0.4, 0.027)));
  // Table surface at z = 0: body at z 0, top box centred 0.027 below with half height 0.027.
  EXPECT_NEAR(table->pose.pos.z() + top.pose.pos.z() + top.size.z(), 0.0, 1e-12);

  const lwm::Body* puck = s.find("puck");
  ASSERT_NE(puck, nullptr);
  EXPECT_EQ(puck->joint.type, lwm::Joint::Type::free);
  EXPECT_DOUBLE_EQ(puck->mass, 0.75);
  EXPECT_EQ(puck->shapes.at(0).type, lwm::Shape::Type::cylinder);
  EXPECT_TRUE(puck->shapes.at(0).size.head<2>().isApprox(Eigen::Vector2d(0.02, 0.02)));

  ASSERT_EQ(s.robots.size(), 1u);
  const lwm::RobotRef& r = s.robots[0];
  ASSERT_FALSE(r.links.empty());
  EXPECT_EQ(r.links[0].name, "right_arm_base_link");
  EXPECT_TRUE(r.links[0].pose.pos.isApprox(lwm::Vec3(0, 0.25, 0.15)));  // base pose applied
  EXPECT_NE(s.find("tcp"), nullptr) << "find() also sees robot links";
  EXPECT_EQ(s.find("nothing"), nullptr);
}

TEST(SceneLoader, JointsGeomsSitesAndNesting) {
  const fs::path p = write("ok.xml", R"(<scene name="t" gravity="0 0 -1">
  <body name="base" pos="1 2 3" euler="0 0 1.5707963267948966">
    <geom type="box" size="0.1 0.2 0.3" friction="0.5" collide="false"/>
    <body name="door" pos="0 0.1 0" mass="2" inertia="0.1 0.2 0.3">
      <joint type="hinge" axis="0 0 2" range="-1 0.5" damping="3" stiffness="4" springref="0.25" friction="0.1"/>
      <geom type="capsule" size="0.02 0.1" quat="0 1 0 0"/>
      <site name="handle" pos="0.1 0 0"/>
    </body>
  </body>
  <body name="drawer" parent="base" mass="1"><joint name="slide" type="slide" axis="1 0 0" range="0 0.2"/>
    <geom type="sphere" size="0.05"/></body>
</scene>)");
  const lwm::SceneDesc s = lwm::load_scene(p, kAssets);
  EXPECT_TRUE(s.gravity.isApprox(lwm::Vec3(0, 0, -1)));
  ASSERT_EQ(s.bodies.size(), 3u);
  const lwm::Body& base = s.bodies[0];
  EXPECT_TRUE((base.pose.rot * lwm::Vec3::UnitX()).isApprox(lwm::Vec3::UnitY(), 1e-12)) << "yaw +90°";
  EXPECT_FALSE(base.shapes[0].collide);
  EXPECT_DOUBLE_EQ(base.shapes[0].friction, 0.5);
  const lwm::Body& door = s.bodies[1];
  EXPECT_EQ(door.parent, "base") << "nesting sets the parent";
  EXPECT_EQ(door.joint.name, "door") << "a joint's name defaults to its body's";
  EXPECT_EQ(door.joint.type, lwm::Joint::Type::hinge);
  EXPECT_TRUE(door.joint.axis.isApprox(lwm::Vec3::UnitZ())) << "axes are normalised";
  EXPECT_TRUE(door.joint.limited);
  EXPECT_DOUBLE_EQ(door.joint.lower, -1);
  EXPECT_DOUBLE_EQ(door.joint.upper, 0.5);
  EXPECT_DOUBLE_EQ(door.joint.damping, 3);
  EXPECT_DOUBLE_EQ(door.joint.stiffness, 4);
  EXPECT_DOUBLE_EQ(door.joint.spring_ref, 0.25);
  EXPECT_DOUBLE_EQ(door.joint.friction, 0.1);
  EXPECT_TRUE(door.inertia.isApprox(lwm::Vec3(0.1, 0.2, 0.3)));
  EXPECT_EQ(door.shapes[0].type, lwm::Shape::Type::capsule);
  ASSERT_EQ(door.sites.size(), 1u);
  EXPECT_EQ(door.sites[0].name, "handle");
  EXPECT_EQ(s.bodies[2].parent, "base");
  EXPECT_EQ(s.bodies[2].joint.name, "slide");
  EXPECT_EQ(s.bodies[2].joint.type, lwm::Joint::Type::slide);
}

TEST(SceneLoader, ErrorsNameFileLineAndKey) {
  {
    auto e = scene_error("<scene>\n  <body name=\"a\" poss=\"0 0 0\"/>\n</scene>");
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.key, "body.poss");
    EXPECT_NE(std::string(e.what()).find("bad.xml:2: body.poss: unknown attribute; did you mean 'pos'?"),
              std::string::npos)
        << e.what();
  }
  {
    auto e = scene_error("<scene>\n<body name=\"a\">\n  <geom type=\"box\" size=\"0.1 x 0.1\"/>\n</body></scene>");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, "geom.size");
  }
  {
    auto e = scene_error("<scene><body name=\"a\"><geom type=\"box\" size=\"0.1 0.1\"/></body></scene>");
    EXPECT_EQ(e.key, "geom.size");
    EXPECT_NE(e.problem.find("expected 3 number(s), got 2"), std::string::npos) << e.problem;
  }
  {
    auto e = scene_error("<scene>\n<body name=\"a\" parent=\"ghost\"/>\n</scene>");
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.key, "body.parent");
    EXPECT_NE(e.problem.find("no body named 'ghost'"), std::string::npos);
  }
  {
    auto e = scene_error("<scene>\n<body name=\"a\"/>\n<body name=\"a\"/>\n</scene>");
    EXPECT_EQ(e.key, "body.name");
    EXPECT_NE(e.problem.find("duplicate"), std::string::npos);
  }
  {
    auto e = scene_error("<scene>\n<body name=\"a\" mass=\"1\">\n<joint type=\"ball\"/>\n</body></scene>");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, "joint.type");
  }
  {
    auto e = scene_error("<scene><body name=\"a\"><joint type=\"hinge\"/></body></scene>");
    EXPECT_EQ(e.key, "body.mass") << "a moving body needs mass";
  }
  {
    auto e = scene_error("<scene><body name=\"a\" mass=\"1\"><joint type=\"slide\" range=\"1 0\"/></body></scene>");
    EXPECT_EQ(e.key, "joint.range");
  }
  {
    auto e = scene_error("<scene><body name=\"a\" quat=\"0 0 0 0\"/></scene>");
    EXPECT_EQ(e.key, "body.quat");
  }
  {
    auto e = scene_error("<scene>\n\n<robot name=\"r\" urdf=\"robots/none.urdf\"/></scene>");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, "robot.urdf");
  }
  {
    auto e = scene_error("<scene><thing/></scene>");
    EXPECT_EQ(e.key, "<thing>");
  }
  {
    auto e = scene_error("<scene>\n<body name=\"a\">\n</scene>");
    EXPECT_EQ(e.key, "xml") << "malformed XML is reported with its line";
    EXPECT_GT(e.line, 0);
  }
}

TEST(SceneLoader, IncludesAndTheirErrors) {
  // Shared parts come from included files, relative to the including file.
  const fs::path dir = write("parts.xml", R"(<scene name="parts">
  <body name="table"><geom type="box" size="1 1 0.01"/></body>
</scene>)").parent_path();
  std::ofstream(dir / "top.xml") << "<scene name=\"top\">\n  <include file=\"parts.xml\"/>\n"
                                    "  <body name=\"cup\" parent=\"table\" pos=\"0 0 0.1\"/>\n</scene>";
  const lwm::SceneDesc s = lwm::load_scene(dir / "top.xml", kAssets);
  EXPECT_EQ(s.name, "top") << "name and gravity come from the top file";
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[0].name, "table");
  EXPECT_EQ(s.bodies[1].parent, "table");

  // An error inside an included file names that file and its line.
  std::ofstream(dir / "broken.xml") << "<scene>\n\n  <body name=\"x\" mas=\"1\"/>\n</scene>";
  std::ofstream(dir / "uses.xml") << "<scene><include file=\"broken.xml\"/></scene>";
  try {
    lwm::load_scene(dir / "uses.xml", kAssets);
    FAIL();
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(fs::path(e.file).filename(), "broken.xml");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, "body.mas");
  }
  std::ofstream(dir / "loop.xml") << "<scene>\n<include file=\"loop.xml\"/>\n</scene>";
  try {
    lwm::load_scene(dir / "loop.xml", kAssets);
    FAIL();
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.key, "include.file");
    EXPECT_EQ(e.line, 2);
  }
  std::ofstream(dir / "twice.xml") << "<scene>\n<include file=\"parts.xml\"/>\n<include file=\"parts.xml\"/>\n</scene>";
  try {
    lwm::load_scene(dir / "twice.xml", kAssets);
    FAIL();
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.key, "body.name") << "a part included twice duplicates its bodies";
    EXPECT_EQ(fs::path(e.file).filename(), "parts.xml");
  }
}

TEST(UrdfLoader, ReadsTheSawyer) {
  const auto links = lwm::load_urdf(kAssets / "robots/sawyer.urdf");
  ASSERT_FALSE(links.empty());
  EXPECT_EQ(links.front().name, "right_arm_base_link");
  EXPECT_TRUE(links.front().parent.empty());
  int hinges = 0, slides = 0;
  for (const auto& l : links) {
    hinges += l.joint.type == lwm::Joint::Type::hinge;
    slides += l.joint.type == lwm::Joint::Type::slide;
  }
  EXPECT_EQ(hinges, 7);
  EXPECT_EQ(slides, 2);
  // Parents come first.
  for (std::size_t i = 1; i < links.size(); ++i) {
    bool seen = false;
    for (std::size_t j = 0; j < i; ++j) seen = seen || links[j].name == links[i].parent;
    EXPECT_TRUE(seen) << links[i].name;
  }
  auto get = [&](const std::string& n) -> const lwm::Body& {
    for (const auto& l : links)
      if (l.name == n) return l;
    throw std::runtime_error(n);
  };
  const lwm::Body& l1 = get("right_l1");
  EXPECT_EQ(l1.joint.name, "right_j1");
  EXPECT_TRUE(l1.pose.pos.isApprox(lwm::Vec3(0.081, 0.05, 0.237)));
  EXPECT_NEAR(l1.joint.lower, -3.8095, 1e-12);
  EXPECT_NEAR(l1.joint.upper, 2.2736, 1e-12);
  EXPECT_DOUBLE_EQ(l1.joint.max_effort, 80);
  EXPECT_EQ(l1.shapes.at(0).type, lwm::Shape::Type::capsule) << "cylinder named capsule_*";
  EXPECT_GT(l1.mass, 0);
  EXPECT_GT(l1.inertia.minCoeff(), 0);
  const lwm::Body& pad = get("rightpad");
  EXPECT_DOUBLE_EQ(pad.shapes.at(0).friction, 2.0) << "<contact><lateral_friction>";
  const lwm::Body& claw = get("rightclaw");
  EXPECT_EQ(claw.joint.type, lwm::Joint::Type::slide);
  EXPECT_DOUBLE_EQ(claw.joint.lower, 0.0);
  EXPECT_DOUBLE_EQ(claw.joint.upper, 0.04);
  EXPECT_TRUE(get("tcp").shapes.empty());
}

TEST(UrdfLoader, ReadsThePandaWithItsMimicAndHandYaw) {
  const auto links = lwm::load_urdf(kAssets / "robots/panda.urdf");
  auto get = [&](const std::string& n) -> const lwm::Body& {
    for (const auto& l : links)
      if (l.name == n) return l;
    throw std::runtime_error(n);
  };
  EXPECT_EQ(get("panda_rightfinger").joint.mimic, "panda_finger_joint1");
  EXPECT_NEAR(get("panda_link4").joint.upper, -0.0698, 1e-12);
  const Eigen::AngleAxisd yaw(get("panda_hand").pose.rot);
  EXPECT_NEAR(yaw.angle(), M_PI / 4, 1e-9);
  EXPECT_NEAR(std::abs(yaw.axis().z()), 1.0, 1e-9);
}

TEST(UrdfLoader, ErrorsNameTheUrdfAndLine) {
  const fs::path p = write("mesh.urdf", R"(<robot name="r">
  <link name="a">
    <collision>
      <geometry><mesh filename="a.stl"/></geometry>
    </collision>
  </link>
</robot>)");
  try {
    lwm::load_urdf(p);
    FAIL() << "meshes must be rejected";
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.file, p.string());
    EXPECT_EQ(e.line, 4);
    EXPECT_EQ(e.key, "geometry.mesh");
  }
  const fs::path q = write("massless.urdf", R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  try {
    lwm::load_urdf(q);
    FAIL() << "a moving massless link must be rejected";
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, "link.inertial");
  }
}

// Found by tools/fuzz/scene_urdf_fuzz.cpp: an axis or quaternion with a component near the
// largest double overflowed its norm, and normalizing it gave zeros: a hinge about no axis, a
// rotation that is no rotation. Both loaders now normalize without overflow.
TEST(SceneLoader, HugeAxesAndQuaternionsAreNormalizedNotZeroed) {
  const fs::path p = write("huge.xml", R"(<scene name="huge">
  <body name="lid" quat="1e200 0 0 1e200" mass="1">
    <joint type="hinge" axis="0 1e308 0"/>
    <geom type="box" size="0.1 0.1 0.1" quat="0 0 -1e300 0"/>
  </body>
</scene>)");
  const lwm::SceneDesc scene = lwm::load_scene(p, kAssets);
  const lwm::Body& lid = scene.bodies.at(0);
  EXPECT_TRUE(lid.joint.axis.isApprox(lwm::Vec3::UnitY())) << lid.joint.axis.transpose();
  EXPECT_NEAR(lid.pose.rot.w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(lid.pose.rot.z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(lid.shapes.at(0).pose.rot.y(), -1.0, 1e-12);
  EXPECT_NE(scene_error(R"(<scene><body name="b" quat="1e-300 0 0 0"/></scene>)").problem.find("zero length"),
            std::string::npos);
}

TEST(UrdfLoader, AHugeJointAxisIsNormalizedNotZeroed) {
  const fs::path p = write("huge.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="arm"/>
    <axis xyz="1e308 0 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.2"/></joint>
</robot>)");
  const std::vector<lwm::Body> links = lwm::load_urdf(p);
  ASSERT_EQ(links.size(), 2u);
  EXPECT_TRUE(links[1].joint.axis.isApprox(lwm::Vec3::UnitX())) << links[1].joint.axis.transpose();
}
