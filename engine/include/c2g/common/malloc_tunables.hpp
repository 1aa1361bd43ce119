#pragma once
// glibc reads its malloc tunables only when a process starts, so a binary that needs them re-executes itself once
// with them set (docs/design.md section 5 has what each one was measured to save).
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace c2g {

// Re-executes this process with `tunables` ("glibc.malloc.name=value:...") put before any GLIBC_TUNABLES the user
// set (glibc takes the last value of a name, so the user's win). Returns at once in the re-executed process (marked
// by C2G_MALLOC_TUNED, so that a glibc that drops the variable cannot loop) and where the re-exec fails (the process
// then runs as it is).
inline void reexec_with_malloc_tunables(char** argv, const char* tunables) {
  const char* done = std::getenv("C2G_MALLOC_TUNED");
  if (done != nullptr && std::strcmp(done, tunables) == 0) return;
  setenv("C2G_MALLOC_TUNED", tunables, 1);
  const char* user = std::getenv("GLIBC_TUNABLES");
  const std::string all = user == nullptr || *user == '\0' ? std::string(tunables) : std::string(tunables) + ":" + user;
  setenv("GLIBC_TUNABLES", all.c_str(), 1);
  execv("/proc/self/exe", argv);
}

}  // namespace c2g
