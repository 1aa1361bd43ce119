// c2g.Scene: a robot in one workspace, planned in this process (the engine's PlanningScene).
#include <pybind11/stl.h>

#include <mutex>

#include "bindings.hpp"
#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/image_codec.hpp"
#include "c2g/common/status.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/render/render_loader.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/trajectory/rows.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "field_kwargs.hpp"

namespace c2g::python {

namespace {

Config to_config(const std::vector<double>& v) {
  return Eigen::Map<const Config>(v.data(), static_cast<long>(v.size()));
}

// The fast C-map builder's tables of this Python process, shared by its scenes.
std::shared_ptr<CMapTables> module_tables() {
  static const auto tables = std::make_shared<CMapTables>();
  return tables;
}

class Scene {
 public:
  Scene(const std::string& robot, const py::object& workspace, const std::string& kind, const py::object& model,
        const std::string& name, const py::kwargs& params) {
    robot_file_ = resolve_robot_file(robot);
    auto robot_model = load_robot(robot_file_);
    WorkspaceSpec spec;
    spec.kind = kind;
    set_fields(params, "Scene", &spec.params, &spec.robot);
    scene_ = std::make_shared<const PlanningScene>(load(workspace, name, robot_model, &spec), module_tables());
    // model: None = the robot's shipped model (loaded on the first learned plan), False = none, else a folder.
    if (model.is_none()) {
      model_dir_ = default_model_dir(robot_file_);
    } else if (py::isinstance<py::bool_>(model)) {
      if (model.cast<bool>()) throw InputError("model: give a folder, None (the shipped model) or False (none)");
    } else {
      model_dir_ = py::str(model);
      ensure_model();  // an explicit model fails here, not at the first plan
    }
  }

  Result plan(const py::object& start, const py::object& goal, const std::string& planner, double timeout, bool smooth,
              unsigned seed, bool timing, const std::map<std::string, double>& settings,
              const py::kwargs& timing_options) {
    PlanRequest req;
    req.settings = settings;
    req.start = to_config(config_from(start, "start"));
    req.goal = to_config(config_from(goal, "goal"));
    req.planner = planner;
    req.options.timeout_s = timeout;
    req.options.smooth = smooth;
    req.options.seed = seed;
    req.options.timing = timing;
    set_fields(timing_options, "plan", &req.options.timing_options);
    PlanResult r;
    std::shared_ptr<const LearnedContext> learned;
    {
      py::gil_scoped_release unlocked;
      if (planner_needs_model(planner)) learned = ensure_model();
      r = scene_->plan(req, learned.get());
    }
    if (r.status == Status::kBadRequest && !learned && planner_needs_model(planner))
      r.message += " (give model='DIR' or a 'model:' key in " + robot_file_ + ")";
    return to_result(r, scene_->robot().dof(), [](const auto& a) { return rows_of(a); });
  }

  py::array_t<uint8_t> cmap() {
    const CMap* m;
    {
      py::gil_scoped_release unlocked;
      m = &scene_->cmap();
    }
    return cmap_array(m->n, m->cells);
  }

  // Dijkstra's cost-to-go (radians of joint-space path) to the goal's cell, inf where blocked or unreachable.
  py::array_t<float> cost_to_go(const py::object& goal) {
    const Config g = to_config(config_from(goal, "goal"));
    const CMap& m = scene_->cmap();
    if (g.size() != m.dims() || !scene_->robot().within_limits(g))
      throw InputError("goal: expected " + std::to_string(m.dims()) + " joint values within the joint limits");
    CostField f;
    {
      py::gil_scoped_release unlocked;
      f = dijkstra(m, m.flat(m.cell_of(g)));
    }
    std::vector<py::ssize_t> dims(m.n.begin(), m.n.end());
    py::array_t<float> a(dims);
    std::copy(f.cost.begin(), f.cost.end(), a.mutable_data());
    return a;
  }

  void render(const std::string& path, const py::object& result, const py::object& start, const py::object& goal) {
    Path traj;
    if (!result.is_none()) {
      const auto t = result.cast<const Result&>().trajectory.unchecked<2>();
      for (py::ssize_t i = 0; i < t.shape(0); ++i) {
        Config q(t.shape(1));
        for (py::ssize_t j = 0; j < t.shape(1); ++j) q[j] = t(i, j);
        traj.push_back(q);
      }
    }
    const Config s =
        start.is_none() ? (traj.empty() ? Config() : traj.front()) : to_config(config_from(start, "start"));
    const Config g = goal.is_none() ? (traj.empty() ? Config() : traj.back()) : to_config(config_from(goal, "goal"));
    py::gil_scoped_release unlocked;
    const auto learned = ensure_model();
    render_library(/*beside_executable=*/false).scene(path, *scene_, traj, g, s, learned.get());
  }

  int dof() const { return scene_->robot().dof(); }
  std::string kind() const { return scene_->robot().kind(); }
  const std::string& robot_file() const { return robot_file_; }
  const std::string& model_dir() const { return model_dir_; }
  std::vector<std::pair<double, double>> limits() const {
    std::vector<std::pair<double, double>> out;
    for (const auto& l : scene_->robot().limits()) out.emplace_back(l.min, l.max);
    return out;
  }
  // [min0, max0, min1, max1]: matplotlib's imshow extent for a 2-D C-map transposed (joint 0 across).
  std::vector<double> extent() const {
    const auto& l = scene_->robot().limits();
    return {l[0].min, l[0].max, l[1].min, l[1].max};
  }

 private:
  static PlacedWorkspace load(const py::object& ws, const std::string& name, std::shared_ptr<const RobotModel> robot,
                              WorkspaceSpec* spec) {
    if (py::isinstance<py::array>(ws)) {
      const py::array a = py::reinterpret_borrow<py::array>(ws);
      if (a.ndim() != 2) throw InputError("workspace array: expected a 2-D image (rows x columns)");
      const int rows = static_cast<int>(a.shape(0)), cols = static_cast<int>(a.shape(1));
      spec->name = name.empty() ? "array" : name;
      if (a.dtype().is(py::dtype::of<bool>()) || a.dtype().is(py::dtype::of<uint8_t>())) {
        // bool: True = obstacle; uint8: grey, below `threshold` = obstacle (as an image file).
        const bool occupancy = a.dtype().is(py::dtype::of<bool>());
        auto c = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
        std::vector<uint8_t> gray(c.data(), c.data() + c.size());
        if (occupancy)
          for (auto& g : gray) g = g ? 0 : 255;
        if (!spec->kind.empty() && spec->kind != "image")
          throw InputError("workspace array: a uint8 or bool array is an image");
        auto placed = place_robot(robot, *spec);
        return {placed, workspace_from_gray(gray, rows, cols, *placed, spec->params, spec->name)};
      }
      if (a.dtype().is(py::dtype::of<uint16_t>())) {  // a depth image in millimetres
        auto c = py::array_t<uint16_t, py::array::c_style | py::array::forcecast>::ensure(a);
        const std::vector<uint8_t> png = encode_png(c.data(), rows, cols, 1, 16, static_cast<std::size_t>(cols) * 2);
        spec->kind = "depth";
        return load_workspace(png, robot, *spec);
      }
      throw InputError(
          "workspace array: dtype must be uint8 (grey image), bool (True = obstacle) or uint16 (depth, mm)");
    }
    if (py::isinstance<py::bytes>(ws)) {
      const std::string b = ws.cast<std::string>();
      spec->name = name;
      if (spec->kind.empty() && spec->name.empty())
        throw InputError("workspace bytes: give kind='image' | 'depth' | 'octomap' or a name with an extension");
      return load_workspace(std::vector<uint8_t>(b.begin(), b.end()), robot, *spec);
    }
    const std::string path = py::str(ws);  // str or os.PathLike
    spec->name = path;
    return load_workspace(read_file_bytes(path), robot, *spec);
  }

  // The learned context, made with the model on first use; null without a model.
  std::shared_ptr<const LearnedContext> ensure_model() {
    std::lock_guard<std::mutex> lock(model_mu_);
    if (!learned_ && !model_dir_.empty())
      learned_ = std::make_shared<const LearnedContext>(scene_, LearnedModel::load(model_dir_, scene_->robot()));
    return learned_;
  }

  std::string robot_file_, model_dir_;
  std::shared_ptr<const PlanningScene> scene_;
  std::mutex model_mu_;
  std::shared_ptr<const LearnedContext> learned_;
};

}  // namespace

void bind_scene(py::module_& m) {
  // Kept for the module's life: pybind11 keeps the pointers.
  static const std::string scene_doc = R"(A robot in one workspace, planned in this process (no server needed).

robot: a robot file or a shipped robot's name ('planar2', 'arm3').
workspace: a file path (overhead image, 16-bit depth PNG, OctoMap .bt/.ot), the file's bytes (with kind= or
name=), or a 2-D numpy array: uint8 grey image (below threshold = obstacle), bool (True = obstacle) or uint16
depth in millimetres. kind: 'image' | 'depth' | 'octomap' (default: from the file name). model: None = the robot's
shipped model (loaded on the first learned plan), a folder, or False for none. The robot source's and the workspace
source's parameters, by keyword (the c2g tool's flags):
)" + fields_doc<RobotSourceParams>() + fields_doc<SourceParams>();
  static const std::string plan_doc =
      "Plans from start to goal (radians); never raises for planning outcomes: see Result.status. settings: the "
      "planner's settings by name over its defaults (docs/contract.md), e.g. {'max_lazy_rounds': 50}. timing=True "
      "also times the path under the robot's joint limits (Result.timed), with these options by keyword:\n" +
      fields_doc<TimingOptions>();
  py::class_<Scene>(m, "Scene", scene_doc.c_str())
      .def(py::init<const std::string&, const py::object&, const std::string&, const py::object&, const std::string&,
                    const py::kwargs&>(),
           py::arg("robot"), py::arg("workspace"), py::kw_only(), py::arg("kind") = "", py::arg("model") = py::none(),
           py::arg("name") = "")
      .def("plan", &Scene::plan, py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("planner") = kDefaultPlanner,
           py::arg("timeout") = kDefaultTimeoutS, py::arg("smooth") = true, py::arg("seed") = 1u,
           py::arg("timing") = false, py::arg("settings") = std::map<std::string, double>{}, plan_doc.c_str())
      .def("cmap", &Scene::cmap, "The C-map: uint8 array of shape (n0, n1[, n2]), 1 = in collision, axis j = joint j.")
      .def("cost_to_go", &Scene::cost_to_go, py::arg("goal"),
           "Dijkstra's cost-to-go to the goal's cell (radians), the C-map's shape, inf where blocked or unreachable.")
      .def("render", &Scene::render, py::arg("path"), py::arg("result") = py::none(), py::kw_only(),
           py::arg("start") = py::none(), py::arg("goal") = py::none(),
           "Writes the picture of c2g render (workspace, C-map, cost-to-go, path) to a PNG.")
      .def_property_readonly("dof", &Scene::dof)
      .def_property_readonly("robot_kind", &Scene::kind)
      .def_property_readonly("robot_file", &Scene::robot_file)
      .def_property_readonly("model_dir", &Scene::model_dir, "'' when the scene has no learned model")
      .def_property_readonly("joint_limits", &Scene::limits, "[(min, max), ...] per joint, radians")
      .def_property_readonly("extent", &Scene::extent,
                             "[min0, max0, min1, max1]: imshow(cmap.T, origin='lower', extent=scene.extent)");
}

}  // namespace c2g::python
