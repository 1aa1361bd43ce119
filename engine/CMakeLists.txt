# c2g_engine: the planning pipeline without DDS (robots, workspaces, C-maps, cost-to-go, planners, learning,
# rendering). The LibTorch code is confined to two translation units (each costs ~20 s to compile).
file(GLOB_RECURSE C2G_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(c2g_engine ${C2G_ENGINE_SOURCES})
target_include_directories(c2g_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
target_compile_options(c2g_engine PRIVATE ${C2G_WARNINGS})
target_link_libraries(c2g_engine
  PUBLIC Eigen3::Eigen
  PRIVATE fcl octomap octomath urdfdom_model assimp ${OMPL_LIBRARIES} yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs
          ${TORCH_LIBRARIES} spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(c2g_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS}
                                                     ${TORCH_INCLUDE_DIRS})
