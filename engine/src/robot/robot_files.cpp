// Search rules for shipped robots and their models (robot_files.hpp).
#include "c2g/robot/robot_files.hpp"

#include <dlfcn.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

#include "c2g/common/status.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

namespace fs = std::filesystem;

namespace {

// The file of the executable or shared object that contains this function (the tool, or the Python module).
fs::path this_binary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_binary), &info) != 0 && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    fs::path p = fs::canonical(info.dli_fname, ec);
    if (!ec) return p;
  }
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec);
}

bool is_models_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "robots", ec);
}

}  // namespace

std::vector<std::string> models_search_path() {
  std::vector<std::string> out;
  auto add = [&](const fs::path& p) {
    if (!is_models_dir(p)) return;
    const std::string s = fs::weakly_canonical(p).string();
    for (const auto& o : out)
      if (o == s) return;
    out.push_back(s);
  };
  if (const char* env = std::getenv("C2G_MODELS_DIR"); env && *env) add(env);
  fs::path dir = this_binary().parent_path();
  for (int up = 0; up <= 5 && !dir.empty(); ++up) {
    add(dir / "share" / "c2g" / "models");
    add(dir / "models");
    if (dir == dir.root_path()) break;
    dir = dir.parent_path();
  }
  return out;
}

std::string resolve_robot_file(const std::string& name_or_path) {
  std::error_code ec;
  if (name_or_path.empty()) throw InputError("--robot: empty (give a robot file or a shipped name such as planar2)");
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const bool looks_like_name = name_or_path.find('/') == std::string::npos;
  if (looks_like_name) {
    std::string file = name_or_path;
    if (fs::path(file).extension() != ".yaml") file += ".yaml";
    for (const auto& dir : models_search_path()) {
      const fs::path p = fs::path(dir) / "robots" / file;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  }
  std::string searched;
  for (const auto& dir : models_search_path()) searched += (searched.empty() ? "" : ", ") + dir + "/robots";
  throw InputError("cannot open robot file " + name_or_path +
                   (looks_like_name
                        ? " (no shipped robot of that name in " +
                              (searched.empty() ? std::string("any models folder; set C2G_MODELS_DIR") : searched) + ")"
                        : ""));
}

namespace {
// The folder of a parsed robot file's `model:` key, "" without one; throws InputError when it holds no model.yaml.
std::string model_key_of(const YAML::Node& root, const fs::path& file) {
  if (!root.IsMap() || !root["model"]) return "";
  fs::path dir = root["model"].as<std::string>("");
  if (dir.is_relative()) dir = file.parent_path() / dir;
  std::error_code ec;
  if (!fs::is_regular_file(dir / "model.yaml", ec))
    throw InputError(file.string() + ": key 'model': no model.yaml in " + dir.string());
  return dir.lexically_normal().string();
}
}  // namespace

std::string model_key_dir(const std::string& robot_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(robot_file);
  } catch (const YAML::Exception&) {
    return "";  // load_robot reports the file's problem in field terms
  }
  return model_key_of(root, robot_file);
}

std::string default_model_dir(const std::string& robot_file) {
  const fs::path file(robot_file);
  std::error_code ec;
  YAML::Node root;
  try {
    root = YAML::LoadFile(robot_file);
  } catch (const YAML::Exception&) {
    return "";  // load_robot reports the file's problem in field terms
  }
  if (const std::string keyed = model_key_of(root, file); !keyed.empty()) return keyed;
  const fs::path guess = file.parent_path() / ".." / file.stem();
  if (fs::is_regular_file(guess / "model.yaml", ec)) return guess.lexically_normal().string();
  // Both robot file forms list one `joints` entry per planned joint. A joint-count model serves the robot only on
  // C-maps of its cells: for other cells there is no default model (the planners that need none still run).
  if (root.IsMap() && root["joints"] && root["joints"].IsSequence()) {
    const int dof = static_cast<int>(root["joints"].size());
    std::vector<std::string> dirs{(file.parent_path() / "..").lexically_normal().string()};  // a copied models tree
    for (const auto& dir : models_search_path()) dirs.push_back(dir);
    for (const auto& dir : dirs) {
      const std::string m = joint_count_model_dir(dir, dof);
      if (m.empty()) continue;
      try {
        const YAML::Node spec = YAML::LoadFile(m + "/model.yaml");
        if (root["cmap"] && spec["cells"] &&
            root["cmap"]["cells"].as<std::vector<int>>() == spec["cells"].as<std::vector<int>>())
          return m;
      } catch (const YAML::Exception&) {
        return m;  // LearnedModel::load names what is wrong with it
      }
      return "";
    }
  }
  return "";
}

RobotFilePayload read_robot_file_payload(const std::string& robot_file) {
  RobotFilePayload out;
  const std::vector<uint8_t> text = read_file_bytes(robot_file);
  out.text.assign(text.begin(), text.end());
  try {
    for (const auto& [name, path] : robot_file_assets(robot_file)) out.files.push_back({name, read_file_bytes(path)});
  } catch (const InputError& e) {
    out.files.clear();
    out.why = e.what();
  }
  return out;
}

std::string joint_count_model_dir(const std::string& models_dir, int dof) {
  const fs::path dir = fs::path(models_dir) / ("joints-" + std::to_string(dof));
  std::error_code ec;
  return fs::is_regular_file(dir / "model.yaml", ec) ? dir.lexically_normal().string() : "";
}

}  // namespace c2g
