#pragma once
// Python keyword arguments made from a field list (c2g/params/field.hpp): the keywords are the fields' names, a
// Vec3 field takes a sequence of 3 numbers, an optional one 2 or 3 (x, y[, z]), None leaves the default, and an unknown
// keyword is an error naming it.
#include <sstream>
#include <string>
#include <type_traits>

#include "bindings.hpp"
#include "c2g/common/status.hpp"
#include "c2g/params/field.hpp"

namespace c2g::python {

// Sets the field of *params named `name` from `obj` when the list has it; appends its fields to `known`.
template <class P>
bool set_field(P* params, const std::string& name, const py::handle& obj, std::string* known) {
  bool found = false;
  for_each_field(*params, [&](const FieldInfo& f, auto& value, const auto&) {
    *known += (known->empty() ? "" : ", ") + std::string(f.name);
    if (name != f.name || found) return;
    found = true;
    if (obj.is_none()) return;
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T>) {
      try {
        value = obj.template cast<T>();
      } catch (const py::cast_error&) {
        throw InputError(name + ": expected " + (std::is_integral_v<T> ? "an integer" : "a number"));
      }
    } else if constexpr (is_optional_field<T>::value) {
      value = xy_or_xyz(obj, f.name);
    } else {
      const auto v = config_from(obj, f.name);
      if (v.size() != value.size()) throw InputError(name + ": expected 3 numbers");
      for (std::size_t i = 0; i < v.size(); ++i) value[i] = v[i];
    }
  });
  return found;
}

// Sets the fields of the lists `params...` named in kwargs; throws InputError naming an unknown keyword (and the
// known ones) or a value of the wrong kind.
template <class... P>
void set_fields(const py::kwargs& kwargs, const char* what, P*... params) {
  for (const auto& [key, obj] : kwargs) {
    const std::string name = py::str(key);
    std::string known;
    bool found = false;
    ((found = set_field(params, name, obj, &known) || found), ...);  // every list in order, for `known`
    if (!found) throw InputError(std::string(what) + ": unknown keyword '" + name + "' (known: " + known + ")");
  }
}

// One docstring line per field: "  mpp = 0.00390625 (m): image: size of one pixel".
template <class P>
std::string fields_doc() {
  std::ostringstream out;
  P p;
  for_each_field(p, [&out](const FieldInfo& f, const auto&, const auto& def) {
    out << "  " << f.name << " = ";
    using T = std::decay_t<decltype(def)>;
    if constexpr (std::is_arithmetic_v<T>) {
      out << def;
    } else if constexpr (is_optional_field<T>::value) {
      out << "None";
    } else {
      out << "(" << def[0] << ", " << def[1] << ", " << def[2] << ")";
    }
    if (*f.unit) out << " (" << f.unit << ")";
    out << ": " << (*f.used_by ? std::string(f.used_by) + ": " : "") << f.help << "\n";
  });
  return out.str();
}

}  // namespace c2g::python
