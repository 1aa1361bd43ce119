// c2g.Client: the service's C++ client library (client/include/c2g/client/client.hpp) for Python.
#include "c2g/client/client.hpp"

#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bindings.hpp"
#include "c2g/common/image_codec.hpp"
#include "c2g/common/status.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "field_kwargs.hpp"

namespace c2g::python {

namespace {

// Reply-level failures raise, with the server's message; "timeout" raises c2g.TimeoutError.
void check(Status s, const std::string& message, const char* call) {
  if (s == Status::kOk) return;
  throw ServiceFailure(to_string(s), std::string(call) + ": " + message);
}

// A goal of a reply, with the round trip and the server that answered.
Result reply_result(const GoalResult& g, const PlanReply& r, std::size_t dof) {
  Result out = to_result(g, static_cast<int>(dof), [](const Rows& a) -> const Rows& { return a; });
  out.time_ms["round_trip"] = r.round_trip_ms;
  out.server_id = r.server_id;
  return out;
}

// Image bytes for an array (PNG: uint8 grey, bool as True = obstacle, uint16 depth in millimetres).
std::vector<uint8_t> encode_array(const py::array& a, std::string* kind) {
  if (a.ndim() != 2) throw InputError("workspace array: expected a 2-D image (rows x columns)");
  const int rows = static_cast<int>(a.shape(0)), cols = static_cast<int>(a.shape(1));
  if (a.dtype().is(py::dtype::of<uint16_t>())) {
    auto c = py::array_t<uint16_t, py::array::c_style | py::array::forcecast>::ensure(a);
    *kind = "depth";
    return encode_png(c.data(), rows, cols, 1, 16, static_cast<std::size_t>(cols) * 2);
  }
  if (!a.dtype().is(py::dtype::of<uint8_t>()) && !a.dtype().is(py::dtype::of<bool>()))
    throw InputError("workspace array: dtype must be uint8 (grey image), bool (True = obstacle) or uint16 (depth, mm)");
  auto c = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<uint8_t> grey(c.data(), c.data() + c.size());
  if (a.dtype().is(py::dtype::of<bool>()))
    for (auto& g : grey) g = g ? 0 : 255;  // True -> 0 = obstacle, False -> 255 = free
  *kind = "image";
  return encode_png(grey.data(), rows, cols, 1, 8, static_cast<std::size_t>(cols));
}

class PyClient {
 public:
  PyClient(const py::object& domain, const std::string& server, double connect_timeout, double call_timeout,
           const std::string& security, const std::string& listen, const std::vector<std::string>& peers) {
    ClientOptions o;
    o.dds.domain = domain.is_none() ? -1 : domain.cast<int>();
    o.dds.security_dir = security;
    o.dds.listen = listen;
    o.dds.peers = peers;
    o.server_id = server;
    o.request_timeout_s = call_timeout;
    client_ = std::make_unique<Client>(o);
    bool ok;
    {
      py::gil_scoped_release unlocked;
      ok = client_->connect(connect_timeout);
    }
    if (!ok)
      throw ConnectFailure(client_->last_error() + " (start one with `c2g serve`, or plan in-process with c2g.Scene)");
  }

  std::string load_workspace(const std::string& robot, const py::object& workspace, const std::string& kind,
                             const std::string& name, bool send_path, const py::kwargs& params) {
    WorkspaceUpload up;
    std::error_code ec;
    if (std::filesystem::is_regular_file(robot, ec)) {
      RobotFilePayload rp = read_robot_file_payload(robot);
      up.robot_yaml = std::move(rp.text);
      for (auto& [file, data] : rp.files) up.robot_files.push_back({file, std::move(data)});
    } else {
      up.robot = robot;  // a robot the server has (c2g serve --robots-dir)
    }
    up.kind = kind;
    set_fields(params, "load_workspace", static_cast<SourceParams*>(&up), static_cast<RobotSourceParams*>(&up));
    up.name = name;
    if (py::isinstance<py::array>(workspace)) {
      up.data = encode_array(py::reinterpret_borrow<py::array>(workspace), &up.kind);
      if (up.name.empty()) up.name = up.kind == "depth" ? "array-depth.png" : "array.png";
    } else if (py::isinstance<py::bytes>(workspace)) {
      const std::string b = workspace.cast<std::string>();
      up.data.assign(b.begin(), b.end());
      if (up.kind.empty() && up.name.empty())
        throw InputError("workspace bytes: give kind='image' | 'depth' | 'octomap' or a name with an extension");
    } else {
      const std::string path = py::str(workspace);
      if (up.name.empty()) up.name = path;
      if (send_path) {
        up.path = std::filesystem::absolute(path, ec).string();
      } else {
        std::ifstream f(path, std::ios::binary);
        if (!f) throw InputError("cannot read workspace file " + path);
        up.data.assign(std::istreambuf_iterator<char>(f), {});
      }
    }
    LoadReply r;
    {
      py::gil_scoped_release unlocked;
      r = client_->load_workspace(up);
    }
    check(r.status, r.message, "load_workspace");
    return r.workspace_id;
  }

  py::object plan(const std::string& ws, const py::object& start, const py::object& goals, const std::string& planner,
                  double timeout, bool smooth, unsigned seed, const TimingParams& timing,
                  const std::map<std::string, double>& settings, double call_timeout) {
    const auto s = config_from(start, "start");
    std::vector<std::vector<double>> gs;
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(goals);
    const bool one = a && a.ndim() == 1;
    if (one) {
      gs.push_back(config_from(goals, "goals"));
    } else if (a && a.ndim() == 2) {
      for (py::ssize_t i = 0; i < a.shape(0); ++i) gs.emplace_back(a.data(i, 0), a.data(i, 0) + a.shape(1));
    } else {
      throw InputError("goals: expected one goal [a, b] or a list of goals [[a, b], ...] (radians)");
    }
    PlanParams p;
    p.planner = planner;
    p.timeout_s = timeout;
    p.smooth = smooth;
    p.seed = seed;
    p.timing = timing;
    p.settings = settings;
    p.call_timeout_s = call_timeout;
    PlanReply r;
    {
      py::gil_scoped_release unlocked;
      r = client_->plan(ws, s, gs, p);
    }
    // With one result per goal the reply's status only summarises them ("1 of 3 goals failed"): each goal's
    // outcome is its Result's status. Without results the request failed as a whole.
    if (r.results.size() != gs.size())
      check(r.status == Status::kOk ? Status::kInternalError : r.status,
            r.status == Status::kOk ? "the reply has " + std::to_string(r.results.size()) + " results for " +
                                          std::to_string(gs.size()) + " goals"
                                    : r.message,
            "plan");
    py::list out;
    for (const auto& g : r.results) out.append(reply_result(g, r, s.size()));
    if (one && out.size() == 1) return out[0];
    return std::move(out);
  }

  py::array_t<uint8_t> cmap(const std::string& ws, double call_timeout) {
    CMapReply r;
    {
      py::gil_scoped_release unlocked;
      r = client_->cmap(ws, call_timeout);
    }
    check(r.status, r.message, "cmap");
    return cmap_array(r.shape, r.cells);
  }

  void drop(const std::string& ws, double call_timeout) {
    LoadReply r;
    {
      py::gil_scoped_release unlocked;
      r = client_->drop_workspace(ws, call_timeout);
    }
    check(r.status, r.message, "drop_workspace");
  }

  py::list servers() const {
    py::list out;
    for (const auto& s : client_->servers()) {
      py::dict d;
      d["server_id"] = s.status.server_id;
      d["protocol"] = s.status.protocol;
      d["version"] = s.status.version;
      d["host"] = s.status.host;
      d["pid"] = s.status.pid;
      d["uptime_s"] = s.status.uptime_s;
      d["accepting"] = s.status.accepting;
      d["workers"] = s.status.workers;
      d["robots"] = s.status.robots;
      d["planners"] = s.status.planners;
      d["cache_bytes"] = s.status.cache_bytes;
      d["default_timeout_s"] = s.status.default_timeout_s;
      d["max_timeout_s"] = s.status.max_timeout_s;
      out.append(d);
    }
    return out;
  }

  void close() {
    py::gil_scoped_release unlocked;
    client_.reset();
  }
  Client& get() {
    if (!client_) throw InputError("this c2g.Client is closed");
    return *client_;
  }

 private:
  std::unique_ptr<Client> client_;
};

}  // namespace

void bind_client(py::module_& m) {
  static const std::string load_doc =
      "Loads a workspace on a server and returns its id. robot: a server robot's name or a robot file (sent with the "
      "files it names); workspace: a path, the file's bytes or a 2-D numpy array (as c2g.Scene); send_path: let the "
      "server read the path itself. The robot source's and the workspace source's parameters, by keyword (the server "
      "applies the same defaults):\n" +
      fields_doc<RobotSourceParams>() + fields_doc<SourceParams>();
  py::class_<PyClient>(m, "Client", R"(The c2g planning service over DDS (a running `c2g serve`).

Connects on construction (raises c2g.ConnectError when no server answers within connect_timeout). domain: the DDS
domain (None = C2G_DOMAIN_ID, else 0); traffic stays on this machine unless listen (this host's IPv4 address on the
network) and peers (the servers' addresses) or a Fast DDS profile say otherwise.
Reply-level errors raise c2g.ServiceError (.status, the server's message); no reply in time raises
c2g.TimeoutError. Per-goal planning outcomes are Result.status values, as with c2g.Scene.)")
      .def(py::init<const py::object&, const std::string&, double, double, const std::string&, const std::string&,
                    const std::vector<std::string>&>(),
           py::kw_only(), py::arg("domain") = py::none(), py::arg("server") = "", py::arg("connect_timeout") = 10.0,
           py::arg("call_timeout") = 30.0, py::arg("security") = "", py::arg("listen") = "127.0.0.1",
           py::arg("peers") = std::vector<std::string>{})
      .def(
          "load_workspace",
          [](PyClient& c, const std::string& robot, const py::object& ws, const std::string& kind,
             const std::string& name, bool send_path, const py::kwargs& params) {
            c.get();
            return c.load_workspace(robot, ws, kind, name, send_path, params);
          },
          py::arg("robot"), py::arg("workspace"), py::kw_only(), py::arg("kind") = "", py::arg("name") = "",
          py::arg("send_path") = false, load_doc.c_str())
      .def(
          "plan",
          [](PyClient& c, const std::string& ws, const py::object& start, const py::object& goals,
             const std::string& planner, double timeout, bool smooth, unsigned seed, bool timing,
             const std::map<std::string, double>& settings, double call_timeout, const py::kwargs& timing_options) {
            c.get();
            TimingParams t;
            t.enabled = timing;
            set_fields(timing_options, "plan", static_cast<TimingOptions*>(&t));
            return c.plan(ws, start, goals, planner, timeout, smooth, seed, t, settings, call_timeout);
          },
          py::arg("workspace_id"), py::arg("start"), py::arg("goals"), py::kw_only(), py::arg("planner") = "",
          py::arg("timeout") = 0.0, py::arg("smooth") = true, py::arg("seed") = 1u, py::arg("timing") = false,
          py::arg("settings") = std::map<std::string, double>{}, py::arg("call_timeout") = 0.0,
          "Plans from start to one goal (returns a Result) or to several (a list of Results, one per goal). "
          "timing=True also times each path under the robot's joint limits (Result.timed), as Scene.plan.")
      .def(
          "cmap",
          [](PyClient& c, const std::string& ws, double call_timeout) {
            c.get();
            return c.cmap(ws, call_timeout);
          },
          py::arg("workspace_id"), py::kw_only(), py::arg("call_timeout") = 0.0,
          "The server's C-map of a workspace (as Scene.cmap()).")
      .def(
          "drop_workspace",
          [](PyClient& c, const std::string& ws, double call_timeout) {
            c.get();
            c.drop(ws, call_timeout);
          },
          py::arg("workspace_id"), py::kw_only(), py::arg("call_timeout") = 0.0)
      .def("servers", &PyClient::servers, "The servers that announced themselves recently (dicts).")
      .def("close", &PyClient::close, "Leaves the DDS domain (also at exit of a with-block).")
      .def(
          "__enter__", [](PyClient& c) -> PyClient& { return c; }, py::return_value_policy::reference)
      .def("__exit__", [](PyClient& c, const py::args&) { c.close(); });
}

}  // namespace c2g::python
