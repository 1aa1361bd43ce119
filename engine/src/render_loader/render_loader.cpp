#include "c2g/render/render_loader.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "c2g/common/status.hpp"

namespace c2g {

namespace {

constexpr const char* kLibrary = "libc2g_render.so.0";

const RenderFunctions& load(bool beside_executable) {
  std::error_code ec;
  std::string beside;
  if (beside_executable) {
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) beside = (exe.parent_path().parent_path() / "lib" / kLibrary).string();
  }
  void* lib = nullptr;
  std::string tried;
  if (!beside.empty() && std::filesystem::exists(beside, ec)) {
    lib = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) tried = std::string("cannot be loaded: ") + dlerror();  // there but not loadable: say why
  }
  if (!lib && tried.empty()) {
    // dlopen searches the run path of the object that calls it: this code's (the tool, or the Python module).
    lib = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      tried = (beside.empty() ? std::string("is not") : "is not at " + beside + " nor") + " on the library path (" +
              dlerror() + ")";
  }
  if (!lib) throw InputError(std::string("cannot write PNGs: the render library ") + kLibrary + " " + tried);
  using Entry = const RenderFunctions* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(lib, "c2g_render_functions"));
  const RenderFunctions* table = entry ? entry() : nullptr;
  if (!table || std::strcmp(table->build_id, C2G_BUILD_ID) != 0) {
    throw InputError(std::string("cannot write PNGs: ") + kLibrary +
                     " is from another c2g build than its caller (build " + (table ? table->build_id : "unknown") +
                     ", the caller's " + C2G_BUILD_ID + ")");
  }
  return *table;  // never unloaded: the process keeps it until it exits
}

}  // namespace

const RenderFunctions& render_library(bool beside_executable) {
  static const RenderFunctions& table = load(beside_executable);
  return table;
}

}  // namespace c2g
