find_package(benchmark REQUIRED)

add_executable(bench_engine bench_engine.cpp)
target_compile_options(bench_engine PRIVATE ${C2G_WARNINGS})
target_compile_definitions(bench_engine PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_engine PRIVATE c2g_engine benchmark::benchmark octomap octomath)
target_include_directories(bench_engine SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# The DDS service benchmark is `c2g bench-service` (tools/c2g/cmd_bench_service.cpp).
