#pragma once
// What every parameter of a field list says about itself. A list is an X-macro of rows
//   X(type, name, default, used_by, unit, label, help, zero_is_default)
// from which its struct and its visitor are made (C2G_PARAM_MEMBER, C2G_PARAM_VISIT below). The name is the C++
// member, the IDL member, the Python keyword and, with '-' for '_', the CLI flag; the wire copy, the content hash,
// the CLI flags, the Python keywords and the docs tables all walk the list, so a new parameter is one row here
// and one member in idl/c2g.idl (docs/design.md, "How to add a field"). A new workspace-source row changes every
// workspace id and routing key (they hash the rows in order): bump the content-hash tags with it
// (protocol/src/content_hash.cpp, docs/service.md); Protocol.WorkspaceIdsAreTheDocumentedHash holds the hash to the
// documented recipe.
#include <array>
#include <optional>
#include <string>
#include <type_traits>

namespace c2g {

using Vec3 = std::array<double, 3>;

struct FieldInfo {
  const char* name;
  const char* used_by;   // the workspace kinds that read it ("image", "depth"); "" for every request
  const char* unit;      // "m", "px", "rad", "s", "" for a plain number
  const char* label;     // the words the engine's messages use for it ("metres per pixel")
  const char* help;      // one line for the CLI, Python and the docs
  bool zero_is_default;  // zero is not a valid value: on the wire it stands for the default (a peer left it unset)
};

// "max_range" -> "--max-range".
inline std::string cli_flag(const FieldInfo& f) {
  std::string s = std::string("--") + f.name;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

// True when the field is read for a workspace of this kind ("" used_by: always).
inline bool used_by_kind(const FieldInfo& f, const std::string& kind) {
  return *f.used_by == '\0' || kind == f.used_by;
}

// True for an optional row (robot_params.hpp's OptionalVec3): unset means "not given".
template <class T>
struct is_optional_field : std::false_type {};
template <class T>
struct is_optional_field<std::optional<T>> : std::true_type {};

// A zero in a field whose zero is not valid becomes that field's default (what a peer that left it unset meant).
// (for_each_field of P is found by argument-dependent lookup.)
template <class P>
void zeros_to_defaults(P* params) {
  for_each_field(*params, [](const FieldInfo& f, auto& value, const auto& def) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      if (f.zero_is_default && value == 0) value = def;
    }
  });
}

}  // namespace c2g

#define C2G_PARAM_MEMBER(type, name, def, used_by, unit, label, help, zero) type name = def;
// Calls v(info, member, default) for one row; `p` is the struct (const or not) being walked.
#define C2G_PARAM_VISIT(type, name, def, used_by, unit, label, help, zero)            \
  {                                                                                   \
    static constexpr ::c2g::FieldInfo kInfo{#name, used_by, unit, label, help, zero}; \
    v(kInfo, p.name, static_cast<type>(def));                                         \
  }
// The two visitors of a list's struct, for const and non-const structs alike: for_each_field(p, v) calls
// v(const FieldInfo&, member, default) for every row of LIST, in list order.
#define C2G_FIELD_VISITORS(Struct, LIST)        \
  template <class V>                            \
  void for_each_field(Struct& p, V&& v) {       \
    LIST(C2G_PARAM_VISIT)                       \
  }                                             \
  template <class V>                            \
  void for_each_field(const Struct& p, V&& v) { \
    LIST(C2G_PARAM_VISIT)                       \
  }
