# c2g-train: the trainer, in its own binary because it alone loads LibTorch; `c2g train ...` runs it.
find_package(CLI11 REQUIRED)
add_executable(c2g-train main.cpp)
target_compile_options(c2g-train PRIVATE ${C2G_WARNINGS})
target_link_libraries(c2g-train PRIVATE c2g_training c2g_engine CLI11::CLI11)
