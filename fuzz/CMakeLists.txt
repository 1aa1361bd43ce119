# libFuzzer harnesses of every decoder that takes outside bytes (-DC2G_FUZZ=ON, clang only; scripts/fuzz.sh builds
# them into build-fuzz/ and runs them). The project's code is built with -fsanitize=fuzzer-no-link,address,undefined
# (top-level CMakeLists.txt); the harnesses link libFuzzer's main. Seed corpora: corpus/<harness>/.
set(C2G_FUZZ_HARNESSES image depth octomap robot_yaml model safetensors request)
foreach(h ${C2G_FUZZ_HARNESSES})
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_compile_options(fuzz_${h} PRIVATE ${C2G_WARNINGS})
  target_compile_definitions(fuzz_${h} PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${h} PRIVATE c2g_engine)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_request PRIVATE c2g_server)
target_include_directories(fuzz_request PRIVATE ${PROJECT_SOURCE_DIR}/server/src)  # request_mapping.hpp

# Writes corpus/request (CDR-encoded requests); run by hand after an IDL change.
add_executable(fuzz_request_seeds fuzz_request_seeds.cpp)
target_compile_options(fuzz_request_seeds PRIVATE ${C2G_WARNINGS})
target_compile_definitions(fuzz_request_seeds PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_request_seeds PRIVATE c2g_engine c2g_protocol)

add_custom_target(fuzz_all)
foreach(h ${C2G_FUZZ_HARNESSES})
  add_dependencies(fuzz_all fuzz_${h})
endforeach()
add_dependencies(fuzz_all fuzz_request_seeds)
