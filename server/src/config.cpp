#include "c2g/server/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "c2g/server/path_policy.hpp"

namespace c2g::server {

namespace {
template <typename T>
void get(const YAML::Node& n, const char* key, T* out, const std::string& prefix) {
  if (!n || !n[key]) return;
  try {
    *out = n[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("config key " + prefix + key + ": " + e.what());
  }
}
// A request's budgets: finite and positive (an infinite or zero bound would not bound anything or refuse all work).
void check_timeouts(const ServerConfig& cfg) {
  for (const auto& [name, v] : {std::pair<const char*, double>{"default_timeout_s", cfg.default_timeout_s},
                                {"max_timeout_s", cfg.max_timeout_s}}) {
    if (!std::isfinite(v) || v <= 0 || v > 1e6)
      throw std::runtime_error(std::string("config: ") + name + " must be a number of seconds in (0, 1e6], not " +
                               std::to_string(v));
  }
}
}  // namespace

void load_config_file(const std::string& path, ServerConfig* cfg) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("cannot read config " + path + ": " + e.what());
  }
  YAML::Node s = root["server"] ? root["server"] : root;
  get(s, "id", &cfg->id, "server.");
  get(s, "workers", &cfg->workers, "server.");
  get(s, "load_workers", &cfg->load_workers, "server.");
  get(s, "max_queued_plans", &cfg->max_queued_plans, "server.");
  get(s, "max_queued_loads", &cfg->max_queued_loads, "server.");
  double cache_mb = -1;
  get(s, "cache_mb", &cache_mb, "server.");
  if (cache_mb >= 0) cfg->cache_bytes = static_cast<std::size_t>(cache_mb * 1024.0 * 1024.0);
  get(s, "robots_dir", &cfg->robots_dir, "server.");
  get(s, "models_dir", &cfg->models_dir, "server.");
  get(s, "allow_paths", &cfg->allow_paths, "server.");
  get(s, "path_roots", &cfg->path_roots, "server.");
  get(s, "default_planner", &cfg->default_planner, "server.");
  get(s, "planner_settings", &cfg->planner_settings, "server.");
  for (const auto& [planner, settings] : cfg->planner_settings) {
    if (!find_planner(planner))
      throw std::runtime_error("config key server.planner_settings: no planner '" + planner + "'");
    try {
      check_settings(planner, settings);
    } catch (const InputError& e) {
      throw std::runtime_error(std::string("config key server.planner_settings: ") + e.what());
    }
  }
  get(s, "default_timeout_s", &cfg->default_timeout_s, "server.");
  get(s, "max_timeout_s", &cfg->max_timeout_s, "server.");
  get(s, "status_period_s", &cfg->status_period_s, "server.");
  get(s, "match_wait_s", &cfg->match_wait_s, "server.");
  get(s, "reply_cache", &cfg->reply_cache, "server.");
  get(s, "log_level", &cfg->log_level, "server.");
  YAML::Node d = root["dds"];
  get(d, "domain", &cfg->dds.domain, "dds.");
  get(d, "localhost_only", &cfg->dds.localhost_only, "dds.");
  get(d, "profile_file", &cfg->dds.profile_file, "dds.");
  get(d, "listen", &cfg->dds.listen, "dds.");
  get(d, "peers", &cfg->dds.peers, "dds.");
  get(d, "shm_segment_bytes", &cfg->dds.shm_segment_bytes, "dds.");
  get(d, "socket_buffer_bytes", &cfg->dds.socket_buffer_bytes, "dds.");
  get(d, "security_dir", &cfg->dds.security_dir, "dds.");
  if (cfg->workers < 0 || cfg->load_workers < 1) throw std::runtime_error("config: workers >= 0, load_workers >= 1");
  check_timeouts(*cfg);
}

void ServerFlags::add_to(CLI::App& app) {
  app_ = &app;
  app.add_option("--config", config_path_, "YAML configuration file (flags override it)")->check(CLI::ExistingFile);
  app.add_option("--id", v_.id, "server id on the status topic (default <hostname>-<pid>)");
  app.add_option("--domain", v_.dds.domain, "DDS domain (default: C2G_DOMAIN_ID, else 0)");
  app.add_option("--workers", v_.workers, "planning threads (0 = max(2, cores))");
  app.add_option("--load-workers", v_.load_workers, "workspace load threads")->check(CLI::PositiveNumber);
  app.add_option("--max-queued-plans", v_.max_queued_plans,
                 "plan/C-map requests waiting for a worker before new ones are answered busy (0 = no bound)");
  app.add_option("--max-queued-loads", v_.max_queued_loads,
                 "workspace loads waiting for a worker before new ones are answered busy (0 = no bound)");
  app.add_option("--cache-mb", v_.cache_bytes, "workspace cache bound in MiB")->transform([](std::string s) {
    return std::to_string(static_cast<std::size_t>(std::stod(s) * 1048576.0));
  });
  app.add_option("--robots-dir", v_.robots_dir, "directory of robot files <name>.yaml");
  app.add_option("--models-dir", v_.models_dir, "directory of learned models <robot>/");
  app.add_option("--allow-paths", v_.allow_paths,
                 "accept loads that name a server-side file under a --path-root (true/false; default false)");
  app.add_option("--path-root", v_.path_roots, "folder that path loads may read (repeatable)");
  app.add_option("--default-planner", v_.default_planner, "planner for requests that name none");
  app.add_option("--default-timeout", v_.default_timeout_s, "planner seconds per goal when a request gives none");
  app.add_option("--max-timeout", v_.max_timeout_s,
                 "seconds a request may take from its arrival, all its goals together (also caps its timeout_s)");
  app.add_option("--status-period", v_.status_period_s, "seconds between status messages");
  app.add_option("--log-level", v_.log_level, "trace, debug, info, warn, error");
  app.add_option("--dds-profile", v_.dds.profile_file,
                 "Fast DDS XML profile; its default participant replaces the loopback-only set-up");
  app.add_option("--security", v_.dds.security_dir,
                 "DDS Security identity folder (scripts/make_security.sh; default: C2G_SECURITY_DIR, else none)");
  app.add_option("--listen", v_.dds.listen,
                 "IPv4 address of the interface to serve on (default 127.0.0.1: this machine only)");
  app.add_option("--peer", v_.dds.peers, "IPv4 address of another host's participant to discover (repeatable)");
}

ServerConfig ServerFlags::apply() const {
  ServerConfig cfg;
  if (!config_path_.empty()) load_config_file(config_path_, &cfg);
  auto given = [&](const char* name) { return app_ && app_->count(name) > 0; };
  if (given("--id")) cfg.id = v_.id;
  if (given("--domain")) cfg.dds.domain = v_.dds.domain;
  if (given("--workers")) cfg.workers = v_.workers;
  if (given("--load-workers")) cfg.load_workers = v_.load_workers;
  if (given("--max-queued-plans")) cfg.max_queued_plans = v_.max_queued_plans;
  if (given("--max-queued-loads")) cfg.max_queued_loads = v_.max_queued_loads;
  if (given("--cache-mb")) cfg.cache_bytes = v_.cache_bytes;
  if (given("--robots-dir")) cfg.robots_dir = v_.robots_dir;
  if (given("--models-dir")) cfg.models_dir = v_.models_dir;
  if (given("--allow-paths")) cfg.allow_paths = v_.allow_paths;
  if (given("--path-root")) cfg.path_roots = v_.path_roots;
  if (given("--default-planner")) cfg.default_planner = v_.default_planner;
  if (given("--default-timeout")) cfg.default_timeout_s = v_.default_timeout_s;
  if (given("--max-timeout")) cfg.max_timeout_s = v_.max_timeout_s;
  if (given("--status-period")) cfg.status_period_s = v_.status_period_s;
  if (given("--log-level")) cfg.log_level = v_.log_level;
  if (given("--dds-profile")) cfg.dds.profile_file = v_.dds.profile_file;
  if (given("--security")) cfg.dds.security_dir = v_.dds.security_dir;
  if (given("--listen")) cfg.dds.listen = v_.dds.listen;
  if (given("--peer")) cfg.dds.peers = v_.dds.peers;
  check_timeouts(cfg);
  if (cfg.allow_paths) {
    if (cfg.path_roots.empty()) throw std::runtime_error("allow_paths is on but no path_roots (--path-root) are given");
    canonical_roots(cfg.path_roots);  // each must exist
  }
  return cfg;
}

}  // namespace c2g::server
