#pragma once
// The Python module c2g._c2g (pybind11): one result type shared by in-process and service plans, the in-process
// Scene, and the service Client. The pure-Python package c2g (python/c2g/__init__.py) re-exports them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "c2g/params/status.hpp"

namespace c2g::python {

namespace py = pybind11;

// One plan's outcome, as c2g plan --json gives it (docs/contract.md): status a contract name ("ok", "unreachable",
// ...), trajectory an N x dof float64 array from start to goal, length in radians, time_ms by phase.
// A timed trajectory (c2g plan --json's "timed"): seconds, radians, rad/s, rad/s^2, one row per sample.
struct Timed {
  double duration = 0;
  py::array_t<double> t, q, qd, qdd;
};

struct Result {
  std::string status, message, planner, server_id;
  py::array_t<double> trajectory;
  double length = 0;
  bool verified = false, repaired = false;
  std::map<std::string, double> time_ms;
  std::optional<Timed> timed;  // None unless timing was asked for and the plan is ok
};

// Raised to Python as c2g.ServiceError (c2g.TimeoutError for status "timeout") with .status and the server's
// message; ConnectFailure as c2g.ConnectError.
struct ServiceFailure : std::runtime_error {
  ServiceFailure(std::string status_name, const std::string& message)
      : std::runtime_error(message), status(std::move(status_name)) {}
  std::string status;
};
struct ConnectFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

py::array_t<double> trajectory_array(const std::vector<std::vector<double>>& rows, int dof);
// The arrays of a timed trajectory from its rows (one per sample time t).
Timed timed_arrays(double duration, const std::vector<double>& t, const std::vector<std::vector<double>>& q,
                   const std::vector<std::vector<double>>& qd, const std::vector<std::vector<double>>& qdd, int dof);

// The Python result of either instance of the one result type (c2g/params/plan_result.hpp): the engine's (Scene) or
// the protocol's (Client); `rows` gives the rows of one of its arrays.
template <class PlanResultT, class RowsFn>
Result to_result(const PlanResultT& r, int dof, RowsFn rows) {
  Result out;
  out.status = to_string(r.status);
  out.message = r.message;
  out.planner = r.planner;
  out.trajectory = trajectory_array(rows(r.trajectory), dof);
  out.length = r.length;
  out.verified = r.verified;
  out.repaired = r.repaired;
  out.time_ms = r.time_ms;
  if (r.timed)
    out.timed =
        timed_arrays(r.timed->duration, r.timed->t, rows(r.timed->q), rows(r.timed->qd), rows(r.timed->qdd), dof);
  return out;
}
// A configuration from a Python sequence or 1-D array; throws InputError naming `what` otherwise.
std::vector<double> config_from(const py::handle& obj, const char* what);
// An optional vector keyword such as `base=`: x, y[, z] (metres; z 0 when left out); throws InputError naming it
// otherwise.
std::array<double, 3> xy_or_xyz(const py::handle& obj, const char* what);
// A C-map as an array of shape (n0, n1[, n2]) (a copy).
py::array_t<uint8_t> cmap_array(const std::vector<int>& shape, const std::vector<uint8_t>& cells);

void bind_result(py::module_& m);
void bind_scene(py::module_& m);
void bind_client(py::module_& m);  // only in builds with the service

}  // namespace c2g::python
