#include "render_loader.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "c2g/common/status.hpp"

namespace c2g::tool {

namespace {

constexpr const char* kLibrary = "libc2g_render.so.0";

const RenderFunctions& load() {
  // Beside the tool first (<prefix>/bin/c2g -> <prefix>/lib, as installed and as built), then the loader's own
  // search (LD_LIBRARY_PATH, the tool's run path, the system's folders).
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string beside = ec ? std::string() : (exe.parent_path().parent_path() / "lib" / kLibrary).string();
  void* lib = nullptr;
  std::string tried;
  if (!beside.empty() && std::filesystem::exists(beside)) {
    lib = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) tried = std::string("cannot be loaded: ") + dlerror();  // there but not loadable: say why
  }
  if (!lib && tried.empty()) {
    lib = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      tried = std::string("is not at ") + (beside.empty() ? "<prefix>/lib" : beside) + " nor on the library path (" +
              dlerror() + ")";
  }
  if (!lib) throw InputError(std::string("cannot write PNGs: the render library ") + kLibrary + " " + tried);
  using Entry = const RenderFunctions* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(lib, "c2g_render_functions"));
  const RenderFunctions* table = entry ? entry() : nullptr;
  if (!table || std::strcmp(table->build_id, C2G_BUILD_ID) != 0) {
    throw InputError(std::string("cannot write PNGs: ") + kLibrary +
                     " is from another c2g build than this tool (build " + (table ? table->build_id : "unknown") +
                     ", the tool's " + C2G_BUILD_ID + ")");
  }
  return *table;  // never unloaded: the process keeps it until it exits
}

}  // namespace

const RenderFunctions& render() {
  static const RenderFunctions& table = load();
  return table;
}

}  // namespace c2g::tool
