# c2g_engine: the planning pipeline without DDS (robots, workspaces, C-maps, cost-to-go, planners, learning).
# No LibTorch: the trained network runs in Eigen here; training is training/ (c2g_training). No OpenCV: drawing is
# c2g_render, below.
file(GLOB_RECURSE C2G_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER C2G_ENGINE_SOURCES EXCLUDE REGEX "/src/render/")
# The encoder's kernels have a second build for AVX2 + FMA, chosen at run time by the CPU (kernels.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(src/learning/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set(C2G_AVX2_KERNELS ON)
else()
  list(FILTER C2G_ENGINE_SOURCES EXCLUDE REGEX "kernels_avx2\\.cpp$")
endif()
add_library(c2g_engine ${C2G_ENGINE_SOURCES})
target_include_directories(c2g_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
target_compile_options(c2g_engine PRIVATE ${C2G_WARNINGS})
if(C2G_AVX2_KERNELS)
  target_compile_definitions(c2g_engine PRIVATE C2G_HAVE_AVX2_KERNELS)
endif()
target_link_libraries(c2g_engine
  PUBLIC Eigen3::Eigen c2g_params
  PRIVATE fcl octomap octomath urdfdom_model tinyxml assimp ${OMPL_LIBRARIES} yaml-cpp PNG::PNG JPEG::JPEG
          spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(c2g_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
# The render library's loader (render_loader.hpp) refuses a library of another build folder.
set_source_files_properties(src/render_loader/render_loader.cpp PROPERTIES COMPILE_DEFINITIONS C2G_BUILD_ID="${C2G_BUILD_ID}")
target_link_libraries(c2g_engine PRIVATE ${CMAKE_DL_LIBS})

# c2g_render: PNGs of C-maps, scenes, robots, timings and plots, drawn with OpenCV's imgproc. A shared library that
# the c2g tool loads only when it draws (render_functions.hpp). It carries the engine code it calls, hidden
# (--exclude-libs), so that it exports the render functions alone and binds to nothing of its host.
file(GLOB C2G_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp)
add_library(c2g_render SHARED ${C2G_RENDER_SOURCES})
set_target_properties(c2g_render PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                            INSTALL_RPATH "$ORIGIN")
target_compile_options(c2g_render PRIVATE ${C2G_WARNINGS})
target_compile_definitions(c2g_render PRIVATE C2G_BUILD_ID="${C2G_BUILD_ID}")
target_link_libraries(c2g_render PUBLIC c2g_engine PRIVATE opencv_core opencv_imgproc "-Wl,--exclude-libs,ALL")
target_include_directories(c2g_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS c2g_render LIBRARY DESTINATION lib COMPONENT python)
