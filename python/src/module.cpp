// PYBIND11_MODULE c2g._c2g: the exceptions, the result type, Scene and (with the service) Client.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "c2g/common/status.hpp"
#include "c2g/robot/robot_files.hpp"

namespace c2g::python {

namespace {

std::string format_ms(const std::map<std::string, double>& t) {
  auto it = t.find("total");
  if (it == t.end()) return "";
  char b[32];
  std::snprintf(b, sizeof b, ", %.3g ms", it->second);
  return b;
}

}  // namespace

py::array_t<double> trajectory_array(const std::vector<std::vector<double>>& rows, int dof) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(dof)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < dof; ++j)
      w(static_cast<py::ssize_t>(i), j) = j < static_cast<int>(rows[i].size()) ? rows[i][j] : 0;
  return a;
}

Timed timed_arrays(double duration, const std::vector<double>& t, const std::vector<std::vector<double>>& q,
                   const std::vector<std::vector<double>>& qd, const std::vector<std::vector<double>>& qdd, int dof) {
  Timed out;
  out.duration = duration;
  out.t = py::array_t<double>(static_cast<py::ssize_t>(t.size()), t.data());
  out.q = trajectory_array(q, dof);
  out.qd = trajectory_array(qd, dof);
  out.qdd = trajectory_array(qdd, dof);
  return out;
}

std::vector<double> config_from(const py::handle& obj, const char* what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>();
  }
  if (!a || a.ndim() != 1)
    throw InputError(std::string(what) + ": expected a sequence of joint values (radians), e.g. [0.5, 0.3]");
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::array<double, 3> xy_or_xyz(const py::handle& obj, const char* what) {
  const auto b = config_from(obj, what);
  if (b.size() != 2 && b.size() != 3) throw InputError(std::string(what) + ": expected x, y[, z] (metres)");
  return {b[0], b[1], b.size() == 3 ? b[2] : 0.0};
}

py::array_t<uint8_t> cmap_array(const std::vector<int>& shape, const std::vector<uint8_t>& cells) {
  std::vector<py::ssize_t> dims(shape.begin(), shape.end());
  py::array_t<uint8_t> a(dims);
  std::copy(cells.begin(), cells.end(), a.mutable_data());
  return a;
}

void bind_result(py::module_& m) {
  py::class_<Timed>(m, "Timed", "A timed trajectory: one row per sample, from rest at the start to rest at the goal.")
      .def_readonly("duration", &Timed::duration, "seconds")
      .def_readonly("t", &Timed::t, "sample times (s), every sample_period, the last at duration")
      .def_readonly("q", &Timed::q, "N x dof positions (rad)")
      .def_readonly("qd", &Timed::qd, "N x dof velocities (rad/s)")
      .def_readonly("qdd", &Timed::qdd, "N x dof accelerations (rad/s^2)");
  py::class_<Result>(m, "Result", "One plan's outcome (docs/contract.md): the same fields as `c2g plan --json`.")
      .def_readonly("status", &Result::status, "contract status: 'ok', 'start_in_collision', 'unreachable', ...")
      .def_readonly("message", &Result::message, "what is wrong when status is not 'ok'")
      .def_readonly("planner", &Result::planner)
      .def_readonly("trajectory", &Result::trajectory, "N x dof float64 array, start ... goal (radians)")
      .def_readonly("length", &Result::length, "sum of joint-space distances between waypoints (radians)")
      .def_readonly("verified", &Result::verified, "every segment passed the exact collision check")
      .def_readonly("repaired", &Result::repaired, "the learned path was completed by another search")
      .def_readonly("time_ms", &Result::time_ms, "milliseconds by phase; 'total' always")
      .def_readonly("server_id", &Result::server_id, "the server that planned ('' in-process)")
      .def_readonly("timed", &Result::timed, "the Timed trajectory when timing=True was asked for, else None")
      .def_property_readonly("ok", [](const Result& r) { return r.status == "ok"; })
      .def("__repr__", [](const Result& r) {
        std::string s = "<c2g.Result " + r.status + " " + r.planner;
        if (r.status == "ok") {
          char b[96];
          std::snprintf(b, sizeof b, ": %zd waypoints, length %.4g rad%s", r.trajectory.shape(0), r.length,
                        r.repaired ? ", repaired" : "");
          s += b;
        } else {
          s += ": " + r.message;
        }
        return s + format_ms(r.time_ms) + ">";
      });
}

PYBIND11_MODULE(_c2g, m) {
  m.doc() = "c2g: learned cost-to-go motion planning (in-process Scene, service Client)";
  m.attr("__version__") = C2G_VERSION_STRING;
  // c2g.Error is the base of every error this package raises; c2g.InputError (bad arguments or files) is also a
  // ValueError, c2g.TimeoutError also the built-in TimeoutError, c2g.ConnectError also a ConnectionError.
  auto make = [&](const char* name, std::vector<PyObject*> bases, const char* doc) {
    py::tuple t(bases.size());
    for (std::size_t i = 0; i < bases.size(); ++i) t[i] = py::reinterpret_borrow<py::object>(bases[i]);
    PyObject* cls = PyErr_NewExceptionWithDoc((std::string("c2g.") + name).c_str(), doc, t.ptr(), nullptr);
    if (!cls) throw py::error_already_set();
    m.add_object(name, py::reinterpret_steal<py::object>(cls));
    return cls;
  };
  static PyObject* error = make("Error", {PyExc_RuntimeError}, "Base of the errors raised by c2g.");
  static PyObject* input_error =
      make("InputError", {error, PyExc_ValueError}, "A bad argument or input file; the message names the problem.");
  static PyObject* service_error =
      make("ServiceError", {error}, "The service answered with an error status (.status) and a message.");
  static PyObject* timeout_error =
      make("TimeoutError", {service_error, PyExc_TimeoutError}, "No reply within the call's timeout.");
  static PyObject* connect_error =
      make("ConnectError", {error, PyExc_ConnectionError}, "No c2g server answered on the DDS domain.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error, e.what());
    } catch (const ServiceFailure& e) {
      PyObject* cls = e.status == "timeout" ? timeout_error : service_error;
      py::object exc = py::reinterpret_borrow<py::object>(cls)(e.status + ": " + e.what());
      exc.attr("status") = e.status;
      exc.attr("server_message") = std::string(e.what());
      PyErr_SetObject(cls, exc.ptr());
    } catch (const ConnectFailure& e) {
      PyErr_SetString(connect_error, e.what());
    }
  });
  bind_result(m);
  bind_scene(m);
#ifdef C2G_PYTHON_WITH_CLIENT
  bind_client(m);
#endif
  m.def("robot_file", &resolve_robot_file, py::arg("name_or_path"),
        "The robot file for a path or a shipped robot's name ('planar2', 'arm3').");
  m.def("models_search_path", &models_search_path, "Folders searched for shipped robots and models, in order.");
  m.def("default_model_dir", &default_model_dir, py::arg("robot_file"),
        "The trained model folder of a robot file ('' when none).");
}

}  // namespace c2g::python
