#pragma once
// The render library, opened on the first PNG a caller writes (render_functions.hpp says why). The c2g tool and the
// Python module both reach drawing through this; neither links OpenCV.
#include "c2g/render/render_functions.hpp"

namespace c2g {

// Loads libc2g_render once per process and returns its table. With `beside_executable` it looks in <prefix>/lib of the
// running executable first (<prefix>/bin/c2g, as installed and as built: an installed tool takes its own library over
// LD_LIBRARY_PATH); then, and for the Python module only, where the dynamic loader looks for the object that holds this
// code (LD_LIBRARY_PATH, that object's run path, the system's folders). Later calls return the first call's table.
// Throws InputError naming the library and where it was looked for when it cannot be loaded, or when it is from
// another build (build_id).
const RenderFunctions& render_library(bool beside_executable);

}  // namespace c2g
