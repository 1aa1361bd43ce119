#pragma once
// CLI flags made from a field list (c2g/params/field.hpp): one option per field, named after it, with its help,
// unit and default. A Vec3 field takes "x,y,z", an optional one "x,y[,z]" (z = 0 when left out).
#include <CLI/CLI.hpp>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "c2g/params/field.hpp"

namespace c2g::tool {

inline std::string field_help(const FieldInfo& f) {
  std::string h = *f.used_by ? std::string(f.used_by) + ": " + f.help : std::string(f.help);
  return *f.unit ? h + " (" + f.unit + ")" : h;
}

template <class P>
void add_field_options(CLI::App* app, P* params) {
  for_each_field(*params, [app](const FieldInfo& f, auto& value, const auto& def) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T>) {
      app->add_option(cli_flag(f), value, field_help(f))->capture_default_str();
    } else if constexpr (is_optional_field<T>::value) {
      const std::string flag = cli_flag(f);
      app->add_option_function<std::vector<double>>(
             flag,
             [&value, flag](const std::vector<double>& v) {
               if (v.size() != 2 && v.size() != 3) throw CLI::ValidationError(flag, "needs 2 or 3 numbers x,y[,z]");
               value = Vec3{v[0], v[1], v.size() == 3 ? v[2] : 0.0};
             },
             field_help(f))
          ->delimiter(',');
    } else {
      std::ostringstream d;
      d << def[0] << ',' << def[1] << ',' << def[2];
      const std::string flag = cli_flag(f);
      app->add_option_function<std::vector<double>>(
             flag,
             [&value, flag](const std::vector<double>& v) {
               if (v.size() != value.size()) throw CLI::ValidationError(flag, "needs 3 numbers x,y,z");
               for (std::size_t i = 0; i < v.size(); ++i) value[i] = v[i];
             },
             field_help(f))
          ->delimiter(',')
          ->default_str(d.str());
    }
  });
}

// The flags of the fields of the lists P... whose label the message names ("... metres per pixel ..." -> "--mpp").
template <class... P>
std::string flags_named_in(const std::string& message) {
  std::string flags;
  auto add = [&](const FieldInfo& f, const auto&, const auto&) {
    if (message.find(f.label) != std::string::npos) flags += (flags.empty() ? "" : ", ") + cli_flag(f);
  };
  (for_each_field(P{}, add), ...);
  return flags;
}

}  // namespace c2g::tool
