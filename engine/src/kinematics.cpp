#include <lwm/demand.hpp>
#include <lwm/error.hpp>
#include <lwm/kinematics.hpp>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <limits>
#include <map>

namespace lwm {

KinematicChain::KinematicChain(const std::vector<Body>& bodies, const std::string& base,
                               const std::string& tip, const Pose& tip_offset) {
  std::map<std::string, const Body*> by_name;
  for (const Body& b : bodies) by_name[b.name] = &b;
  auto get = [&](const std::string& name) -> const Body& {
    auto it = by_name.find(name);
    if (it == by_name.end()) throw Error("kinematic chain: no body named '" + name + "'");
    return *it->second;
  };

  // Tip up to base.
  std::vector<const Body*> path;
  for (const Body* b = &get(tip); b->name != base; b = &get(b->parent)) {
    path.push_back(b);
    if (b->parent.empty())
      throw Error("kinematic chain: '" + tip + "' does not hang below '" + base + "'");
  }
  // Base up to the world: fixed joints only.
  base_ = Eigen::Isometry3d::Identity();
  for (const Body* b = &get(base);; b = &get(b->parent)) {
    if (b->joint.type != Joint::Type::fixed && b->name != base)
      throw Error("kinematic chain: base '" + base + "' hangs from moving joint '" +
                  b->joint.name + "'");
    base_ = b->pose.iso() * base_;
    if (b->parent.empty()) break;
  }

  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const Body& b = **it;
    acc = acc * b.pose.iso();
    const Joint& j = b.joint;
    if (j.type == Joint::Type::fixed) continue;
    if (j.type == Joint::Type::free)
      throw Error("kinematic chain: '" + b.name + "' has a free joint");
    joints_.push_back({acc, j.axis.normalized(), j.type == Joint::Type::slide});
    names_.push_back(j.name);
    acc = Eigen::Isometry3d::Identity();
  }
  tip_ = acc * tip_offset.iso();

  const double inf = std::numeric_limits<double>::infinity();
  lower_.setConstant(dof(), -inf);
  upper_.setConstant(dof(), inf);
  int i = 0;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const Joint& j = (*it)->joint;
    if (j.type == Joint::Type::fixed) continue;
    if (j.limited) lower_[i] = j.lower, upper_[i] = j.upper;
    ++i;
  }
}

Eigen::Isometry3d KinematicChain::fk(const Eigen::VectorXd& q) const {
  return fk(q, nullptr, nullptr);
}

Eigen::Isometry3d KinematicChain::fk(const Eigen::VectorXd& q, std::vector<Vec3>* origins,
                                     std::vector<Vec3>* axes) const {
  LWM_DEMAND(q.size() == dof());
  if (origins) origins->resize(joints_.size());
  if (axes) axes->resize(joints_.size());
  Eigen::Isometry3d t = base_;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Element& e = joints_[i];
    t = t * e.offset;
    if (origins) (*origins)[i] = t.translation();
    if (axes) (*axes)[i] = t.linear() * e.axis;
    if (e.slide) t.translate(e.axis * q[i]);
    else t.rotate(Eigen::AngleAxisd(q[i], e.axis));
  }
  return t * tip_;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  std::vector<Vec3> o, a;
  const Vec3 p = fk(q, &o, &a).translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, dof());
  for (int i = 0; i < dof(); ++i) {
    if (joints_[i].slide) {
      j.col(i) << a[i], Vec3::Zero();
    } else {
      j.col(i) << a[i].cross(p - o[i]), a[i];
    }
  }
  return j;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> KinematicChain::position_jacobian(
    const Eigen::VectorXd& q) const {
  return jacobian(q).topRows<3>();
}

Vec3 rotation_error(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.axis() * aa.angle();
}

IkResult solve_ik(const KinematicChain& chain, const Eigen::Isometry3d& target,
                  const Eigen::VectorXd& q0, const IkOptions& opt) {
  const int n = chain.dof();
  const int m = opt.orientation ? 6 : 3;
  const bool pull = opt.rest.size() == n && opt.rest_gain > 0;
  IkResult r;
  r.q = q0.cwiseMax(chain.lower()).cwiseMin(chain.upper());

  std::vector<Vec3> o, a;
  Eigen::MatrixXd j(m, n);
  Eigen::VectorXd e(m);
  for (r.iterations = 0;; ++r.iterations) {
    const Eigen::Isometry3d t = chain.fk(r.q, &o, &a);
    const Vec3 ep = target.translation() - t.translation();
    const Vec3 er = rotation_error(target.linear(), t.linear());
    r.position_error = ep.norm();
    r.orientation_error = opt.orientation ? er.norm() : 0.0;
    r.converged = r.position_error <= opt.position_tolerance &&
                  r.orientation_error <= opt.orientation_tolerance;
    if (r.converged || r.iterations >= opt.max_iterations) break;

    e.head<3>() = ep;
    if (opt.orientation) e.tail<3>() = opt.orientation_weight * er;
    for (int i = 0; i < n; ++i) {
      const Vec3 lin = chain.is_slide(i) ? a[i] : Vec3(a[i].cross(t.translation() - o[i]));
      j.block<3, 1>(0, i) = lin;
      if (opt.orientation)
        j.block<3, 1>(3, i) = chain.is_slide(i) ? Vec3::Zero() : Vec3(opt.orientation_weight * a[i]);
    }

    // Joints pinned at a limit and pushed further are taken out and the step recomputed, so the
    // others make up for them (a small active set).
    Eigen::VectorXd dq(n);
    std::vector<bool> locked(n, false);
    for (int pass = 0; pass <= n; ++pass) {
      Eigen::MatrixXd jl = j;
      for (int i = 0; i < n; ++i)
        if (locked[i]) jl.col(i).setZero();
      Eigen::MatrixXd a_mat = jl * jl.transpose();
      a_mat.diagonal().array() += opt.damping * opt.damping;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(a_mat);
      dq = jl.transpose() * ldlt.solve(e);
      if (pull) {
        // Exact null-space projector (undamped pseudo-inverse), so the pull never biases the
        // task; the damped solve above only shapes the task step.
        Eigen::VectorXd z = opt.rest_gain * (opt.rest - r.q);
        for (int i = 0; i < n; ++i)
          if (locked[i]) z[i] = 0;
        const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(jl);
        dq += z - cod.solve(jl * z);
      }
      bool changed = false;
      for (int i = 0; i < n; ++i) {
        if (locked[i]) continue;
        if ((r.q[i] <= chain.lower()[i] && dq[i] < 0) || (r.q[i] >= chain.upper()[i] && dq[i] > 0)) {
          locked[i] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > opt.max_step) dq *= opt.max_step / biggest;
    r.q = (r.q + dq).cwiseMax(chain.lower()).cwiseMin(chain.upper());
  }
  return r;
}

}  // namespace lwm
