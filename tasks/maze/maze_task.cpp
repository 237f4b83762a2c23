#include "maze_task.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <deque>

namespace lwm::maze {

namespace {

// The controller model for action planners: the agent moves by kCell * a. The task moves only
// the larger channel's axis, so the model is exact for the one-axis actions that orthogonal plans
// ask for, and for diagonal targets the planner's next action corrects the other axis.
class GridActionModel final : public ActionModel {
 public:
  explicit GridActionModel(const Vec3& p) : p_(p) {}
  int dim() const override { return 2; }
  Vec3 predict_tcp(const Action& a) const override {
    Vec3 out = p_;
    for (int k = 0; k < 2; ++k) out[k] += MazeTask::kCell * std::clamp(a[k], -1.0, 1.0);
    return out;
  }
  Eigen::MatrixXd jacobian(const Action&) const override {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, 2);
    j(0, 0) = j(1, 1) = MazeTask::kCell;
    return j;
  }
  void set_gripper(Action&, double) const override {}  // no gripper
  void at(const Vec3& p) { p_ = p; }

 private:
  Vec3 p_;
};

// Where the blocker of a dynamic maze waits until it appears: below the grid, out of the plane.
const Vec3 kParked(-1.0, -1.0, -1.0);

Body box_body(const std::string& name, const Vec3& centre, const Vec3& half) {
  Body b;
  b.name = name;
  b.pose.pos = centre;
  Shape s;
  s.type = Shape::Type::box;
  s.size = half;
  s.name = name;
  b.shapes.push_back(s);
  return b;
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

MazeTask::MazeTask(MazeLayout layout) : layout_(std::move(layout)) {
  const std::string who = "maze/" + layout_.name;
  if (layout_.rows.empty() || layout_.rows.front().empty()) throw Error(who + ": the layout is empty");
  for (const std::string& r : layout_.rows)
    if (r.size() != layout_.rows.front().size()) throw Error(who + ": the layout's rows differ in length");
  for (const auto* cells : {&layout_.starts, &layout_.goals}) {
    if (cells->empty()) throw Error(who + ": no start or goal cells");
    for (const Cell& c : *cells)
      if (!free(c)) throw Error(who + ": start or goal cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ") is not free");
  }
  for (const Cell& s : layout_.starts)
    for (const Cell& g : layout_.goals)
      if (shortest_path(s, g).empty()) throw Error(who + ": a goal cannot be reached from a start");

  // The scene: obstacle cells and border walls as static boxes, the agent as a sphere, all in
  // one world with no gravity (the agent is placed, never dropped).
  SceneDesc scene;
  scene.name = who;
  scene.gravity = Vec3::Zero();
  const double h = kWallHeight / 2;
  for (int j = 0; j < ny(); ++j)
    for (int i = 0; i < nx(); ++i)
      if (!free({i, j}))
        scene.bodies.push_back(box_body("cell_" + std::to_string(i) + "_" + std::to_string(j),
                                        centre({i, j}) + Vec3(0, 0, h - kAgentZ), {kCell / 2, kCell / 2, h}));
  const double x0 = -kCell / 2, x1 = (nx() - 0.5) * kCell, y0 = -kCell / 2, y1 = (ny() - 0.5) * kCell;
  const double t = kCell / 4;  // half thickness of the border walls
  scene.bodies.push_back(box_body("wall_west", {x0 - t, (y0 + y1) / 2, h}, {t, (y1 - y0) / 2 + 2 * t, h}));
  scene.bodies.push_back(box_body("wall_east", {x1 + t, (y0 + y1) / 2, h}, {t, (y1 - y0) / 2 + 2 * t, h}));
  scene.bodies.push_back(box_body("wall_south", {(x0 + x1) / 2, y0 - t, h}, {(x1 - x0) / 2, t, h}));
  scene.bodies.push_back(box_body("wall_north", {(x0 + x1) / 2, y1 + t, h}, {(x1 - x0) / 2, t, h}));
  if (layout_.dynamic) scene.bodies.push_back(box_body("blocker", kParked, {kCell / 2, kCell / 2, h}));
  Body agent;
  agent.name = "agent";
  agent.joint.type = Joint::Type::free;
  agent.mass = 0.1;
  agent.pose.pos = centre(layout_.starts.front());
  Shape sphere;
  sphere.type = Shape::Type::sphere;
  sphere.size = {kAgentRadius, 0, 0};
  sphere.name = "agent";
  agent.shapes.push_back(sphere);
  scene.bodies.push_back(agent);
  PhysicsOptions physics;
  physics.dt = 0.1;
  world_ = std::make_unique<PhysicsWorld>(scene, physics);
  agent_ = world_->body_id("agent");
  blocker_ = world_->body_id("blocker");
  for (int id = 0; id < world_->body_count(); ++id)
    if (id != agent_) boxes_.push_back(id);
  model_ = std::make_unique<GridActionModel>(pos_);

  spec_.family = "maze";
  spec_.name = layout_.name;
  spec_.horizon = layout_.horizon;
  spec_.control_dt = physics.dt;
  spec_.workspace = {{x0 + kAgentRadius, y0 + kAgentRadius, kAgentZ - 0.001},
                     {x1 - kAgentRadius, y1 - kAgentRadius, kAgentZ + 0.001}};
  spec_.gripper_bodies = {"agent"};
  // The mirror holds the agent's own body too; it is not an obstacle to itself.
  spec_.allowed_contacts = {"agent"};
  spec_.action_low = -Eigen::VectorXd::Ones(2);
  spec_.action_high = Eigen::VectorXd::Ones(2);
  // A dynamic layout's observation ends with its blocker: x, y and 1 once it has appeared
  // (the grid's corner and 0 before), so that a learned policy sees what it has to avoid.
  const int dims = layout_.dynamic ? 11 : 8;
  spec_.obs_low.resize(dims);
  spec_.obs_high.resize(dims);
  spec_.obs_low.head(8) << x0, y0, x0, y0, 0, 0, 0, 0;
  spec_.obs_high.head(8) << x1, y1, x1, y1, 1, 1, 1, 1;
  if (layout_.dynamic) {
    spec_.obs_low.tail(3) << x0, y0, 0;
    spec_.obs_high.tail(3) << x1, y1, 1;
  }

  std::string map;
  for (int j = ny() - 1; j >= 0; --j) map += "  y " + std::to_string(j) + (j < 10 ? "  " : " ") + layout_.rows[j] + "\n";
  auto cells = [](const std::vector<Cell>& cs) {
    std::string out;
    for (const Cell& c : cs) out += (out.empty() ? "(" : ", (") + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
    return out;
  };
  const std::string dynamic_text =
      " The environment is dynamic: while the episode runs, a blocker (one more obstacle cell) may appear on the "
      "way; go around it.";
  spec_.description = layout_.description + (layout_.dynamic ? dynamic_text : "");
  spec_.state_space =
      "Positions are (x, y, z) in metres, seen from above; the agent moves in the plane z = " + fmt(kAgentZ) +
      ".\n- ee: the agent's centre, within x [" + fmt(spec_.workspace.lo.x()) + ", " + fmt(spec_.workspace.hi.x()) +
      "], y [" + fmt(spec_.workspace.lo.y()) + ", " + fmt(spec_.workspace.hi.y()) + "]. Each step moves it along x "
      "or y only (never both) by at most one cell (" + fmt(kCell) + " m); " + std::to_string(layout_.horizon) +
      " steps per episode.\n- obj: the agent as well (it is the object that moves).\n- goal: the centre of the goal "
      "cell.\n- gripper: unused (0).";
  spec_.description_detailed =
      spec_.description + "\n" + layout_.description_detailed + "\nThe grid has " + std::to_string(nx()) + " x " +
      std::to_string(ny()) + " cells of " + fmt(kCell) + " m; cell (i, j) has its centre at (" + fmt(kCell) +
      " i, " + fmt(kCell) + " j, " + fmt(kAgentZ) + "). Success: the agent's centre is inside the goal cell. The "
      "agent is a sphere of radius " + fmt(kAgentRadius) + " m; obstacle cells ('#') and the walls around the grid "
      "stop it. Map, north (+y) up, x index from left to right:\n" + map +
      "Start cells: " + cells(layout_.starts) + " (the agent starts up to " + fmt(kJitter) +
      " m from the centre in x and y); goal cells: " + cells(layout_.goals) +
      ". Move from cell centre to cell centre through free cells, one axis at a time." +
      (layout_.dynamic ? dynamic_text : "");
}

MazeTask::~MazeTask() = default;

const ActionModel& MazeTask::action_model() const { return *model_; }

bool MazeTask::free(const Cell& c) const {
  return c.i >= 0 && c.j >= 0 && c.i < nx() && c.j < ny() && layout_.rows[c.j][c.i] != '#';
}

Cell MazeTask::cell_of(const Vec3& p) const {
  return {static_cast<int>(std::floor(p.x() / kCell + 0.5)), static_cast<int>(std::floor(p.y() / kCell + 0.5))};
}

Vec3 MazeTask::centre(const Cell& c) const { return {c.i * kCell, c.j * kCell, kAgentZ}; }

std::vector<Cell> MazeTask::shortest_path(const Cell& from, const Cell& to) const {
  const int n = nx() * ny();
  auto key = [&](const Cell& c) { return c.j * nx() + c.i; };
  std::vector<int> parent(static_cast<std::size_t>(n), -2);  // -2: not seen, -1: the start
  std::deque<Cell> queue{from};
  parent[static_cast<std::size_t>(key(from))] = -1;
  const Cell moves[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (c == to) break;
    for (const Cell& m : moves) {
      const Cell next{c.i + m.i, c.j + m.j};
      if (free(next) && parent[static_cast<std::size_t>(key(next))] == -2) {
        parent[static_cast<std::size_t>(key(next))] = key(c);
        queue.push_back(next);
      }
    }
  }
  if (!free(to) || parent[static_cast<std::size_t>(key(to))] == -2) return {};
  std::vector<Cell> path;
  for (int k = key(to); k != -1; k = parent[static_cast<std::size_t>(k)]) path.push_back({k % nx(), k / nx()});
  std::reverse(path.begin(), path.end());
  return path;
}

double MazeTask::free_travel(const Vec3& p, int axis, double d) const {
  const int other = 1 - axis;
  const double r = kAgentRadius;
  for (int id : boxes_) {
    const Vec3 c = world_->body_pose(id).pos;
    const Vec3 half = world_->body(id).shapes.front().size;
    if (std::abs(p.z() - c.z()) >= half.z()) continue;                 // not in the agent's plane
    if (std::abs(p[other] - c[other]) >= half[other] + r) continue;    // beside the agent's lane
    if (d > 0 && c[axis] - half[axis] >= p[axis] + r - 1e-9)
      d = std::min(d, c[axis] - half[axis] - r - p[axis]);
    else if (d < 0 && c[axis] + half[axis] <= p[axis] - r + 1e-9)
      d = std::max(d, c[axis] + half[axis] + r - p[axis]);
  }
  return d;
}

Eigen::VectorXd MazeTask::reset(std::uint64_t seed) {
  world_->reset();
  std::mt19937_64 rng(seed);
  auto pick = [&](const std::vector<Cell>& cs) {
    return cs[std::min(cs.size() - 1, static_cast<std::size_t>(uniform01(rng) * static_cast<double>(cs.size())))];
  };
  Cell start = pick(layout_.starts), goal = pick(layout_.goals);
  while (goal == start) goal = pick(layout_.goals);
  pos_ = centre(start) + Vec3((2 * uniform01(rng) - 1) * kJitter, (2 * uniform01(rng) - 1) * kJitter, 0.0);
  goal_ = centre(goal);
  Pose p;
  p.pos = pos_;
  world_->set_body_pose(agent_, p);
  static_cast<GridActionModel&>(*model_).at(pos_);
  steps_ = 0;
  blocker_placed_ = false;
  blocker_step_ = -1;
  path_.clear();
  if (layout_.dynamic) {
    path_ = shortest_path(start, goal);
    blocker_step_ = 4 + static_cast<int>(uniform01(rng) * 9.0);  // steps 4..12
    blocker_ahead_ = 2 + static_cast<int>(uniform01(rng) * 2.0);  // 2 or 3 cells ahead
  }
  return observation();
}

void MazeTask::place_blocker() {
  // On the reference path, blocker_ahead_ cells past the agent's cell, never on the goal.
  const Cell now = cell_of(pos_);
  const auto at = std::find(path_.begin(), path_.end(), now);
  if (at == path_.end()) return;
  const std::ptrdiff_t k = (at - path_.begin()) + blocker_ahead_;
  if (k + 1 >= static_cast<std::ptrdiff_t>(path_.size())) return;  // too close to the goal
  Pose p;
  p.pos = centre(path_[static_cast<std::size_t>(k)]) + Vec3(0, 0, kWallHeight / 2 - kAgentZ);
  world_->set_body_pose(blocker_, p);
  blocker_placed_ = true;
}

StepResult MazeTask::step(const Action& action) {
  if (action.size() != 2)
    throw Error("maze/" + layout_.name + ": actions have 2 values, got " + std::to_string(action.size()));
  double a[2];
  for (int k = 0; k < 2; ++k) a[k] = std::isfinite(action[k]) ? std::clamp(action[k], -1.0, 1.0) : 0.0;
  const int axis = std::abs(a[0]) >= std::abs(a[1]) ? 0 : 1;
  pos_[axis] += free_travel(pos_, axis, kCell * a[axis]);
  Pose p;
  p.pos = pos_;
  world_->set_body_pose(agent_, p);
  world_->step();
  static_cast<GridActionModel&>(*model_).at(pos_);
  ++steps_;
  if (layout_.dynamic && !blocker_placed_ && steps_ >= blocker_step_ && steps_ <= blocker_step_ + 20) place_blocker();

  StepResult r;
  r.obs = observation();
  const Vec3 off = pos_ - goal_;
  r.success = std::abs(off.x()) < kCell / 2 && std::abs(off.y()) < kCell / 2;
  r.reward = r.success ? 10.0 : -0.1 * off.head<2>().norm() / kCell;
  r.truncated = steps_ >= layout_.horizon;
  r.info["success"] = r.success ? 1.0 : 0.0;
  r.info["to_goal"] = off.head<2>().norm();
  if (layout_.dynamic) r.info["obstacle"] = blocker_placed_ ? 1.0 : 0.0;
  return r;
}

State MazeTask::state() const {
  State s;
  s.ee = pos_;
  s.obj = pos_;
  s.goal = goal_;
  return s;
}

Eigen::VectorXd MazeTask::observation() const {
  Eigen::VectorXd o = Eigen::VectorXd::Zero(spec_.obs_low.size());
  o.head(4) << pos_.x(), pos_.y(), goal_.x(), goal_.y();
  // Whether a full one-cell move is blocked towards +x, -x, +y, -y.
  const double dirs[4][2] = {{0, kCell}, {0, -kCell}, {1, kCell}, {1, -kCell}};
  for (int k = 0; k < 4; ++k) {
    const int axis = static_cast<int>(dirs[k][0]);
    o[4 + k] = std::abs(free_travel(pos_, axis, dirs[k][1])) < kCell - 1e-9 ? 1.0 : 0.0;
  }
  if (layout_.dynamic) {
    const Vec3 b = world_->body_pose(blocker_).pos;
    o.tail(3) << b.x(), b.y(), blocker_placed_ ? 1.0 : 0.0;  // parked: clipped to the corner
  }
  return o.cwiseMax(spec_.obs_low).cwiseMin(spec_.obs_high);
}

}  // namespace lwm::maze
