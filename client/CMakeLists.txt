# c2g::client: the C++ client library of the planning service. Depends on the protocol library (wire types,
# Fast DDS set-up, content hashes) only, no engine, and is installed with CMake package files:
# find_package(c2g) then link c2g::client.
add_library(c2g_client SHARED src/client.cpp)
add_library(c2g::client ALIAS c2g_client)
target_include_directories(c2g_client PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(c2g_client PUBLIC c2g_protocol Threads::Threads)
target_compile_options(c2g_client PRIVATE ${C2G_WARNINGS})
# INSTALL_RPATH: the installed library finds the protocol library beside it, whatever the program's own run path.
set_target_properties(c2g_client PROPERTIES EXPORT_NAME client VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR} INSTALL_RPATH "$ORIGIN")

include(CMakePackageConfigHelpers)
install(TARGETS c2g_client EXPORT c2gTargets LIBRARY DESTINATION lib COMPONENT c2g_client
        ARCHIVE DESTINATION lib COMPONENT c2g_client RUNTIME DESTINATION bin COMPONENT c2g_client)
install(DIRECTORY include/ DESTINATION include COMPONENT c2g_client)
install(EXPORT c2gTargets NAMESPACE c2g:: DESTINATION lib/cmake/c2g COMPONENT c2g_client)
configure_package_config_file(c2gConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/c2gConfig.cmake
                              INSTALL_DESTINATION lib/cmake/c2g)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/c2gConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/c2gConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/c2gConfigVersion.cmake
        DESTINATION lib/cmake/c2g COMPONENT c2g_client)
