# c2g_engine: the planning pipeline without DDS (robots, workspaces, C-maps, cost-to-go, planners, learning,
# rendering). No LibTorch: the trained network runs in Eigen here; training is training/ (c2g_training).
file(GLOB_RECURSE C2G_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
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
  PRIVATE fcl octomap octomath urdfdom_model tinyxml assimp ${OMPL_LIBRARIES} yaml-cpp opencv_core opencv_imgproc PNG::PNG JPEG::JPEG
          spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(c2g_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
