// The offscreen renderer (lwm/render.hpp): OSMesa context, fixed-function OpenGL with two lights,
// each shape as a triangle mesh built once per (type, size).
#include <lwm/render.hpp>

#include <lwm/error.hpp>

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <tuple>

namespace lwm {

namespace {

/// Triangles: 3 floats of position and 3 of normal per vertex.
struct Mesh {
  std::vector<float> v, n;
  void add(const Vec3& p, const Vec3& normal) {
    for (int i = 0; i < 3; ++i) v.push_back(static_cast<float>(p[i]));
    for (int i = 0; i < 3; ++i) n.push_back(static_cast<float>(normal[i]));
  }
};

Mesh box_mesh(const Vec3& h) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      Vec3 nrm = Vec3::Zero();
      nrm[axis] = sign;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](double a, double b) {
        Vec3 p;
        p[axis] = sign * h[axis];
        p[u] = a * h[u];
        p[w] = b * h[w];
        return p;
      };
      // Counter-clockwise seen from outside.
      Vec3 c[4] = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
      if (sign < 0) std::swap(c[1], c[3]);
      for (int i : {0, 1, 2, 0, 2, 3}) m.add(c[i], nrm);
    }
  return m;
}

/// A surface of revolution about z: profile points (radius, z) with their normals (nr, nz).
Mesh revolve(const std::vector<std::array<double, 4>>& profile, int segments = 32) {
  Mesh m;
  auto at = [&](const std::array<double, 4>& p, double phi, Vec3& pos, Vec3& nrm) {
    pos = Vec3(p[0] * std::cos(phi), p[0] * std::sin(phi), p[1]);
    nrm = Vec3(p[2] * std::cos(phi), p[2] * std::sin(phi), p[3]).normalized();
  };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments, b = 2 * M_PI * (s + 1) / segments;
      Vec3 p[4], q[4];
      at(profile[i], a, p[0], q[0]);
      at(profile[i], b, p[1], q[1]);
      at(profile[i + 1], b, p[2], q[2]);
      at(profile[i + 1], a, p[3], q[3]);
      for (int k : {0, 1, 2, 0, 2, 3}) m.add(p[k], q[k]);
    }
  return m;
}

Mesh shape_mesh(const Shape& s) {
  const double r = s.size.x();
  switch (s.type) {
    case Shape::Type::box: return box_mesh(s.size);
    case Shape::Type::sphere: {
      std::vector<std::array<double, 4>> prof;
      for (int i = 0; i <= 16; ++i) {
        const double t = -M_PI / 2 + M_PI * i / 16;
        prof.push_back({r * std::cos(t), r * std::sin(t), std::cos(t), std::sin(t)});
      }
      return revolve(prof);
    }
    case Shape::Type::cylinder: {
      const double h = s.size.y();
      return revolve({{0, -h, 0, -1}, {r, -h, 0, -1}, {r, -h, 1, 0}, {r, h, 1, 0}, {r, h, 0, 1}, {0, h, 0, 1}});
    }
    case Shape::Type::capsule: {
      const double h = s.size.y();
      std::vector<std::array<double, 4>> prof;
      for (int i = 0; i <= 8; ++i) {
        const double t = -M_PI / 2 + M_PI / 2 * i / 8;
        prof.push_back({r * std::cos(t), -h + r * std::sin(t), std::cos(t), std::sin(t)});
      }
      for (int i = 0; i <= 8; ++i) {
        const double t = M_PI / 2 * i / 8;
        prof.push_back({r * std::cos(t), h + r * std::sin(t), std::cos(t), std::sin(t)});
      }
      return revolve(prof);
    }
  }
  return {};
}

Eigen::Matrix4d look_at(const Camera& c) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 s = f.cross(c.up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y_deg, double aspect, double near, double far) {
  const double t = 1.0 / std::tan(fov_y_deg * M_PI / 360.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

constexpr double kNear = 0.01, kFar = 50.0;

}  // namespace

struct SceneRenderer::Impl {
  int w = 0, h = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;  // RGBA, rows from the bottom
  std::map<std::tuple<int, double, double, double>, Mesh> meshes;

  const Mesh& mesh(const Shape& s) {
    const auto key = std::make_tuple(static_cast<int>(s.type), s.size.x(), s.size.y(), s.size.z());
    auto it = meshes.find(key);
    if (it == meshes.end()) it = meshes.emplace(key, shape_mesh(s)).first;
    return it->second;
  }
};

SceneRenderer::SceneRenderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw Error("render size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (16 to 8192 pixels a side)");
  impl_->w = width;
  impl_->h = height;
  const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                       OSMESA_ACCUM_BITS, 0, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attrs, nullptr);
  if (impl_->ctx == nullptr) throw Error("OSMesa could not create an offscreen OpenGL context (Mesa's libosmesa6)");
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
}

SceneRenderer::~SceneRenderer() {
  if (impl_->ctx != nullptr) OSMesaDestroyContext(impl_->ctx);
}

int SceneRenderer::width() const { return impl_->w; }
int SceneRenderer::height() const { return impl_->h; }

Eigen::Vector2d SceneRenderer::project(const Camera& camera, const Vec3& p) const {
  const Eigen::Matrix4d mvp = perspective(camera.fov_y_deg, double(impl_->w) / impl_->h, kNear, kFar) * look_at(camera);
  const Eigen::Vector4d c = mvp * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const double x = c.x() / c.w(), y = c.y() / c.w();
  return {(x + 1) / 2 * impl_->w, (1 - y) / 2 * impl_->h};
}

Image SceneRenderer::render(const std::vector<ReplayBody>& bodies, const std::vector<Pose>& poses,
                            const Camera& camera) {
  Impl& m = *impl_;
  if (!OSMesaMakeCurrent(m.ctx, m.buffer.data(), GL_UNSIGNED_BYTE, m.w, m.h))
    throw Error("OSMesa could not make its context current");
  glViewport(0, 0, m.w, m.h);
  glClearColor(0.235f, 0.267f, 0.314f, 1.0f);  // the viewer's background
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  const GLfloat ambient[] = {0.35f, 0.35f, 0.35f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d proj = perspective(camera.fov_y_deg, double(m.w) / m.h, kNear, kFar);
  glLoadMatrixd(proj.data());  // Eigen is column-major, as OpenGL wants
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = look_at(camera);
  glLoadMatrixd(view.data());
  // Lights in world coordinates: a sun from above and a softer fill from the camera's side.
  const GLfloat sun_pos[] = {0.3f, -0.6f, 1.0f, 0.0f}, sun[] = {0.6f, 0.6f, 0.6f, 1.0f};
  const Vec3 fd = (camera.eye - camera.target).normalized();
  const GLfloat fill_pos[] = {float(fd.x()), float(fd.y()), float(fd.z()), 0.0f}, fill[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, sun_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, sun);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (int pass = 0; pass < 2; ++pass) {  // opaque shapes, then the visual-only ones blended
    if (pass == 1) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    }
    for (std::size_t b = 0; b < bodies.size() && b < poses.size(); ++b) {
      const ReplayBody& body = bodies[b];
      for (const Shape& s : body.shapes) {
        if ((pass == 1) == s.collide) continue;
        const Mesh& mesh = m.mesh(s);
        if (mesh.v.empty()) continue;
        const Eigen::Matrix4d model = (poses[b].iso() * s.pose.iso()).matrix();
        glPushMatrix();
        glMultMatrixd(model.data());
        glColor4f(body.rgba[0], body.rgba[1], body.rgba[2], s.collide ? body.rgba[3] : 0.35f);
        glVertexPointer(3, GL_FLOAT, 0, mesh.v.data());
        glNormalPointer(GL_FLOAT, 0, mesh.n.data());
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.v.size() / 3));
        glPopMatrix();
      }
    }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glFinish();

  Image img;
  img.width = m.w;
  img.height = m.h;
  img.rgb.resize(static_cast<std::size_t>(m.w) * m.h * 3);
  for (int y = 0; y < m.h; ++y) {
    const std::uint8_t* src = m.buffer.data() + static_cast<std::size_t>(m.h - 1 - y) * m.w * 4;
    std::uint8_t* dst = img.rgb.data() + static_cast<std::size_t>(y) * m.w * 3;
    for (int x = 0; x < m.w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return img;
}

}  // namespace lwm
