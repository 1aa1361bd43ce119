#pragma once
// The render library's functions as one table. libc2g_render (OpenCV behind it) is the part of the engine that draws.
// The c2g tool and the Python module load it with dlopen when they first write a PNG (render_loader.hpp), so that a
// call that draws nothing does not pay for OpenCV's libraries and theirs (BLAS, LAPACK, TBB, X11): about 12 ms of the
// tool's 55 ms start-up on our 2-core machine, and OpenBLAS in every `import c2g` where Debian's libblas.so.3 points
// at it. The trainer, which links LibTorch anyway, links the library as usual.
#include "c2g/render/plot.hpp"
#include "c2g/render/robot_render.hpp"
#include "c2g/render/scene_render.hpp"
#include "c2g/render/timing_render.hpp"

namespace c2g {

struct RenderFunctions {
  // C2G_BUILD_ID of the build that made the library (random at configure time, the same for the tool and the library
  // of one build folder): the library runs its own copy of the engine on the caller's objects, so a library of
  // another build is refused, not called.
  const char* build_id;
  decltype(&write_line_plot) line_plot;
  decltype(&write_histogram) histogram;
  decltype(&write_bar_chart) bar_chart;
  decltype(&write_robot_png) robot;
  decltype(&render_cmap_png) cmap;
  decltype(&render_scene_png) scene;
  decltype(&write_timing_png) timing;
};

}  // namespace c2g

// The one symbol a loader looks up (C linkage: an unmangled name).
extern "C" const c2g::RenderFunctions* c2g_render_functions();
