#include "c2g/render/render_functions.hpp"

extern "C" const c2g::RenderFunctions* c2g_render_functions() {
  static const c2g::RenderFunctions table{C2G_BUILD_ID,           &c2g::write_line_plot, &c2g::write_histogram,
                                          &c2g::write_bar_chart,  &c2g::write_robot_png, &c2g::render_cmap_png,
                                          &c2g::render_scene_png, &c2g::write_timing_png};
  return &table;
}
