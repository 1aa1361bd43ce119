find_package(benchmark REQUIRED)

add_executable(bench_engine bench_engine.cpp)
target_compile_options(bench_engine PRIVATE ${C2G_WARNINGS})
target_compile_definitions(bench_engine PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_engine PRIVATE c2g_engine benchmark::benchmark octomap octomath)
target_include_directories(bench_engine SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

if(TARGET c2g_client AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_service.cpp)
  add_executable(bench_service bench_service.cpp)
  target_compile_options(bench_service PRIVATE ${C2G_WARNINGS})
  target_compile_definitions(bench_service PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_service PRIVATE c2g_client c2g_engine)
endif()
