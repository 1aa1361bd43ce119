#include "c2g/server/planning_service.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/protocol/content_hash.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/server/path_policy.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g::server {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

bool valid_robot_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

// Everything one workspace holds: its scene and its learned context.
std::size_t entry_bytes(const CachedWorkspace& e) {
  return e.scene->memory_bytes() + (e.learned ? e.learned->memory_bytes() : 0);
}

void log_evicted(const std::vector<std::string>& ids) {
  for (const auto& id : ids) spdlog::info("cache: evicted {}", id);
}

// Text fields name files and appear in messages: a NUL in one would cut a path or an error message short (an
// exception's what() ends at the first NUL, so a name that starts with one gave an empty message).
void check_no_nul(const WorkspaceUpload& up) {
  const std::pair<const char*, const std::string*> fields[] = {{"robot name", &up.robot},
                                                               {"robot description", &up.robot_yaml},
                                                               {"workspace file name", &up.name},
                                                               {"workspace kind", &up.kind},
                                                               {"workspace path", &up.path}};
  for (const auto& [field, text] : fields) {
    const auto at = text->find('\0');
    if (at != std::string::npos)
      throw InputError("the " + std::string(field) + " contains a NUL character (at byte " + std::to_string(at) + ")");
  }
}

// The files of an inline robot become files on this machine: only plain relative names, a bounded number of them.
void check_robot_files(const WorkspaceUpload& up) {
  constexpr std::size_t kMaxFiles = 64;
  if (up.robot_files.empty()) return;
  if (up.robot_yaml.empty()) throw InputError("robot files were sent without the robot file's text (robot_yaml)");
  if (up.robot_files.size() > kMaxFiles)
    throw InputError("robot files: " + std::to_string(up.robot_files.size()) + " files, at most 64");
  static const std::regex name_rule("[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*");
  std::size_t total = 0;
  for (const auto& f : up.robot_files) {
    bool ok = f.name.size() <= 255 && std::regex_match(f.name, name_rule);
    for (const auto& part : fs::path(f.name)) ok = ok && part != "." && part != "..";
    if (!ok)
      throw InputError("robot file name '" + f.name.substr(0, 80) +
                       "': a relative path of letters, digits, '.', '_', '-' and '/' with no '.' or '..' part");
    for (const auto& g : up.robot_files) {
      if (&g != &f && g.name == f.name) throw InputError("robot file name '" + f.name + "' is sent twice");
      if (g.name.size() > f.name.size() && g.name.compare(0, f.name.size() + 1, f.name + "/") == 0)
        throw InputError("robot file name '" + f.name + "' is also a folder of '" + g.name + "'");
    }
    total += f.data.size();
    if (*fs::path(f.name).begin() != *fs::path(up.robot_files[0].name).begin())
      throw InputError("robot file names must all start with the robot file's folder ('" + f.name + "' and '" +
                       up.robot_files[0].name + "' do not)");
  }
  constexpr std::size_t kMaxBytes = std::size_t(256) << 20;
  if (total > kMaxBytes) throw InputError("robot files: " + std::to_string(total) + " bytes, at most 256 MiB");
}

// A private folder removed with everything in it when it goes out of scope.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (fs::temp_directory_path() / "c2g-robot-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a folder for the robot's files");
    path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

// The outcome of one load, shared with the concurrent requests for the same workspace.
struct PlanningService::Loaded {
  LoadOutcome outcome;
  std::shared_ptr<CachedWorkspace> entry;
};

namespace {
ServiceOptions with_shipped_folders(ServiceOptions opt) {
  if (!opt.robots_dir.empty() && !opt.models_dir.empty()) return opt;
  const std::vector<std::string> path = models_search_path();
  const std::string shipped = path.empty() ? "models" : path.front();
  if (opt.robots_dir.empty()) opt.robots_dir = shipped + "/robots";
  if (opt.models_dir.empty()) opt.models_dir = shipped;
  return opt;
}
}  // namespace

PlanningService::PlanningService(ServiceOptions opt, std::string name)
    : opt_(with_shipped_folders(std::move(opt))),
      name_(std::move(name)),
      cache_(opt_.cache_bytes),
      tables_(std::make_shared<CMapTables>(opt_.cache_bytes / 2)) {}

PlanningService::~PlanningService() = default;

void PlanningService::shutdown() { shutting_down_ = true; }

std::vector<std::string> PlanningService::robot_names() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(opt_.robots_dir, ec)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string PlanningService::robot_list() const {
  std::string out;
  for (const auto& n : robot_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

CacheStats PlanningService::cache_stats() const { return cache_.stats(); }

// Robot file text by name; throws InputError.
std::string PlanningService::robot_text(const std::string& name) {
  std::lock_guard<std::mutex> lk(robots_mu_);
  auto it = robot_texts_.find(name);
  if (it != robot_texts_.end()) return it->second;
  if (!valid_robot_name(name)) throw InputError("bad robot name '" + name + "' (letters, digits, _ and - only)");
  fs::path p = fs::path(opt_.robots_dir) / (name + ".yaml");
  std::ifstream f(p);
  if (!f) throw InputError("unknown robot '" + name + "' (no " + p.string() + "; have: " + robot_list() + ")");
  std::stringstream ss;
  ss << f.rdbuf();
  robot_texts_[name] = ss.str();
  return ss.str();
}

// A robot sent as text that equals one of our robot files is that robot (and gets its learned model).
std::string PlanningService::own_robot_name(const std::string& text) {
  for (const auto& n : robot_names()) {
    try {
      if (robot_text(n) == text) return n;
    } catch (const InputError&) {
    }
  }
  return "inline";
}

std::string PlanningService::own_robot_name(const std::string& text, const std::vector<RobotFile>& files) {
  const std::string name = own_robot_name(text);
  if (files.empty() || name == "inline") return name;
  try {
    const auto ours = robot_file_assets((fs::path(opt_.robots_dir) / (name + ".yaml")).string());
    if (ours.size() != files.size()) return "inline";
    for (const auto& own : ours) {  // (name, path)
      const auto sent =
          std::find_if(files.begin(), files.end(), [&](const RobotFile& f) { return f.name == own.first; });
      if (sent == files.end() || sent->data != read_file_bytes(own.second)) return "inline";
    }
    return name;
  } catch (const InputError&) {
    return "inline";
  }
}

// The rule of default_model_dir(), with the server's folders: a robot of ours uses its file's `model:` key, else its
// own model (<models-dir>/<name>) where one is shipped; any other robot, an uploaded one too (whose keys name no file
// of ours), the model of its joint count (joints-N in the models folder). A joint-count model takes the robot's
// limits, so it is loaded once per robot definition.
std::shared_ptr<const LearnedModel> PlanningService::model_for(const std::string& robot_name, const RobotModel& robot) {
  std::string dir;
  const fs::path own = fs::path(opt_.models_dir) / robot_name;
  std::error_code ec;
  if (robot_name != "inline") {
    try {
      dir = model_key_dir((fs::path(opt_.robots_dir) / (robot_name + ".yaml")).string());
    } catch (const InputError& e) {
      spdlog::warn("no learned model for {}: {}", robot_name, e.what());
      return nullptr;
    }
    if (dir.empty() && fs::is_regular_file(own / "model.yaml", ec)) dir = own.string();
  }
  if (dir.empty()) dir = joint_count_model_dir(opt_.models_dir, robot.dof());
  const std::string key = dir + "\n" + robot.definition();
  std::lock_guard<std::mutex> lk(models_mu_);
  auto it = models_.find(key);
  if (it != models_.end()) return it->second;
  std::shared_ptr<const LearnedModel> m;
  if (!dir.empty()) {
    try {
      m = LearnedModel::load(dir, robot);
      spdlog::info("learned model for {}: {}", robot_name, m->description());
    } catch (const std::exception& e) {
      spdlog::warn("no learned model for {}: {}", robot_name, e.what());
    }
  }
  // Uploaded robots each load their own copy: keep at most 16, dropping those no cached workspace holds.
  constexpr std::size_t kMaxModels = 16;
  if (models_.size() >= kMaxModels)
    for (auto i = models_.begin(); i != models_.end();)
      i = i->second.use_count() <= 1 ? models_.erase(i) : std::next(i);
  models_[key] = m;
  return m;
}

LoadOutcome PlanningService::load(const WorkspaceUpload& up) {
  const auto t0 = Clock::now();
  LoadOutcome out;
  std::string robot_name, text, name;
  std::vector<uint8_t> from_path;
  const std::vector<uint8_t>* bytes = &up.data;
  WorkspaceParams canon;
  try {
    check_no_nul(up);
    check_robot_files(up);
    // A robot file of ours is ours only with our copies of its files (a changed mesh is the sender's robot).
    robot_name = up.robot_yaml.empty() ? up.robot : own_robot_name(up.robot_yaml, up.robot_files);
    text = up.robot_yaml.empty() ? robot_text(up.robot) : up.robot_yaml;
    if (up.data.empty()) {
      if (up.path.empty()) throw InputError("no workspace: give data bytes or a path");
      if (!opt_.allow_paths) throw InputError("this server does not read paths (allow_paths: false): send bytes");
      from_path = read_under_roots(up.path, opt_.path_roots);
      bytes = &from_path;
    }
    name = !up.name.empty() ? up.name : up.path;
    canon = canonical_params(up, name);
  } catch (const InputError& e) {
    out.status = Status::kBadRequest;
    out.message = e.what();
    return out;
  }
  // Our robot (by name, or its text with our copies of its files) is its text; the sender's robot includes its files.
  out.workspace_id = workspace_id(robot_name == "inline" ? robot_identity(up, text) : text, canon, *bytes);
  if (cache_.get(out.workspace_id)) {
    out.status = Status::kOk;
    out.cache_hit = true;
    out.load_ms = ms_since(t0);
    return out;
  }
  // One load per id at a time; later uploads of the same workspace wait for its outcome.
  std::promise<std::shared_ptr<Loaded>> promise;
  std::shared_future<std::shared_ptr<Loaded>> pending;
  {
    std::lock_guard<std::mutex> lk(loading_mu_);
    auto it = loading_.find(out.workspace_id);
    if (it != loading_.end()) {
      pending = it->second;
    } else {
      loading_[out.workspace_id] = promise.get_future().share();
    }
  }
  if (pending.valid()) {
    const auto first = pending.get();
    out.status = first->outcome.status;
    out.message = first->outcome.message;
    out.cache_hit = first->entry != nullptr;
    out.load_ms = ms_since(t0);
    return out;
  }
  auto loaded = std::make_shared<Loaded>();
  loaded->outcome = build(out.workspace_id, robot_name, text, up.robot_files, *bytes, canon, name, &loaded->entry);
  promise.set_value(loaded);
  {
    std::lock_guard<std::mutex> lk(loading_mu_);
    loading_.erase(out.workspace_id);
  }
  out.status = loaded->outcome.status;
  out.message = loaded->outcome.message;
  out.load_ms = ms_since(t0);
  return out;
}

LoadOutcome PlanningService::build(const std::string& id, const std::string& robot_name, const std::string& text,
                                   const std::vector<RobotFile>& files, const std::vector<uint8_t>& bytes,
                                   const WorkspaceParams& canon, const std::string& name,
                                   std::shared_ptr<CachedWorkspace>* entry) {
  const auto t0 = Clock::now();
  LoadOutcome out;
  try {
    const WorkspaceSpec spec = to_spec(canon, name);
    // A robot file of ours is read as that file, so that a URDF it points at is found beside it. A robot sent inline
    // is read under a files root, files or not, so that no key, however spelled, makes us read a path of ours: its
    // files, and only those, are written into a private folder first.
    std::string source = (fs::path(opt_.robots_dir) / (robot_name + ".yaml")).string(), files_root;
    std::unique_ptr<ScratchDir> scratch;
    if (robot_name == "inline") {
      scratch = std::make_unique<ScratchDir>();
      files_root = scratch->path();
      source = (fs::path(files_root) / "robot file sent").string();
      if (files.empty() && std::regex_search(text, std::regex("(^|\n)[ \t]*urdf[ \t]*:")))
        throw InputError(
            "a robot sent inline cannot point at a URDF file on the server: send the URDF and its meshes with it "
            "(robot_files; c2g and the clients do so for a robot file), or use a robot file of the server's robots "
            "folder by name");
      for (const auto& f : files) {
        const fs::path p = fs::path(files_root) / f.name;
        fs::create_directories(p.parent_path());
        std::ofstream out(p, std::ios::binary);
        out.write(reinterpret_cast<const char*>(f.data.data()), static_cast<std::streamsize>(f.data.size()));
        if (!out.flush()) throw std::runtime_error("cannot write the robot's file " + f.name + " here");
      }
      // The names start with the robot file's folder (robot_file_assets()): the robot file sits in it.
      if (!files.empty())
        source = (fs::path(files_root) / *fs::path(files[0].name).begin() / "robot file sent").string();
    }
    std::shared_ptr<const RobotModel> robot = parse_robot_yaml(text, source, files_root);
    auto scene = std::make_shared<const PlanningScene>(load_workspace(bytes, robot, spec), tables_);
    scene->cmap();  // the first plan should not pay for it
    auto e = std::make_shared<CachedWorkspace>();
    if (auto m = model_for(robot_name, scene->robot())) e->learned = std::make_shared<const LearnedContext>(scene, m);
    e->id = id;
    e->robot = robot_name;
    e->description = spec.kind + " " + spec.name;
    e->scene = scene;
    e->bytes = entry_bytes(*e);
    log_evicted(cache_.put(e));
    log_evicted(cache_.set_shared_bytes(tables_->memory_bytes(), id));
    *entry = e;
    out.status = Status::kOk;
    spdlog::info("loaded {} ({}, robot {}, {} bytes in, {:.1f} MB cached) in {:.1f} ms", id, e->description, robot_name,
                 bytes.size(), e->bytes / 1048576.0, ms_since(t0));
  } catch (const InputError& e) {
    out.status = Status::kBadRequest;
    out.message = e.what();
  } catch (const std::bad_alloc&) {
    out.status = Status::kInternalError;
    out.message = "out of memory while loading the workspace";
  } catch (const std::exception& e) {
    out.status = Status::kInternalError;
    out.message = std::string("workspace load failed: ") + e.what();
  }
  return out;
}

std::shared_ptr<CachedWorkspace> PlanningService::lookup(const std::string& id, Status* status, std::string* message) {
  auto entry = cache_.get(id);
  if (!entry) {
    *status = Status::kUnknownWorkspace;
    *message = "workspace '" + id + "' is not loaded on server " + name_ +
               " (never loaded, evicted, or the server restarted): load it again";
  }
  return entry;
}

PlanOutcome PlanningService::plan(const GoalsQuery& q) {
  PlanOutcome out;
  auto batch = prepare_plan(q, &out);
  if (!batch) return out;
  plan_goals(*batch, 0, batch->goals.size());
  return finish_plan(*batch);
}

std::shared_ptr<PlanBatch> PlanningService::prepare_plan(const GoalsQuery& q, PlanOutcome* refused) {
  if (q.goals.empty()) {
    refused->status = Status::kBadRequest;
    refused->message = "no goal given";
    return nullptr;
  }
  if (!std::isfinite(q.timeout_s) || q.timeout_s < 0) {
    refused->status = Status::kBadRequest;
    refused->message = "timeout_s must be a finite number >= 0";
    return nullptr;
  }
  auto entry = lookup(q.workspace_id, &refused->status, &refused->message);
  if (!entry) return nullptr;
  auto b = std::make_shared<PlanBatch>();
  b->entry = std::move(entry);
  PlanRequest& pr = b->request;
  pr.start = q.start;
  pr.planner = q.planner.empty() ? opt_.default_planner : q.planner;
  pr.options.timeout_s = q.timeout_s > 0 ? std::min(q.timeout_s, opt_.max_timeout_s) : opt_.default_timeout_s;
  pr.options.smooth = q.smooth;
  pr.options.seed = q.seed;
  if (auto it = opt_.planner_settings.find(pr.planner); it != opt_.planner_settings.end()) pr.settings = it->second;
  for (const auto& [k, v] : q.settings) pr.settings[k] = v;
  pr.options.timing = q.timing;
  pr.options.timing_options = q.timing_options;
  pr.options.cancel = &shutting_down_;
  // max_timeout_s bounds the whole request from its arrival (queueing and all its goals), not only each goal.
  pr.options.stop_by = steady_after(opt_.max_timeout_s);
  b->goals = q.goals;
  b->results.resize(q.goals.size());
  return b;
}

void PlanningService::plan_goals(PlanBatch& b, std::size_t begin, std::size_t end) {
  end = std::min(end, b.goals.size());
  if (begin >= end) return;
  PlanRequest pr = b.request;
  // Many goals of the learned planner: their goal heads in one batch (one matrix product instead of one per goal).
  if (end - begin > 1 && b.entry->learned && planner_needs_model(pr.planner) && !shutting_down_) {
    try {
      b.entry->learned->prefetch(std::vector<Config>(b.goals.begin() + static_cast<std::ptrdiff_t>(begin),
                                                     b.goals.begin() + static_cast<std::ptrdiff_t>(end)),
                                 Termination(pr.options));
    } catch (const std::exception&) {
      // plan() below reports the same failure per goal, as a status
    }
  }
  for (std::size_t i = begin; i < end; ++i) {
    if (shutting_down_) {
      refuse_goals(b, i, end);
      return;
    }
    if (std::chrono::steady_clock::now() >= pr.options.stop_by) {
      answer_unplanned(b, i, end, Status::kTimeout, request_budget() + ", ran out before this goal was planned");
      return;
    }
    pr.goal = b.goals[i];
    PlanResult res = b.entry->scene->plan(pr, b.entry->learned.get());
    if (res.planner.empty()) res.planner = pr.planner;
    if (res.status == Status::kTimeout && std::chrono::steady_clock::now() >= pr.options.stop_by)
      res.message += " (" + request_budget() + " ran out)";
    b.results[i] = std::move(res);
  }
}

std::string PlanningService::request_budget() const {
  std::ostringstream os;
  os << "the request's budget, max_timeout_s = " << opt_.max_timeout_s << " s for all its goals";
  return os.str();
}

void PlanningService::refuse_goals(PlanBatch& b, std::size_t begin, std::size_t end) {
  answer_unplanned(b, begin, end, Status::kInternalError, "server " + name_ + " is shutting down: goal not planned");
}

void PlanningService::answer_unplanned(PlanBatch& b, std::size_t begin, std::size_t end, Status status,
                                       const std::string& message) {
  for (std::size_t i = begin; i < std::min(end, b.results.size()); ++i) {
    PlanResult& res = b.results[i];
    res = PlanResult{};
    res.status = status;
    res.message = message;
    res.planner = b.request.planner;
  }
}

PlanOutcome PlanningService::finish_plan(PlanBatch& b) {
  PlanOutcome out;
  out.cache_hit = true;
  out.status = Status::kOk;
  std::size_t failed = 0;
  std::string first_message;
  for (const auto& res : b.results) {
    if (res.status != Status::kOk && failed++ == 0) {
      out.status = res.status;
      first_message = res.message;
    }
  }
  out.results = std::move(b.results);
  // Planning may have computed an encoding, goal functions or the depth field of a proof: keep the bound honest.
  log_evicted(cache_.resize(b.entry->id, entry_bytes(*b.entry)));
  if (failed == 1 && out.results.size() == 1) {
    out.message = first_message;
  } else if (failed > 0) {
    out.message =
        std::to_string(failed) + " of " + std::to_string(out.results.size()) + " goals failed; first: " + first_message;
  }
  return out;
}

CMapOutcome PlanningService::cmap(const std::string& workspace_id) {
  CMapOutcome out;
  auto entry = lookup(workspace_id, &out.status, &out.message);
  if (!entry) return out;
  out.cmap = entry->scene->cmap();
  out.status = Status::kOk;
  return out;
}

Status PlanningService::drop(const std::string& workspace_id) {
  return cache_.erase(workspace_id) ? Status::kOk : Status::kUnknownWorkspace;
}

}  // namespace c2g::server
