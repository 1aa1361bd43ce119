find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests (temporary directories, random scenes).
add_library(c2g_test_support STATIC support/test_support.cpp support/reference_check.cpp)
target_include_directories(c2g_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(c2g_test_support PUBLIC c2g_engine GTest::gtest PRIVATE fcl)
target_compile_options(c2g_test_support PRIVATE ${C2G_WARNINGS})
target_compile_definitions(c2g_test_support PRIVATE C2G_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(c2g_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${C2G_WARNINGS})
  target_link_libraries(${name} PRIVATE c2g_test_support c2g_engine GTest::gtest_main octomap octomath
                                        opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
  target_include_directories(${name} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             C2G_BIN="$<TARGET_FILE:c2g>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

c2g_test(test_robot engine/test_robot.cpp)
c2g_test(test_workspace engine/test_workspace.cpp)
c2g_test(test_image_codec engine/test_image_codec.cpp)
c2g_test(test_cmap engine/test_cmap.cpp)
c2g_test(test_dijkstra engine/test_dijkstra.cpp)
c2g_test(test_planners engine/test_planners.cpp)
c2g_test(test_checker engine/test_checker.cpp)
c2g_test(test_answers engine/test_answers.cpp)
c2g_test(test_soundness engine/test_soundness.cpp)
c2g_test(test_urdf engine/test_urdf.cpp)
c2g_test(test_arm_family engine/test_arm_family.cpp)
c2g_test(test_timing engine/test_timing.cpp)
c2g_test(test_kernels engine/test_kernels.cpp)
target_include_directories(test_kernels PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/learning)
# The engine's C2G_HAVE_AVX2_KERNELS, where it has the AVX2 build.
target_compile_definitions(test_kernels PRIVATE $<TARGET_PROPERTY:c2g_engine,COMPILE_DEFINITIONS>)
target_include_directories(test_urdf PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/robot)
target_link_libraries(test_urdf PRIVATE yaml-cpp)
c2g_test(test_tool tools/test_tool.cpp)
add_test(NAME runtime_libraries COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/runtime_libraries_test.sh ${CMAKE_BINARY_DIR})
add_dependencies(test_tool c2g)

# The tests that train or compare against the LibTorch network (training/).
if(C2G_BUILD_TRAINING)
  foreach(t test_learning test_goal_head test_eigen_encoder)
    c2g_test(${t} engine/${t}.cpp)
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/training/src)
    target_include_directories(${t} SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
    target_link_libraries(${t} PRIVATE c2g_training ${TORCH_LIBRARIES})
  endforeach()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt AND TARGET c2g_server)
  add_subdirectory(service)
endif()

# Docs and comments cite only files that exist (and docs/design.md, not the old design notes outside the repository).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME doc_references COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py)
endif()
