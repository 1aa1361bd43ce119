#pragma once
// Where `c2g plan` and `c2g cmap` do their work: in this process (a PlanningScene) or on a running server (the
// client library). One interface, chosen once per command by choose_backend(); the commands do not branch on it.
// Header-only so that builds without the service (C2G_BUILD_SERVICE=OFF) need not exclude a source file.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "c2g/cmap/cmap.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "no_server_error.hpp"
#include "scene_options.hpp"
#ifdef C2G_WITH_SERVICE
#include "server_probe.hpp"
#endif

namespace c2g::tool {

class Backend {
 public:
  virtual ~Backend() = default;
  virtual bool remote() const = 0;
  virtual PlanResult plan(const PlanRequest& req) = 0;
  // The centre-state C-map (docs/contract.md).
  virtual CMap cmap() = 0;
  // The scene in this process (loaded on first use also for a remote backend: rendering needs it).
  const LocalScene& scene() {
    if (!scene_.scene) scene_ = so_.load();
    return scene_;
  }

 protected:
  explicit Backend(SceneOptions& so) : so_(so) {}
  SceneOptions& so_;
  LocalScene scene_;
};

class LocalBackend : public Backend {
 public:
  explicit LocalBackend(SceneOptions& so) : Backend(so) {}
  bool remote() const override { return false; }
  PlanResult plan(const PlanRequest& req) override { return scene().plan(req); }
  CMap cmap() override { return scene().scene->cmap(); }
};

#ifdef C2G_WITH_SERVICE
class RemoteBackend : public Backend {
 public:
  RemoteBackend(std::unique_ptr<Client> client, SceneOptions& so, const RemoteOptions& ro)
      : Backend(so), client_(std::move(client)), ro_(ro) {}
  bool remote() const override { return true; }
  PlanResult plan(const PlanRequest& req) override { return remote_plan(*client_, so_, ro_, req); }
  CMap cmap() override { return remote_cmap(*client_, so_, ro_); }

 private:
  std::unique_ptr<Client> client_;
  RemoteOptions ro_;
};
#endif

// The flags that choose the backend: --remote, --domain, --connect-timeout, ... when the tool has the service.
struct BackendOptions {
#ifdef C2G_WITH_SERVICE
  RemoteOptions remote;
#endif
  void add(CLI::App* cmd) {
#ifdef C2G_WITH_SERVICE
    remote.add_for_fallback(cmd);
#endif
  }
};

// A running server when `allow_remote` and one answers (find_server() says on stderr which path works), else
// this process. Throws NoServerError under --remote when no server answers.
inline std::unique_ptr<Backend> choose_backend(SceneOptions& so, const BackendOptions& opt, bool allow_remote,
                                               const std::string& command) {
#ifdef C2G_WITH_SERVICE
  if (allow_remote) {
    so.resolve();  // the upload carries the robot file's text
    if (auto client = find_server(opt.remote, command))
      return std::make_unique<RemoteBackend>(std::move(client), so, opt.remote);
  }
#endif
  return std::make_unique<LocalBackend>(so);
}

}  // namespace c2g::tool
