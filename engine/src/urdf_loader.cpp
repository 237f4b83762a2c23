// Reads a URDF robot into scene Bodies. liburdfdom does the parsing; a tinyxml2 pass beside it
// gives line numbers, the file order of links, and the two extensions we read (capsules, pad
// friction), which liburdfdom ignores.
#include <lwm/error.hpp>
#include <lwm/scene.hpp>

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace lwm {

namespace {

using tinyxml2::XMLElement;

Pose to_pose(const urdf::Pose& p) {
  Pose out;
  out.pos = {p.position.x, p.position.y, p.position.z};
  out.rot = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized();
  return out;
}

// What the tinyxml2 pass learns about each link.
struct LinkExtras {
  int line = 0;
  int order = 0;            // position of the link's parent joint in the file
  double friction = -1.0;   // <contact><lateral_friction value>; -1: not given
};

class UrdfReader {
 public:
  explicit UrdfReader(std::filesystem::path file) : file_(std::move(file)) {}

  std::vector<Body> read() {
    std::ifstream in(file_);
    if (!in) throw ConfigError(file_.string(), 0, "urdf", "cannot open the file");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string xml = ss.str();
    prepass(xml);

    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    if (!model)
      throw ConfigError(file_.string(), 0, "robot",
                        "liburdfdom rejected the file (its message is printed above)");
    urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root) throw ConfigError(file_.string(), 0, "robot", "the robot has no root link");

    std::vector<Body> bodies;
    add(root, bodies);
    return bodies;
  }

 private:
  [[noreturn]] void fail(const XMLElement* e, const std::string& key,
                         const std::string& problem) const {
    throw ConfigError(file_.string(), e ? e->GetLineNum() : 0, key, problem);
  }

  void prepass(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw ConfigError(file_.string(), doc.ErrorLineNum(), "xml",
                        std::string("not well-formed XML: ") + doc.ErrorStr());
    const XMLElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Name()) != "robot")
      fail(robot, "robot", "the root element must be <robot>");
    int order = 0;
    for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") {
        const char* name = e->Attribute("name");
        if (!name) fail(e, "link.name", "required attribute is missing");
        LinkExtras& x = extras_[name];
        x.line = e->GetLineNum();
        if (const XMLElement* c = e->FirstChildElement("contact"))
          if (const XMLElement* f = c->FirstChildElement("lateral_friction")) {
            if (f->QueryDoubleAttribute("value", &x.friction) != tinyxml2::XML_SUCCESS ||
                x.friction < 0)
              fail(f, "lateral_friction.value", "expected a number >= 0");
          }
        for (const XMLElement* c = e->FirstChildElement("collision"); c;
             c = c->NextSiblingElement("collision")) {
          const XMLElement* g = c->FirstChildElement("geometry");
          const XMLElement* shape = g ? g->FirstChildElement() : nullptr;
          if (!shape) fail(c, "collision.geometry", "a collision needs a <geometry> with a shape");
          const std::string type = shape->Name();
          if (type != "box" && type != "sphere" && type != "cylinder")
            fail(shape, "geometry." + type,
                 "only box, sphere and cylinder collisions are supported (no meshes)");
        }
      } else if (tag == "joint") {
        const XMLElement* child = e->FirstChildElement("child");
        const char* link = child ? child->Attribute("link") : nullptr;
        if (!link) fail(e, "joint.child", "a joint needs <child link=\"...\"/>");
        joint_lines_[e->Attribute("name") ? e->Attribute("name") : ""] = e->GetLineNum();
        extras_[link].order = ++order;
        const char* type = e->Attribute("type");
        const std::string t = type ? type : "";
        if (t == "floating" || t == "planar")
          fail(e, "joint.type", "'" + t + "' joints are not supported (use revolute, "
                                "continuous, prismatic or fixed)");
      }
    }
  }

  int joint_line(const std::string& name) const {
    auto it = joint_lines_.find(name);
    return it == joint_lines_.end() ? 0 : it->second;
  }

  void add(const urdf::LinkConstSharedPtr& link, std::vector<Body>& out) const {
    const LinkExtras& x = extras_.at(link->name);
    Body b;
    b.name = link->name;
    b.joint.name = link->name;
    if (const urdf::JointSharedPtr& j = link->parent_joint) {
      b.parent = j->parent_link_name;
      b.pose = to_pose(j->parent_to_joint_origin_transform);
      b.joint = read_joint(*j);
    }
    if (link->inertial) read_inertial(*link->inertial, b);
    if (b.joint.type != Joint::Type::fixed && b.mass <= 0)
      throw ConfigError(file_.string(), x.line, "link.inertial",
                        "link '" + b.name + "' moves (joint '" + b.joint.name +
                            "') and needs a mass > 0");
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      Shape s;
      s.name = c->name;
      s.pose = to_pose(c->origin);
      if (x.friction >= 0) s.friction = x.friction;
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& d = static_cast<const urdf::Box&>(*c->geometry).dim;
          s.type = Shape::Type::box;
          s.size = Vec3(d.x, d.y, d.z) / 2;
          break;
        }
        case urdf::Geometry::SPHERE:
          s.type = Shape::Type::sphere;
          s.size.x() = static_cast<const urdf::Sphere&>(*c->geometry).radius;
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          // Convention: a cylinder named capsule* is a capsule; URDF has no capsule element.
          s.type = c->name.rfind("capsule", 0) == 0 ? Shape::Type::capsule : Shape::Type::cylinder;
          s.size.x() = cy.radius;
          s.size.y() = cy.length / 2;
          break;
        }
        default:
          throw ConfigError(file_.string(), x.line, "collision.geometry",
                            "only box, sphere and cylinder collisions are supported");
      }
      if ((s.size.array() < 0).any() || s.size.x() <= 0)
        throw ConfigError(file_.string(), x.line, "collision.geometry",
                          "shape sizes must be > 0 (link '" + b.name + "')");
      b.shapes.push_back(s);
    }
    out.push_back(std::move(b));

    // Children in file order, so the body list reads like the URDF.
    std::vector<urdf::LinkSharedPtr> children = link->child_links;
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& c) {
      return extras_.at(a->name).order < extras_.at(c->name).order;
    });
    for (const auto& c : children) add(c, out);
  }

  Joint read_joint(const urdf::Joint& j) const {
    Joint out;
    out.name = j.name;
    switch (j.type) {
      case urdf::Joint::REVOLUTE: out.type = Joint::Type::hinge, out.limited = true; break;
      case urdf::Joint::CONTINUOUS: out.type = Joint::Type::hinge; break;
      case urdf::Joint::PRISMATIC: out.type = Joint::Type::slide, out.limited = true; break;
      case urdf::Joint::FIXED: out.type = Joint::Type::fixed; break;
      default:
        throw ConfigError(file_.string(), joint_line(j.name), "joint.type",
                          "joint '" + j.name + "': only revolute, continuous, prismatic and "
                          "fixed joints are supported");
    }
    if (out.type == Joint::Type::fixed) return out;
    out.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
    // stableNorm: the plain norm of (1e308, 0, 0) overflows, and normalize() then gave (0, 0, 0)
    // (tools/fuzz/scene_urdf_fuzz.cpp).
    if (out.axis.stableNorm() < 1e-9)
      throw ConfigError(file_.string(), joint_line(j.name), "joint.axis",
                        "joint '" + j.name + "' has a zero axis");
    out.axis.stableNormalize();
    if (j.limits) {
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
      out.max_effort = j.limits->effort;
      out.max_velocity = j.limits->velocity;
      if (out.limited && out.lower > out.upper)
        throw ConfigError(file_.string(), joint_line(j.name), "joint.limit",
                          "joint '" + j.name + "': lower limit is above the upper limit");
    } else if (out.limited) {
      throw ConfigError(file_.string(), joint_line(j.name), "joint.limit",
                        "joint '" + j.name + "' needs <limit lower upper effort velocity>");
    }
    if (j.dynamics) {
      out.damping = j.dynamics->damping;
      out.friction = j.dynamics->friction;
    }
    if (j.mimic) {
      out.mimic = j.mimic->joint_name;
      out.mimic_multiplier = j.mimic->multiplier;
      out.mimic_offset = j.mimic->offset;
    }
    return out;
  }

  // URDF gives a full tensor in the inertial frame; the body keeps principal moments and the
  // rotation to the principal axes.
  void read_inertial(const urdf::Inertial& in, Body& b) const {
    b.mass = in.mass;
    Pose frame = to_pose(in.origin);
    Eigen::Matrix3d tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const double off = std::abs(in.ixy) + std::abs(in.ixz) + std::abs(in.iyz);
    b.inertial.pos = frame.pos;
    if (off <= 1e-12 * (std::abs(in.ixx) + std::abs(in.iyy) + std::abs(in.izz))) {
      b.inertial.rot = frame.rot;
      b.inertia = tensor.diagonal();
      return;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    b.inertial.rot = Eigen::Quaterniond(frame.rot.toRotationMatrix() * axes).normalized();
    b.inertia = eig.eigenvalues().cwiseMax(0.0);
  }

  std::filesystem::path file_;
  std::map<std::string, LinkExtras> extras_;
  std::map<std::string, int> joint_lines_;
};

}  // namespace

std::vector<Body> load_urdf(const std::filesystem::path& file) {
  return UrdfReader(file).read();
}

}  // namespace lwm
