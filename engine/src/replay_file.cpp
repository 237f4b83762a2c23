// The replay file (docs/replay-format.md): a JSON header with everything but the per-step data,
// then per step float32 tool-centre point, gripper, reward and the poses of the bodies that moved.
#include <lwm/replay.hpp>

#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lwm {

namespace {

constexpr char kMagic[8] = {'L', 'W', 'M', 'R', 'P', 'L', 'Y', '1'};
constexpr char kEnd[8] = {'L', 'W', 'M', 'R', 'E', 'N', 'D', '\n'};
/// A body is written again once it moved more than this (metres, or quaternion components).
constexpr float kMoved = 1e-5f;
constexpr std::uint32_t kMaxHeader = 64u << 20, kMaxFrames = 10'000'000, kMaxBodies = 65535;

const char* shape_type(Shape::Type t) {
  switch (t) {
    case Shape::Type::box: return "box";
    case Shape::Type::sphere: return "sphere";
    case Shape::Type::cylinder: return "cylinder";
    case Shape::Type::capsule: return "capsule";
  }
  return "box";
}

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json quat(const Eigen::Quaterniond& q) { return json::array({q.x(), q.y(), q.z(), q.w()}); }
json path(const Trajectory& t) {
  json a = json::array();
  for (const Waypoint& w : t) a.push_back({w.ee.x(), w.ee.y(), w.ee.z(), w.gripper});
  return a;
}

json header(const Replay& r) {
  json h;
  h["format"] = "lwm-replay";
  h["version"] = 1;
  h["task"] = r.task;
  h["source"] = r.source;
  h["episode"] = r.episode;
  h["seed"] = std::to_string(r.seed);  // a string: 64 bits do not fit a JavaScript number
  h["status"] = r.status;
  h["success"] = r.success;
  h["length"] = r.length;
  h["return"] = r.ret;
  h["success_step"] = r.success_step;
  h["control_dt"] = r.control_dt;
  h["goal"] = vec(r.goal);
  json bodies = json::array();
  for (const ReplayBody& b : r.bodies) {
    json shapes = json::array();
    for (const Shape& s : b.shapes)
      shapes.push_back({{"type", shape_type(s.type)}, {"size", vec(s.size)}, {"pos", vec(s.pose.pos)},
                        {"quat", quat(s.pose.rot)}, {"collide", s.collide}, {"name", s.name}});
    bodies.push_back({{"name", b.name}, {"role", b.role}, {"rgba", b.rgba}, {"shapes", shapes}});
  }
  h["bodies"] = bodies;
  json plans = json::array();
  for (const ReplayPlan& p : r.plans)
    plans.push_back({{"step", p.step}, {"waypoints", path(p.waypoints)}, {"substates", path(p.substates)}});
  h["plans"] = plans;
  json events = json::array();
  for (const ReplayEvent& e : r.events)
    events.push_back({{"kind", e.kind}, {"step", e.step}, {"waypoint", e.waypoint}, {"where", vec(e.where)},
                      {"bodies", e.bodies}, {"numbers", e.numbers}, {"text", e.text}, {"note", e.note},
                      {"replanned", e.replanned}, {"replan_ok", e.replan_ok}});
  h["events"] = events;
  return h;
}

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // little-endian hosts only (x86-64, aarch64)
  out.append(b, sizeof(T));
}

/// Reads little-endian values from a byte string, failing with one message for a short file.
struct Reader {
  const std::string& s;
  std::size_t at = 0;
  const std::string& what;
  void need(std::size_t n) const {
    if (s.size() - at < n)
      throw Error(what + ": the replay file is truncated (" + std::to_string(s.size()) +
                  " bytes; it ends inside its data): re-record it with `lwm run --record`");
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, s.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};

Vec3 read_vec(const json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }
Trajectory read_path(const json& j) {
  Trajectory t;
  for (const json& p : j) {
    Waypoint w;
    w.ee = read_vec(p);
    w.gripper = p.at(3).get<double>();
    t.push_back(w);
  }
  return t;
}

Shape::Type read_shape_type(const std::string& t, const std::string& what) {
  if (t == "box") return Shape::Type::box;
  if (t == "sphere") return Shape::Type::sphere;
  if (t == "cylinder") return Shape::Type::cylinder;
  if (t == "capsule") return Shape::Type::capsule;
  throw Error(what + ": unknown shape type \"" + t + "\"");
}

void read_header(const json& h, Replay& r, const std::string& what) {
  if (h.value("format", "") != "lwm-replay") throw Error(what + ": not an lwm replay (no \"format\": \"lwm-replay\")");
  if (h.value("version", 0) != 1)
    throw Error(what + ": replay version " + h.value("version", json(0)).dump() + " (this lwm reads version 1)");
  r.task = h.at("task").get<std::string>();
  r.source = h.at("source").get<std::string>();
  r.episode = h.at("episode").get<int>();
  r.seed = std::stoull(h.at("seed").get<std::string>());
  r.status = h.at("status").get<std::string>();
  r.success = h.at("success").get<bool>();
  r.length = h.at("length").get<int>();
  r.ret = h.at("return").get<double>();
  r.success_step = h.at("success_step").get<int>();
  r.control_dt = h.at("control_dt").get<double>();
  r.goal = read_vec(h.at("goal"));
  for (const json& b : h.at("bodies")) {
    ReplayBody rb;
    rb.name = b.at("name").get<std::string>();
    rb.role = b.at("role").get<std::string>();
    rb.rgba = b.at("rgba").get<std::array<float, 4>>();
    for (const json& s : b.at("shapes")) {
      Shape sh;
      sh.type = read_shape_type(s.at("type").get<std::string>(), what);
      sh.size = read_vec(s.at("size"));
      sh.pose.pos = read_vec(s.at("pos"));
      const json& q = s.at("quat");
      sh.pose.rot = Eigen::Quaterniond(q.at(3).get<double>(), q.at(0).get<double>(), q.at(1).get<double>(),
                                       q.at(2).get<double>());
      sh.collide = s.at("collide").get<bool>();
      sh.name = s.at("name").get<std::string>();
      rb.shapes.push_back(std::move(sh));
    }
    r.bodies.push_back(std::move(rb));
  }
  for (const json& p : h.at("plans"))
    r.plans.push_back({p.at("step").get<int>(), read_path(p.at("waypoints")), read_path(p.at("substates"))});
  for (const json& e : h.at("events")) {
    ReplayEvent ev;
    ev.kind = e.at("kind").get<std::string>();
    ev.step = e.at("step").get<int>();
    ev.waypoint = e.at("waypoint").get<int>();
    ev.where = read_vec(e.at("where"));
    ev.bodies = e.at("bodies").get<std::vector<std::string>>();
    ev.numbers = e.at("numbers").get<std::map<std::string, double>>();
    ev.text = e.at("text").get<std::string>();
    ev.note = e.at("note").get<std::string>();
    ev.replanned = e.at("replanned").get<bool>();
    ev.replan_ok = e.at("replan_ok").get<bool>();
    r.events.push_back(std::move(ev));
  }
}

}  // namespace

std::string encode_replay(const Replay& r) {
  const std::size_t frames = r.ee.size();
  if (r.poses.size() != frames || r.gripper.size() != frames || r.reward.size() != frames)
    throw Error("replay of " + r.task + " episode " + std::to_string(r.episode) + ": per-step data of unequal length");
  if (r.bodies.size() > kMaxBodies) throw Error("replay of " + r.task + ": more than 65535 bodies");
  std::string out(kMagic, sizeof kMagic);
  const std::string h = header(r).dump();
  put<std::uint32_t>(out, static_cast<std::uint32_t>(h.size()));
  out += h;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(frames));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(r.bodies.size()));
  std::vector<std::array<float, 7>> last(r.bodies.size());
  std::vector<bool> written(r.bodies.size(), false);
  std::string moved;
  for (std::size_t k = 0; k < frames; ++k) {
    for (int i = 0; i < 3; ++i) put<float>(out, static_cast<float>(r.ee[k][i]));
    put<float>(out, static_cast<float>(r.gripper[k]));
    put<float>(out, static_cast<float>(r.reward[k]));
    moved.clear();
    std::uint16_t count = 0;
    const std::size_t n = std::min(r.poses[k].size(), r.bodies.size());
    for (std::size_t b = 0; b < n; ++b) {
      const Pose& p = r.poses[k][b];
      const std::array<float, 7> v{float(p.pos.x()), float(p.pos.y()), float(p.pos.z()), float(p.rot.x()),
                                   float(p.rot.y()), float(p.rot.z()), float(p.rot.w())};
      bool changed = !written[b];
      for (int i = 0; i < 7 && !changed; ++i) changed = std::abs(v[i] - last[b][i]) > kMoved;
      if (!changed) continue;
      written[b] = true;
      last[b] = v;
      ++count;
      put<std::uint16_t>(moved, static_cast<std::uint16_t>(b));
      for (float f : v) put<float>(moved, f);
    }
    put<std::uint16_t>(out, count);
    out += moved;
  }
  out.append(kEnd, sizeof kEnd);
  return out;
}

Replay decode_replay(const std::string& bytes, const std::string& what) {
  Reader in{bytes, 0, what};
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw Error(what + ": not an lwm replay file (it does not start with \"LWMRPLY1\")");
  in.at = sizeof kMagic;
  const auto hlen = in.get<std::uint32_t>();
  if (hlen > kMaxHeader) throw Error(what + ": replay header of " + std::to_string(hlen) + " bytes (corrupt)");
  in.need(hlen);
  Replay r;
  try {
    read_header(json::parse(bytes.substr(in.at, hlen)), r, what);
  } catch (const json::exception& e) {
    throw Error(what + ": bad replay header: " + e.what());
  }
  in.at += hlen;
  const auto frames = in.get<std::uint32_t>();
  const auto nbodies = in.get<std::uint32_t>();
  if (frames > kMaxFrames || nbodies != r.bodies.size())
    throw Error(what + ": replay data does not match its header (" + std::to_string(nbodies) + " bodies, header " +
                std::to_string(r.bodies.size()) + ")");
  std::vector<Pose> current(nbodies);
  for (std::uint32_t k = 0; k < frames; ++k) {
    Vec3 ee;
    for (int i = 0; i < 3; ++i) ee[i] = in.get<float>();
    r.ee.push_back(ee);
    r.gripper.push_back(in.get<float>());
    r.reward.push_back(in.get<float>());
    const auto count = in.get<std::uint16_t>();
    for (std::uint16_t c = 0; c < count; ++c) {
      const auto b = in.get<std::uint16_t>();
      if (b >= nbodies) throw Error(what + ": replay step " + std::to_string(k) + " names body " + std::to_string(b) +
                                    " of " + std::to_string(nbodies) + " (corrupt)");
      float v[7];
      for (float& f : v) f = in.get<float>();
      current[b].pos = Vec3(v[0], v[1], v[2]);
      current[b].rot = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
    }
    r.poses.push_back(current);
  }
  in.need(sizeof kEnd);
  if (std::memcmp(bytes.data() + in.at, kEnd, sizeof kEnd) != 0 || in.at + sizeof kEnd != bytes.size())
    throw Error(what + ": replay file has bad data after its last step (corrupt)");
  if (r.length + 1 != static_cast<int>(frames))
    throw Error(what + ": replay holds " + std::to_string(frames) + " steps but its header says length " +
                std::to_string(r.length));
  return r;
}

void write_replay(const fs::path& file, const Replay& r) { write_file_atomically(file, encode_replay(r)); }

Replay read_replay(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open replay file " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return decode_replay(s.str(), file.string());
}

std::string replay_file_name(const Replay& r) {
  char buf[64];
  if (r.source == "planner") std::snprintf(buf, sizeof buf, "episode-%04d.lwmr", r.episode);
  else std::snprintf(buf, sizeof buf, "trace-%02d-%s.lwmr", r.episode, r.source == "policy" ? "policy" : "planner");
  return buf;
}

std::vector<fs::path> replay_files(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw Error("no result folder " + dir.string());
  std::vector<fs::path> episodes, traces;
  const fs::path rd = dir / "replays";
  if (fs::is_directory(rd))
    for (const auto& e : fs::directory_iterator(rd)) {
      if (e.path().extension() != ".lwmr" || !e.is_regular_file()) continue;
      (e.path().filename().string().rfind("trace-", 0) == 0 ? traces : episodes).push_back(e.path());
    }
  if (episodes.empty() && traces.empty())
    throw Error(dir.string() + " has no replays (" + rd.string() +
                "/*.lwmr): record them with `lwm run --record` (or `lwm batch --record`)");
  std::sort(episodes.begin(), episodes.end());
  std::sort(traces.begin(), traces.end());
  episodes.insert(episodes.end(), traces.begin(), traces.end());
  return episodes;
}

}  // namespace lwm
