#pragma once
// The render library, loaded on the first PNG a command writes (c2g/render/render_functions.hpp says why).
#include "c2g/render/render_functions.hpp"

namespace c2g::tool {

// Throws c2g::InputError naming the library and where it was looked for if it cannot be loaded.
const RenderFunctions& render();

}  // namespace c2g::tool
