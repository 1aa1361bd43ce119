#pragma once
// The tool draws through the render library beside it (<prefix>/lib), opened on the first PNG (render_loader.hpp).
#include "c2g/render/render_loader.hpp"

namespace c2g::tool {

inline const RenderFunctions& render() { return render_library(/*beside_executable=*/true); }

}  // namespace c2g::tool
