# Service tests: unit tests without DDS traffic, and integration tests with c2g-server child processes on
# loopback (per-test random DDS domain unless C2G_DOMAIN_ID is set).
find_package(GTest REQUIRED)
include(GoogleTest)

# One service test program <name>.cpp: its libraries, the source folder and server binary it may start, the service
# label and a per-test timeout (default 300 s).
function(c2g_service_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;INCLUDE" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${T_INCLUDE})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${C2G_WARNINGS})
  target_compile_definitions(${name} PRIVATE C2G_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             C2G_SERVER_BIN="$<TARGET_FILE:c2g-server>")
  add_dependencies(${name} c2g-server)
  gtest_discover_tests(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS service DISCOVERY_TIMEOUT 30)
endfunction()

c2g_service_test(service_unit_test LIBS c2g_server c2g_client INCLUDE ${PROJECT_SOURCE_DIR}/server/src)

# The planning service called in this process (no DDS): loads, ids, plans, single-flight, shutdown.
c2g_service_test(planning_service_test LIBS c2g_server c2g_server_process c2g_client)

# The cache bound covers everything a workspace costs; resident memory stays within it (in this process, no DDS).
c2g_service_test(cache_bound_test LIBS c2g_server c2g_server_process c2g_client TIMEOUT 600)

# Each test starts its own servers; a generous timeout covers the restart test's lease expiry.
c2g_service_test(service_test LIBS c2g_client c2g_server_process)

# The path policy of loads that name a server-side file (allow_paths).
c2g_service_test(path_policy_test LIBS c2g_server)

# Bounded work queues: STATUS_BUSY and the client's retry with backoff.
c2g_service_test(busy_test LIBS c2g_client c2g_server_process INCLUDE ${PROJECT_SOURCE_DIR}/server/src)

# Per-client fairness of the work queues and shutdown of queued work, in this process (no DDS).
c2g_service_test(fairness_test LIBS c2g_server c2g_server_process c2g_client INCLUDE ${PROJECT_SOURCE_DIR}/server/src)

# Load and faults: 16 clients x 50 requests (C2G_LOAD_REQUESTS for the long form), a server SIGKILLed and restarted
# three times, two servers with one killed; no lost, crossed or wrongly answered reply.
c2g_service_test(load_fault_test LIBS c2g_client c2g_server_process TIMEOUT 600)

# DDS Security: identities made by scripts/make_security.sh (openssl), a secured server, clients here.
c2g_service_test(security_test LIBS c2g_client c2g_server_process)

# The one reply path: a client whose reply reader matches late delays no one else and still gets its reply.
c2g_service_test(slow_reader_test LIBS c2g_client c2g_protocol c2g_server_process TIMEOUT 180)

# Across a network: test hosts in network namespaces (scripts/netns.sh), `--listen`/`--peer`, 10% UDP loss both ways.
if(TARGET c2g)
  add_test(NAME service_network_namespaces COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/network_test.sh
                                                   ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(service_network_namespaces PROPERTIES TIMEOUT 900 LABELS service SKIP_RETURN_CODE 77)
endif()

# A peer of protocol version 2, built from that version's frozen IDL (old_protocol/c2g_v2.idl) and the hello type
# alone: none of today's protocol library, so that its types are really the old ones. service_test's
# ServiceVersions tests run it against today's server and client.
set(C2G_OLD_OUT ${CMAKE_CURRENT_BINARY_DIR}/old_protocol/include/c2g)
add_custom_command(
  OUTPUT ${C2G_OLD_OUT}/msg/c2g_v2.cxx ${C2G_OLD_OUT}/msg/c2g_v2PubSubTypes.cxx ${C2G_OLD_OUT}/hello/c2g_hello.cxx
         ${C2G_OLD_OUT}/hello/c2g_helloPubSubTypes.cxx
  COMMAND ${CMAKE_COMMAND} -E make_directory ${C2G_OLD_OUT}/msg ${C2G_OLD_OUT}/hello
  COMMAND ${FASTDDSGEN} -replace -d ${C2G_OLD_OUT}/msg ${CMAKE_CURRENT_SOURCE_DIR}/old_protocol/c2g_v2.idl
  COMMAND ${FASTDDSGEN} -replace -d ${C2G_OLD_OUT}/hello ${PROJECT_SOURCE_DIR}/idl/c2g_hello.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/old_protocol/c2g_v2.idl ${PROJECT_SOURCE_DIR}/idl/c2g_hello.idl
  COMMENT "fastddsgen: protocol 2's frozen IDL for the old peer"
  VERBATIM)
add_executable(c2g_old_peer_v2 old_protocol/old_peer.cpp ${C2G_OLD_OUT}/msg/c2g_v2.cxx
                               ${C2G_OLD_OUT}/msg/c2g_v2PubSubTypes.cxx ${C2G_OLD_OUT}/hello/c2g_hello.cxx
                               ${C2G_OLD_OUT}/hello/c2g_helloPubSubTypes.cxx)
target_include_directories(c2g_old_peer_v2 PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/old_protocol/include)
target_link_libraries(c2g_old_peer_v2 PRIVATE fastrtps fastcdr)
set_source_files_properties(old_protocol/old_peer.cpp PROPERTIES COMPILE_OPTIONS "${C2G_WARNINGS}")
target_compile_definitions(service_test PRIVATE C2G_OLD_PEER_BIN="$<TARGET_FILE:c2g_old_peer_v2>")
add_dependencies(service_test c2g_old_peer_v2)

# A malformed request sample (fuzz/corpus/request/regress_bad_bool) is dropped; the server keeps serving.
c2g_service_test(malformed_sample_test LIBS c2g_client c2g_protocol c2g_server_process TIMEOUT 120)

# A client-only build of this tree (-DC2G_BUILD_ENGINE=OFF), installed, and the example project built against it.
add_test(NAME service_client_example_builds
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_check -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
set_tests_properties(service_client_example_builds PROPERTIES TIMEOUT 600 LABELS service)

# The tool's remote path (c2g load, c2g plan/cmap without --local) against a server.
if(TARGET c2g)
  c2g_service_test(service_cli_test LIBS c2g_client c2g_server_process nlohmann_json::nlohmann_json)
  target_compile_definitions(service_cli_test PRIVATE C2G_BIN="$<TARGET_FILE:c2g>")
  add_dependencies(service_cli_test c2g)
endif()
