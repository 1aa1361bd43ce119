# Service tests: unit tests without DDS traffic, and integration tests with c2g-server child processes on
# loopback (per-test random DDS domain unless C2G_DOMAIN_ID is set).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(service_unit_test service_unit_test.cpp)
target_link_libraries(service_unit_test PRIVATE c2g_server c2g_client GTest::gtest_main)
target_compile_options(service_unit_test PRIVATE ${C2G_WARNINGS})
gtest_discover_tests(service_unit_test PROPERTIES LABELS service)

# The planning service called in this process (no DDS): loads, ids, plans, single-flight, shutdown.
add_executable(planning_service_test planning_service_test.cpp)
target_link_libraries(planning_service_test PRIVATE c2g_server c2g_server_process c2g_client GTest::gtest_main)
target_compile_options(planning_service_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(planning_service_test PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>")
gtest_discover_tests(planning_service_test PROPERTIES LABELS service)

# The cache bound covers everything a workspace costs; resident memory stays within it (in this process, no DDS).
add_executable(cache_bound_test cache_bound_test.cpp)
target_link_libraries(cache_bound_test PRIVATE c2g_server c2g_server_process c2g_client GTest::gtest_main)
target_compile_options(cache_bound_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(cache_bound_test PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>")
gtest_discover_tests(cache_bound_test PROPERTIES TIMEOUT 600 LABELS service)

add_executable(service_test service_test.cpp)
target_link_libraries(service_test PRIVATE c2g_client c2g_server_process GTest::gtest_main)
target_compile_options(service_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(service_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                                C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(service_test c2g-server)
# Each test starts its own servers; a generous timeout covers the restart test's lease expiry.
gtest_discover_tests(service_test PROPERTIES TIMEOUT 300 LABELS service DISCOVERY_TIMEOUT 30)

# The path policy of loads that name a server-side file (allow_paths).
add_executable(path_policy_test path_policy_test.cpp)
target_link_libraries(path_policy_test PRIVATE c2g_server GTest::gtest_main)
target_compile_options(path_policy_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(path_policy_test PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(path_policy_test PROPERTIES LABELS service DISCOVERY_TIMEOUT 30)

# Bounded work queues: STATUS_BUSY and the client's retry with backoff.
add_executable(busy_test busy_test.cpp)
target_include_directories(busy_test PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_link_libraries(busy_test PRIVATE c2g_client c2g_server_process GTest::gtest_main)
target_compile_options(busy_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(busy_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                             C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(busy_test c2g-server)
gtest_discover_tests(busy_test PROPERTIES TIMEOUT 300 LABELS service DISCOVERY_TIMEOUT 30)

# Per-client fairness of the work queues and shutdown of queued work, in this process (no DDS).
add_executable(fairness_test fairness_test.cpp)
target_include_directories(fairness_test PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_link_libraries(fairness_test PRIVATE c2g_server c2g_server_process c2g_client GTest::gtest_main)
target_compile_options(fairness_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(fairness_test PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>")
gtest_discover_tests(fairness_test PROPERTIES LABELS service DISCOVERY_TIMEOUT 30)

# Load and faults: 16 clients x 50 requests (C2G_LOAD_REQUESTS for the long form), a server SIGKILLed and restarted
# three times, two servers with one killed; no lost, crossed or wrongly answered reply.
add_executable(load_fault_test load_fault_test.cpp)
target_link_libraries(load_fault_test PRIVATE c2g_client c2g_server_process GTest::gtest_main)
target_compile_options(load_fault_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(load_fault_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                                   C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(load_fault_test c2g-server)
gtest_discover_tests(load_fault_test PROPERTIES TIMEOUT 600 LABELS service DISCOVERY_TIMEOUT 30)

# DDS Security: identities made by scripts/make_security.sh (openssl), a secured server, clients here.
add_executable(security_test security_test.cpp)
target_link_libraries(security_test PRIVATE c2g_client c2g_server_process GTest::gtest_main)
target_compile_options(security_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(security_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                                 C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(security_test c2g-server)
gtest_discover_tests(security_test PROPERTIES TIMEOUT 300 LABELS service DISCOVERY_TIMEOUT 30)

# A client-only build of this tree (-DC2G_BUILD_ENGINE=OFF), installed, and the example project built against it.
add_test(NAME service_client_example_builds
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_check -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
set_tests_properties(service_client_example_builds PROPERTIES TIMEOUT 600 LABELS service)

# The tool's remote path (c2g load, c2g plan/cmap without --local) against a server.
if(TARGET c2g)
  add_executable(service_cli_test service_cli_test.cpp)
  target_link_libraries(service_cli_test PRIVATE c2g_client c2g_server_process GTest::gtest_main
                                               nlohmann_json::nlohmann_json)
  target_compile_options(service_cli_test PRIVATE ${C2G_WARNINGS})
  target_compile_definitions(service_cli_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                                      C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}" C2G_BIN="$<TARGET_FILE:c2g>")
  add_dependencies(service_cli_test c2g-server c2g)
  gtest_discover_tests(service_cli_test PROPERTIES TIMEOUT 300 LABELS service DISCOVERY_TIMEOUT 30)
endif()

# A malformed request sample (fuzz/corpus/request/regress_bad_bool) is dropped; the server keeps serving.
add_executable(malformed_sample_test malformed_sample_test.cpp)
target_link_libraries(malformed_sample_test PRIVATE c2g_client c2g_protocol c2g_server_process GTest::gtest_main)
target_compile_options(malformed_sample_test PRIVATE ${C2G_WARNINGS})
target_compile_definitions(malformed_sample_test PRIVATE C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>"
                                                         C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(malformed_sample_test c2g-server)
gtest_discover_tests(malformed_sample_test PROPERTIES TIMEOUT 120 LABELS service DISCOVERY_TIMEOUT 30)
