// c2g cmap: builds the C-map of a robot in a workspace and writes it as .npy (and optionally PNG).
#include <iostream>

#include "backend.hpp"
#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/cmap/cmap_table_cache.hpp"
#include "c2g/common/npy.hpp"
#include "c2g/common/timer.hpp"
#include "commands.hpp"
#include "render.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

void register_cmap(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("cmap", "build a C-map and write it as a NumPy .npy array (1 = in collision)");
  auto so = std::make_shared<SceneOptions>();
  auto out = std::make_shared<std::string>(), png = std::make_shared<std::string>();
  auto reference = std::make_shared<bool>(false), local = std::make_shared<bool>(false);
  so->add(cmd, false);
  cmd->add_option("--out", *out, "output .npy")->required();
  cmd->add_option("--png", *png, "also render the C-map to this PNG");
  cmd->add_flag("--reference", *reference, "use the exact FCL reference builder instead of the fast table");
  cmd->add_flag("--local", *local, "build in this process");
  // Without --local (or --reference) a running server builds the (centre-state) C-map.
  auto bo = std::make_shared<BackendOptions>();
  bo->add(cmd);
  reg.push_back({cmd, [=] {
                   Timer t;
                   auto backend = choose_backend(*so, *bo, !*local && !*reference, "cmap");
                   const bool done = backend->remote();
                   if (!done) backend->scene();  // time the C-map, not the workspace decoding
                   t.reset();                    // nor discovery
                   const CMap m = *reference ? build_cmap_reference(backend->scene().scene->robot(),
                                                                    backend->scene().scene->checker())
                                             : backend->cmap();
                   const double ms = t.ms();
                   write_npy_u8(*out, m.cells, m.n);
                   if (!png->empty()) render().cmap(*png, m, load_robot(so->robot)->kind());
                   // Where the fast builder's per-robot table came from (a one-shot process reads it from disk).
                   const TableCacheStats cache = table_cache_stats();
                   const std::string how = *reference          ? "reference"
                                           : done              ? "server"
                                           : cache.disk_hits   ? "fast, table from the disk cache " + table_cache_dir()
                                           : cache.disk_writes ? "fast, table built and saved to " + table_cache_dir()
                                                               : "fast";
                   std::cerr << "C-map " << m.total() << " cells, " << 100.0 * m.free_fraction() << "% free, built in "
                             << ms << " ms (" << how << ")\n";
                   return 0;
                 }});
}

}  // namespace c2g::tool
