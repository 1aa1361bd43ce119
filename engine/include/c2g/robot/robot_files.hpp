#pragma once
// Where the shipped robots and trained models are, so that a user can say `--robot planar2` and need no --model.
//
// A robot argument is a file path when such a file exists; otherwise it is a shipped robot's name ("planar2" or
// "planar2.yaml"), looked up as <models>/robots/<name>.yaml in each folder of models_search_path(), in order:
//   1. $C2G_MODELS_DIR (when set);
//   2. from the folder of the binary that holds this code (the `c2g` tool or the Python module) and up to five
//      folders above it: <folder>/share/c2g/models (an install prefix) and <folder>/models (a source tree with
//      build/bin/c2g or build/python/c2g in it).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace c2g {

// Existing folders that hold robots/, in search order (see above).
std::vector<std::string> models_search_path();

// The robot file for a path or a shipped name; throws InputError listing the folders searched.
std::string resolve_robot_file(const std::string& name_or_path);

// The trained model that belongs to a robot file, "" when there is none: the file's `model:` key (a folder,
// relative to the robot file's folder unless absolute), else <robot folder>/../<file stem>/ when that holds
// model.yaml (models/robots/planar2.yaml -> models/planar2), else the model of its joint count,
// joints-<N>/ beside the robot file's folder or in a folder of models_search_path() (models/joints-2 serves every
// 2-joint arm). Throws InputError when `model:` names a folder without model.yaml.
std::string default_model_dir(const std::string& robot_file);

// The folder of the robot file's `model:` key (relative to the robot file's folder unless absolute), "" when it has
// none (or cannot be parsed); throws InputError when that folder holds no model.yaml. The first step of
// default_model_dir, and the server's for its own robots.
std::string model_key_dir(const std::string& robot_file);

// A robot file as a client sends it inline: its text (a server recognises its own robot files by it) and the files it
// names (robot_file_assets(): name from the robot file's folder, bytes). When a named file cannot be read, `files`
// is empty and `why` says what failed: a server that has this robot file still takes it, any other says why not.
// Throws InputError when the robot file itself cannot be read.
struct RobotFilePayload {
  std::string text;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> files;
  std::string why;
};
RobotFilePayload read_robot_file_payload(const std::string& robot_file);

// <models_dir>/joints-<dof> when it holds a model, else "".
std::string joint_count_model_dir(const std::string& models_dir, int dof);

}  // namespace c2g
