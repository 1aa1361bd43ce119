# c2g_training: the LibTorch network and its training loop (c2g-train, tools/c2g-train/). The only library that
# links LibTorch; the engine, the server, the CLI and the Python module do not (tests/tools/runtime_libraries_test.sh).
add_library(c2g_training src/hof_torch.cpp src/hof_trainer.cpp)
target_include_directories(c2g_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(c2g_training PRIVATE ${C2G_WARNINGS})
target_link_libraries(c2g_training PUBLIC c2g_engine PRIVATE c2g_render ${TORCH_LIBRARIES} Threads::Threads)
target_include_directories(c2g_training SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
