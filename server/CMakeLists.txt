# c2g_server: the planning service on top of the engine (planning_service: DDS-free request handling, workspace
# registry and cache) and its DDS adapter: server.cpp (entities, dispatch, life cycle), request_mapping.cpp (requests
# <-> the service, plain functions), reply_cache.hpp (re-sent requests), reply_router.cpp (the one reply path, which
# owns the reply writers), status_publisher.cpp (status and hello topics); engine_protocol.cpp (engine <-> protocol
# types) is a library of its own.
find_package(CLI11 REQUIRED)

# Engine types <-> the protocol's plain types, in one place: the server's and the tool's remote backend's (the tool
# links it without the server for --remote, and the server library only for `c2g serve`).
add_library(c2g_engine_protocol STATIC src/engine_protocol.cpp)
target_include_directories(c2g_engine_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(c2g_engine_protocol PUBLIC c2g_engine c2g_protocol)
target_compile_options(c2g_engine_protocol PRIVATE ${C2G_WARNINGS})

add_library(c2g_server STATIC src/server.cpp src/reply_router.cpp src/request_mapping.cpp src/status_publisher.cpp
                              src/run_server.cpp src/config.cpp src/workspace_cache.cpp src/planning_service.cpp
                              src/path_policy.cpp)
target_include_directories(c2g_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(c2g_server PUBLIC c2g_engine_protocol c2g_engine c2g_protocol CLI11::CLI11 yaml-cpp spdlog::spdlog)
target_compile_definitions(c2g_server PRIVATE C2G_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(c2g_server PRIVATE ${C2G_WARNINGS})

# Servers as child processes and a free DDS domain: shared by the service tests and `c2g bench-service`.
add_library(c2g_server_process STATIC src/server_process.cpp)
target_include_directories(c2g_server_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(c2g_server_process PRIVATE ${C2G_WARNINGS})

add_executable(c2g-server src/main.cpp)
target_link_libraries(c2g-server PRIVATE c2g_server)
target_compile_options(c2g-server PRIVATE ${C2G_WARNINGS})
install(TARGETS c2g-server RUNTIME DESTINATION bin)

add_executable(c2g-discovery src/discovery_main.cpp)
target_link_libraries(c2g-discovery PRIVATE fastrtps CLI11::CLI11)
target_compile_options(c2g-discovery PRIVATE ${C2G_WARNINGS})
install(TARGETS c2g-discovery RUNTIME DESTINATION bin)
