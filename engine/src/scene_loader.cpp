// Reads our scene XML (docs/scene-format.md) into a SceneDesc. Every error names file:line:key.
#include <lwm/error.hpp>
#include <lwm/scene.hpp>

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace lwm {

const Body* SceneDesc::find(const std::string& body) const {
  for (const Body& b : bodies)
    if (b.name == body) return &b;
  for (const RobotRef& r : robots)
    for (const Body& b : r.links)
      if (b.name == body) return &b;
  return nullptr;
}

namespace {

using tinyxml2::XMLElement;

class SceneReader {
 public:
  explicit SceneReader(std::filesystem::path assets) : assets_(std::move(assets)) {}

  SceneDesc read(const std::filesystem::path& file) {
    SceneDesc scene;
    scene.source = file;
    std::vector<std::filesystem::path> stack;
    read_file(file, scene, stack);
    link_parents(scene);
    return scene;
  }

 private:
  struct Where {
    std::filesystem::path file;
    int line = 0;
  };

  // Reads one file into `scene`; <include> recurses with the included file as file_.
  void read_file(const std::filesystem::path& file, SceneDesc& scene,
                 std::vector<std::filesystem::path>& stack) {
    const std::filesystem::path outer = file_;
    file_ = file;
    tinyxml2::XMLDocument doc;
    if (!std::filesystem::exists(file_))
      throw ConfigError(file_.string(), 0, "scene", "file does not exist");
    if (doc.LoadFile(file_.string().c_str()) != tinyxml2::XML_SUCCESS)
      throw ConfigError(file_.string(), doc.ErrorLineNum(), "xml",
                        std::string("not well-formed XML: ") + doc.ErrorStr());
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string(root->Name()) != "scene")
      fail(root, "scene", "the root element must be <scene>");
    check_attributes(root, {"name", "gravity"});
    if (stack.empty()) {  // name and gravity come from the top file only
      scene.name = text(root, "name", file_.stem().string());
      if (root->Attribute("gravity")) scene.gravity = vec3(root, "gravity");
    }
    stack.push_back(std::filesystem::weakly_canonical(file_));

    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "body") {
        read_body(e, "", scene);
      } else if (tag == "robot") {
        scene.robots.push_back(read_robot(e));
        robot_where_.push_back({file_, e->GetLineNum()});
      } else if (tag == "include") {
        check_attributes(e, {"file"});
        const std::filesystem::path rel = required(e, "file");
        const std::filesystem::path inc = rel.is_absolute() ? rel : file_.parent_path() / rel;
        if (!std::filesystem::exists(inc))
          fail(e, "include.file", "'" + inc.string() + "' does not exist");
        for (const auto& open : stack)
          if (open == std::filesystem::weakly_canonical(inc))
            fail(e, "include.file", "'" + inc.string() + "' includes itself");
        read_file(inc, scene, stack);
      } else {
        fail(e, "<" + tag + ">",
             "unknown element in <scene>; expected <body>, <robot> or <include>");
      }
    }
    stack.pop_back();
    file_ = outer;
  }

  [[noreturn]] void fail(const XMLElement* e, const std::string& key,
                         const std::string& problem) const {
    throw ConfigError(file_.string(), e ? e->GetLineNum() : 0, key, problem);
  }

  static std::string key(const XMLElement* e, const char* attr) {
    return std::string(e->Name()) + "." + attr;
  }

  void check_attributes(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      bool ok = false;
      for (const auto& n : allowed) ok = ok || n == name;
      if (ok) continue;
      std::string hint = closest_name(name, allowed);
      std::string problem = "unknown attribute";
      if (!hint.empty()) problem += "; did you mean '" + hint + "'?";
      else {
        problem += "; allowed:";
        for (const auto& n : allowed) problem += " " + n;
      }
      fail(e, key(e, name.c_str()), problem);
    }
  }

  std::string text(const XMLElement* e, const char* attr, const std::string& fallback) const {
    const char* v = e->Attribute(attr);
    return v ? std::string(v) : fallback;
  }

  std::string required(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (v == nullptr || *v == '\0') fail(e, key(e, attr), "required attribute is missing");
    return v;
  }

  std::vector<double> numbers(const XMLElement* e, const char* attr) const {
    const std::string v = required(e, attr);
    std::vector<double> out;
    const char* p = v.c_str();
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\n' || *p == ',') ++p;
      if (*p == '\0') break;
      char* end = nullptr;
      double d = std::strtod(p, &end);
      if (end == p || !std::isfinite(d))
        fail(e, key(e, attr), "'" + v + "' is not a list of finite numbers");
      out.push_back(d);
      p = end;
    }
    return out;
  }

  std::vector<double> numbers(const XMLElement* e, const char* attr, std::size_t n) const {
    std::vector<double> v = numbers(e, attr);
    if (v.size() != n)
      fail(e, key(e, attr),
           "expected " + std::to_string(n) + " number(s), got " + std::to_string(v.size()));
    return v;
  }

  double number(const XMLElement* e, const char* attr, double fallback) const {
    if (!e->Attribute(attr)) return fallback;
    return numbers(e, attr, 1)[0];
  }

  double non_negative(const XMLElement* e, const char* attr, double fallback) const {
    double v = number(e, attr, fallback);
    if (v < 0) fail(e, key(e, attr), "must not be negative");
    return v;
  }

  Vec3 vec3(const XMLElement* e, const char* attr) const {
    auto v = numbers(e, attr, 3);
    return {v[0], v[1], v[2]};
  }

  bool flag(const XMLElement* e, const char* attr, bool fallback) const {
    if (!e->Attribute(attr)) return fallback;
    const std::string v = e->Attribute(attr);
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail(e, key(e, attr), "'" + v + "' is not a boolean (true/false)");
  }

  // pos + (quat w x y z | euler roll pitch yaw, URDF rpy convention).
  Pose pose(const XMLElement* e) const {
    Pose p;
    if (e->Attribute("pos")) p.pos = vec3(e, "pos");
    if (e->Attribute("quat") && e->Attribute("euler"))
      fail(e, key(e, "euler"), "give either quat or euler, not both");
    if (e->Attribute("quat")) {
      auto q = numbers(e, "quat", 4);
      Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
      // stableNorm: the plain norm of (1e200, 0, 0, 0) overflows and normalizing gave zeros.
      if (r.coeffs().stableNorm() < 1e-9) fail(e, key(e, "quat"), "quaternion has zero length");
      r.coeffs().stableNormalize();
      p.rot = r;
    } else if (e->Attribute("euler")) {
      auto a = numbers(e, "euler", 3);
      p.rot = Eigen::AngleAxisd(a[2], Vec3::UnitZ()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
              Eigen::AngleAxisd(a[0], Vec3::UnitX());
    }
    return p;
  }

  void read_body(const XMLElement* e, const std::string& outer, SceneDesc& scene) {
    check_attributes(e, {"name", "parent", "pos", "quat", "euler", "mass", "inertia", "com"});
    Body b;
    b.name = required(e, "name");
    if (e->Attribute("parent")) {
      if (!outer.empty())
        fail(e, key(e, "parent"), "a nested body's parent is the enclosing body; drop 'parent'");
      b.parent = e->Attribute("parent");
    } else {
      b.parent = outer;
    }
    b.pose = pose(e);
    b.mass = non_negative(e, "mass", 0.0);
    if (e->Attribute("inertia")) {
      b.inertia = vec3(e, "inertia");
      if ((b.inertia.array() < 0).any()) fail(e, key(e, "inertia"), "moments must not be negative");
    }
    if (e->Attribute("com")) b.inertial.pos = vec3(e, "com");
    b.joint.name = b.name;
    const Where where{file_, e->GetLineNum()};

    int joints = 0;
    std::vector<const XMLElement*> nested;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "joint") {
        if (++joints > 1) fail(c, "<joint>", "a body has at most one joint");
        b.joint = read_joint(c, b.name);
      } else if (tag == "geom") {
        b.shapes.push_back(read_geom(c));
      } else if (tag == "site") {
        check_attributes(c, {"name", "pos"});
        Site s;
        s.name = required(c, "name");
        if (c->Attribute("pos")) s.pos = vec3(c, "pos");
        b.sites.push_back(s);
      } else if (tag == "body") {
        nested.push_back(c);
      } else {
        fail(c, "<" + tag + ">", "unknown element in <body>; expected joint, geom, site or body");
      }
    }
    const bool moves = b.joint.type != Joint::Type::fixed;
    if (moves && b.mass <= 0)
      fail(e, key(e, "mass"), "a body with a " + joint_type_name(b.joint.type) +
                                  " joint needs a mass > 0");
    if (b.joint.type == Joint::Type::free && !b.parent.empty())
      fail(e, "joint.type", "a free joint only hangs from the world (body has parent '" +
                                b.parent + "')");
    scene.bodies.push_back(std::move(b));
    body_where_.push_back(where);
    const std::string name = scene.bodies.back().name;
    for (const XMLElement* c : nested) read_body(c, name, scene);
  }

  static std::string joint_type_name(Joint::Type t) {
    switch (t) {
      case Joint::Type::fixed: return "fixed";
      case Joint::Type::free: return "free";
      case Joint::Type::hinge: return "hinge";
      case Joint::Type::slide: return "slide";
    }
    return "?";
  }

  Joint read_joint(const XMLElement* e, const std::string& body) const {
    check_attributes(e, {"name", "type", "axis", "range", "damping", "stiffness", "springref",
                         "friction", "maxvel", "effort"});
    Joint j;
    j.name = text(e, "name", body);
    const std::string type = required(e, "type");
    if (type == "hinge") j.type = Joint::Type::hinge;
    else if (type == "slide") j.type = Joint::Type::slide;
    else if (type == "free") j.type = Joint::Type::free;
    else if (type == "fixed") j.type = Joint::Type::fixed;
    else fail(e, "joint.type", "'" + type + "' is not one of hinge, slide, free, fixed");
    if (e->Attribute("axis")) {
      j.axis = vec3(e, "axis");
      if (j.axis.stableNorm() < 1e-9) fail(e, "joint.axis", "axis has zero length");
      j.axis.stableNormalize();  // as the quaternion above
    }
    if (e->Attribute("range")) {
      auto r = numbers(e, "range", 2);
      if (r[0] > r[1]) fail(e, "joint.range", "lower limit is above the upper limit");
      j.limited = true;
      j.lower = r[0];
      j.upper = r[1];
    }
    j.damping = non_negative(e, "damping", 0.0);
    j.stiffness = non_negative(e, "stiffness", 0.0);
    j.spring_ref = number(e, "springref", 0.0);
    j.friction = non_negative(e, "friction", 0.0);
    j.max_velocity = non_negative(e, "maxvel", 0.0);
    j.max_effort = non_negative(e, "effort", 0.0);
    const bool moving = j.type == Joint::Type::hinge || j.type == Joint::Type::slide;
    if (!moving) {
      for (const char* a : {"axis", "range", "damping", "stiffness", "springref", "friction"})
        if (e->Attribute(a)) fail(e, key(e, a), "only hinge and slide joints take '" +
                                                    std::string(a) + "'");
    }
    return j;
  }

  Shape read_geom(const XMLElement* e) const {
    check_attributes(e, {"name", "type", "size", "pos", "quat", "euler", "friction", "collide"});
    Shape s;
    s.name = text(e, "name", "");
    const std::string type = required(e, "type");
    std::size_t n = 0;
    if (type == "box") s.type = Shape::Type::box, n = 3;
    else if (type == "sphere") s.type = Shape::Type::sphere, n = 1;
    else if (type == "cylinder") s.type = Shape::Type::cylinder, n = 2;
    else if (type == "capsule") s.type = Shape::Type::capsule, n = 2;
    else fail(e, "geom.type", "'" + type + "' is not one of box, sphere, cylinder, capsule");
    auto size = numbers(e, "size", n);
    for (std::size_t i = 0; i < n; ++i) {
      if (size[i] <= 0) fail(e, "geom.size", "sizes must be > 0");
      s.size[i] = size[i];
    }
    s.pose = pose(e);
    s.friction = non_negative(e, "friction", 1.0);
    s.collide = flag(e, "collide", true);
    return s;
  }

  RobotRef read_robot(const XMLElement* e) {
    check_attributes(e, {"name", "urdf", "pos", "quat", "euler"});
    RobotRef r;
    r.name = required(e, "name");
    const std::filesystem::path rel = required(e, "urdf");
    r.urdf = rel.is_absolute() ? rel : assets_ / rel;
    if (!std::filesystem::exists(r.urdf))
      fail(e, "robot.urdf", "'" + r.urdf.string() + "' does not exist (assets folder: " +
                                assets_.string() + ")");
    r.base = pose(e);
    r.links = load_urdf(r.urdf);  // throws ConfigError naming the URDF file itself
    Body& base = r.links.front();
    base.pose.pos = r.base.rot * base.pose.pos + r.base.pos;
    base.pose.rot = r.base.rot * base.pose.rot;
    return r;
  }

  // Names unique across bodies and robot links; parents exist and come first.
  void link_parents(const SceneDesc& scene) const {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      const Body& b = scene.bodies[i];
      const Where& at = body_where_[i];
      if (seen.count(b.name))
        throw ConfigError(at.file.string(), at.line, "body.name",
                          "duplicate body name '" + b.name + "'");
      if (!b.parent.empty() && !seen.count(b.parent)) {
        bool later = false;
        for (const Body& o : scene.bodies) later = later || o.name == b.parent;
        throw ConfigError(at.file.string(), at.line, "body.parent",
                          later ? "parent '" + b.parent + "' must be declared before '" +
                                      b.name + "'"
                                : "no body named '" + b.parent + "'");
      }
      seen.insert(b.name);
    }
    std::set<std::string> robots;
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      const RobotRef& r = scene.robots[i];
      const Where& at = robot_where_[i];
      if (!robots.insert(r.name).second)
        throw ConfigError(at.file.string(), at.line, "robot.name",
                          "duplicate robot name '" + r.name + "'");
      for (const Body& l : r.links) {
        if (seen.count(l.name))
          throw ConfigError(at.file.string(), at.line, "robot.urdf",
                            "link '" + l.name + "' of robot '" + r.name +
                                "' has the name of another body in the scene");
        seen.insert(l.name);
      }
    }
  }

  std::filesystem::path file_, assets_;
  std::vector<Where> body_where_;   // per scene body, for errors found after parsing
  std::vector<Where> robot_where_;  // per robot
};

}  // namespace

SceneDesc load_scene(const std::filesystem::path& file, const std::filesystem::path& assets) {
  return SceneReader(assets).read(file);
}

}  // namespace lwm
