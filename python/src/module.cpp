// The _lwm extension: the engine's tasks, planner and units for Python. The Gymnasium-facing
// classes (spaces, registration) are in python/lwm/; this file converts and releases the GIL
// around every call into a task.
#include "convert.hpp"
#include "env_core.hpp"
#include "env_render.hpp"
#include "vector_env.hpp"

#include <lwm/kinds.hpp>
#include <lwm/run_report.hpp>
#include <lwm/unit.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <cstdio>

namespace lwm::py {

namespace {

using pyb::arg;
namespace fs = std::filesystem;

pyb::dict step_info(const EnvStep& r) {
  pyb::dict info;
  for (const auto& [k, v] : r.info) info[pyb::str(k)] = v;
  info["success"] = r.success;  // a task may report its success rule as a number too: the flag wins
  info["physics_fault"] = r.physics_fault;
  return info;
}

pyb::tuple env_step(EnvCore& e, const pyb::handle& action) {
  const Eigen::VectorXd a = vector_from(action, "action");
  EnvStep r;
  {
    pyb::gil_scoped_release nogil;
    r = e.step(a);
  }
  return pyb::make_tuple(to_numpy(r.obs), r.reward, r.terminated, r.truncated, step_info(r));
}

pyb::tuple env_reset(EnvCore& e, const pyb::handle& seed, const pyb::handle& task_seed) {
  const auto s = seed_from(seed, "seed");
  const auto ts = seed_from(task_seed, "options['task_seed']");
  Eigen::VectorXd obs;
  {
    pyb::gil_scoped_release nogil;
    obs = e.reset(s, ts);
  }
  pyb::dict info;
  info["episode_seed"] = e.episode_seed();
  return pyb::make_tuple(to_numpy(obs), info);
}

/// Rows [ee(3), obj(3), goal(3), gripper] per state.
pyb::array_t<double> states_array(const Trajectory& t) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.size()), 10);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    m.block<1, 3>(r, 0) = t[i].ee.transpose();
    m.block<1, 3>(r, 3) = t[i].obj.transpose();
    m.block<1, 3>(r, 6) = t[i].goal.transpose();
    m(r, 9) = t[i].gripper;
  }
  return to_numpy(m);
}

pyb::dict transitions_dict(const PlannerEpisode& ep, int obs_dim, int act_dim) {
  const auto n = static_cast<Eigen::Index>(ep.transitions.size());
  Eigen::MatrixXd obs(n, obs_dim), next(n, obs_dim), act(n, act_dim);
  Eigen::VectorXd rew(n);
  pyb::array_t<bool> term(n), trunc(n), succ(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Transition& t = ep.transitions[static_cast<std::size_t>(i)];
    obs.row(i) = t.obs.transpose();
    next.row(i) = t.next_obs.transpose();
    act.row(i) = t.action.transpose();
    rew[i] = t.reward;
    term.mutable_at(i) = t.terminated;
    trunc.mutable_at(i) = t.truncated;
    succ.mutable_at(i) = t.success;
  }
  pyb::dict d;
  d["obs"] = to_numpy(obs);
  d["actions"] = to_numpy(act);
  d["rewards"] = to_numpy(rew);
  d["next_obs"] = to_numpy(next);
  d["terminated"] = term;
  d["truncated"] = trunc;
  d["success"] = succ;
  d["episode_seed"] = ep.episode_seed;
  d["planned"] = to_numpy(ep.planned);
  d["episode_success"] = ep.success;
  return d;
}

pyb::dict spec_dict(const TaskSpec& s) {
  pyb::dict d;
  d["family"] = s.family;
  d["name"] = s.name;
  d["description"] = s.description;
  d["description_detailed"] = s.description_detailed;
  d["state_space"] = s.state_space;
  d["horizon"] = s.horizon;
  d["control_dt"] = s.control_dt;
  d["workspace_low"] = to_numpy(Eigen::VectorXd(s.workspace.lo));
  d["workspace_high"] = to_numpy(Eigen::VectorXd(s.workspace.hi));
  d["obs_low"] = to_numpy(s.obs_low);
  d["obs_high"] = to_numpy(s.obs_high);
  d["action_low"] = to_numpy(s.action_low);
  d["action_high"] = to_numpy(s.action_high);
  return d;
}

pyb::dict vector_info(const VectorStep& r) {
  const auto n = static_cast<pyb::ssize_t>(r.reward.size());
  auto flags = [&](const std::vector<bool>& v) {
    pyb::array_t<bool> a(n);
    for (pyb::ssize_t i = 0; i < n; ++i) a.mutable_at(i) = v[static_cast<std::size_t>(i)];
    return a;
  };
  pyb::dict info;
  info["success"] = flags(r.success);
  info["physics_fault"] = flags(r.physics_fault);
  pyb::array_t<std::uint64_t> seeds(n);
  for (pyb::ssize_t i = 0; i < n; ++i) seeds.mutable_at(i) = r.episode_seed[static_cast<std::size_t>(i)];
  info["episode_seed"] = seeds;
  // Every copy runs the same task, so the task's keys are the same in every row.
  if (n > 0)
    for (const auto& [k, v0] : r.info[0]) {
      if (k == "success" || k == "physics_fault") continue;  // the flags below
      pyb::array_t<double> col(n);
      for (pyb::ssize_t i = 0; i < n; ++i) {
        const auto& m = r.info[static_cast<std::size_t>(i)];
        auto it = m.find(k);
        col.mutable_at(i) = it != m.end() ? it->second : std::nan("");
      }
      info[pyb::str(k)] = col;
    }
  if (std::any_of(r.ended.begin(), r.ended.end(), [](bool b) { return b; })) {
    // Gymnasium's vector convention: an object array, the last observation where a copy ended
    // (None elsewhere), and a mask beside it.
    pyb::list rows;
    for (pyb::ssize_t i = 0; i < n; ++i)
      rows.append(r.ended[static_cast<std::size_t>(i)]
                      ? pyb::object(to_numpy(Eigen::VectorXd(r.final_obs.row(i).transpose())))
                      : pyb::none());
    pyb::module_ np = pyb::module_::import("numpy");
    pyb::object arr = np.attr("empty")(n, pyb::arg("dtype") = "object");
    for (pyb::ssize_t i = 0; i < n; ++i) arr[pyb::int_(i)] = rows[static_cast<std::size_t>(i)];
    info["final_observation"] = arr;
    info["_final_observation"] = flags(r.ended);
  }
  return info;
}

/// Runs one unit as `lwm run` does (tools/cli/lwm.cpp): the effective pipeline and result.json
/// in `out` (default results/<family>-<task>/<pipeline>-s<seed>). Returns result.json's path.
std::string run_unit_to(const std::string& pipeline, const std::vector<std::string>& stages,
                        const std::vector<std::string>& sets, const std::string& out_arg, bool quiet, bool resume) {
  pyb::gil_scoped_release nogil;
  std::lock_guard<std::mutex> lock(host_mutex());
  PipelineConfig config = pipeline_config(pipeline, stages, sets);
  if (config.task.value.empty()) throw Error("no task: give task='family/name'");
  std::string task_dir = config.task.value;
  std::replace(task_dir.begin(), task_dir.end(), '/', '-');
  const fs::path out = !out_arg.empty() ? fs::path(out_arg)
                                        : fs::path("results") / task_dir /
                                              (config.name + "-s" + std::to_string(config.run_config.seed));
  fs::create_directories(out);
  write_file_atomically(out / "pipeline.xml", effective_pipeline_xml(config, host()));
  UnitOptions options;
  options.out_dir = out;
  options.resume = resume;
  if (!quiet)
    options.on_episode = [](const EpisodeRecord& e) {
      std::printf("episode %3d  seed %20llu  %-13s  length %3d  return %8.2f\n", e.index,
                  static_cast<unsigned long long>(e.seed), to_string(e.status).data(), e.length, e.ret);
      std::fflush(stdout);
    };
  RunReport report = run_unit(host(), config, options);
  write_result_file(out / "result.json", report);
  return (out / "result.json").string();
}

void translate(std::exception_ptr p, PyObject* planner_error) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const StateError& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } catch (const PlannerError& e) {
    PyErr_SetString(planner_error, e.what());
  } catch (const Error& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  }
}

}  // namespace

}  // namespace lwm::py

PYBIND11_MODULE(_lwm, m) {
  using namespace lwm::py;
  using pybind11::arg;
  namespace pyb = pybind11;
  m.doc() = "lwm's engine for Python: tasks, the planner as an oracle, vector stepping, units (python/lwm/)";

  static pyb::exception<PlannerError> planner_error(m, "PlannerError", PyExc_RuntimeError);
  bind_render(m);
  pyb::register_exception_translator([](std::exception_ptr p) { translate(p, planner_error.ptr()); });

  m.def("configure", [](std::vector<std::string> plugin_dirs, std::string assets, std::string config) {
          configure(HostPaths{std::move(plugin_dirs), std::move(assets), std::move(config)});
        }, arg("plugin_dirs"), arg("assets"), arg("config"));
  m.def("tasks", [] {
    std::lock_guard<std::mutex> lock(host_mutex());
    return task_names();
  });
  m.def("episode_seed", &lwm::episode_seed, arg("run_seed"), arg("index"),
        "the reset seed of episode `index` of a run with seed `run_seed` (the CLI's rule)");
  m.def("config_dir", [] { return config_dir().string(); });
  m.def("search_path", [] {
    std::lock_guard<std::mutex> lock(host_mutex());
    std::vector<std::string> out;
    for (const auto& p : host().search_path()) out.push_back(p.string());
    return out;
  });
  m.def("stage_slots", [] { return lwm::kind_names([](const lwm::KindInfo& k) { return k.stage; }); },
        "the pipeline's stage slots, in pipeline order (engine/include/lwm/kinds.hpp)");
  m.def("run_unit", &run_unit_to, arg("pipeline"), arg("stages"), arg("sets"), arg("out"), arg("quiet"),
        arg("resume"));

  pyb::class_<EnvCore>(m, "EnvCore")
      .def(pyb::init([](const std::string& name, const pyb::handle& seed, bool terminate_on_success,
                        const pyb::dict& family_options) {
             return std::make_unique<EnvCore>(name, seed_from(seed, "seed"), terminate_on_success,
                                              options_from(family_options));
           }),
           arg("name"), arg("seed"), arg("terminate_on_success"), arg("family_options"))
      .def_property_readonly("name", &EnvCore::name)
      .def_property_readonly("spec", [](const EnvCore& e) { return spec_dict(e.spec()); })
      .def_property_readonly("elapsed", &EnvCore::elapsed)
      .def_property_readonly("episode_seed", &EnvCore::episode_seed)
      .def("reset", &env_reset, arg("seed") = pyb::none(), arg("task_seed") = pyb::none())
      .def("step", &env_step, arg("action"))
      .def("state", [](const EnvCore& e) {
        const lwm::State s = e.state();
        pyb::dict d;
        d["ee"] = to_numpy(Eigen::VectorXd(s.ee));
        d["obj"] = to_numpy(Eigen::VectorXd(s.obj));
        d["goal"] = to_numpy(Eigen::VectorXd(s.goal));
        d["gripper"] = s.gripper;
        return d;
      })
      .def("set_planner", &EnvCore::set_planner, arg("pipeline"), arg("stages"), arg("sets"))
      .def("planner_action", [](EnvCore& e) {
        lwm::Action a;
        {
          pyb::gil_scoped_release nogil;
          a = e.planner_action();
        }
        return to_numpy(a);
      })
      .def("run_planner", [](EnvCore& e, const pyb::handle& seed) {
        const auto s = seed_from(seed, "seed");
        PlannerEpisode ep;
        {
          pyb::gil_scoped_release nogil;
          ep = e.run_planner(s);
        }
        return transitions_dict(ep, e.obs_dim(), e.act_dim());
      }, arg("seed") = pyb::none())
      .def("plan", [](EnvCore& e, const std::string& pipeline, const std::vector<std::string>& stages,
                      const std::vector<std::string>& sets) {
        PlanResult p;
        {
          pyb::gil_scoped_release nogil;
          p = e.plan(pipeline, stages, sets);
        }
        pyb::dict d;
        d["waypoints"] = states_array(p.waypoints);
        d["substates"] = states_array(p.substates);
        d["origin"] = p.origin;
        d["source"] = p.source;
        d["world_model"] = p.world_model_label;
        return d;
      }, arg("pipeline"), arg("stages"), arg("sets"))
      .def("rollout", [](EnvCore& e, const pyb::handle& actions) {
        const Eigen::MatrixXd a = matrix_from(actions, "actions");
        if (a.cols() != e.act_dim())
          throw lwm::Error("actions must have rows of " + std::to_string(e.act_dim()) + " values");
        for (Eigen::Index i = 0; i < a.rows(); ++i) e.check_action(a.row(i).transpose());
        pyb::gil_scoped_release nogil;
        return e.rollout(a);
      }, arg("actions"));

  pyb::class_<VectorEnvCore>(m, "VectorEnvCore")
      .def(pyb::init([](const std::string& name, int n, const pyb::handle& seed, bool terminate_on_success,
                        const pyb::dict& family_options, int threads, long spin_us) {
             return std::make_unique<VectorEnvCore>(name, n, seed_from(seed, "seed"), terminate_on_success,
                                                    options_from(family_options), threads, spin_us);
           }),
           arg("name"), arg("n"), arg("seed"), arg("terminate_on_success"), arg("family_options"), arg("threads"),
           arg("spin_us"))
      .def_property_readonly("num_envs", &VectorEnvCore::size)
      .def_property_readonly("threads", &VectorEnvCore::threads)
      .def("reset", [](VectorEnvCore& v, const pyb::handle& seed) {
        const auto s = seed_from(seed, "seed");
        Eigen::MatrixXd obs;
        {
          pyb::gil_scoped_release nogil;
          obs = v.reset(s);
        }
        pyb::array_t<std::uint64_t> seeds(v.size());
        for (int i = 0; i < v.size(); ++i) seeds.mutable_at(i) = v.env(i).episode_seed();
        pyb::dict info;
        info["episode_seed"] = seeds;
        return pyb::make_tuple(to_numpy(obs), info);
      }, arg("seed") = pyb::none())
      .def("step", [](VectorEnvCore& v, const pyb::handle& actions) {
        const Eigen::MatrixXd a = matrix_from(actions, "actions");
        VectorStep r;
        {
          pyb::gil_scoped_release nogil;
          r = v.step(a);
        }
        const auto n = static_cast<pyb::ssize_t>(v.size());
        pyb::array_t<bool> term(n), trunc(n);
        for (pyb::ssize_t i = 0; i < n; ++i) {
          term.mutable_at(i) = r.terminated[static_cast<std::size_t>(i)];
          trunc.mutable_at(i) = r.truncated[static_cast<std::size_t>(i)];
        }
        return pyb::make_tuple(to_numpy(r.obs), to_numpy(r.reward), term, trunc, vector_info(r));
      }, arg("actions"))
      .def("rollout", [](VectorEnvCore& v, const pyb::handle& actions, long steps) {
        const Eigen::MatrixXd a = matrix_from(actions, "actions");
        for (Eigen::Index i = 0; i < a.rows() && a.cols() == v.env(0).act_dim(); ++i)
          v.env(0).check_action(a.row(i).transpose());
        pyb::gil_scoped_release nogil;
        return v.rollout(a, steps);
      }, arg("actions"), arg("steps"));
}
