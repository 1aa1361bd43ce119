# c2g_protocol: what the client and the server share, with no engine in it: the wire types (fastddsgen runs on
# idl/c2g.idl at build time), the protocol's plain types and their conversions both ways, the content-hash recipe
# of workspace ids and routing keys (SHA-256 from OpenSSL's libcrypto, which Fast DDS's security plugins use
# already), the participant factory, QoS and topic names (dds.hpp), and DDS Security (security.hpp).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# The C++ types of the IDL file idl/<stem>.idl into include/c2g/<subdir>/ of the build tree. -replace: otherwise
# fastddsgen silently keeps stale files; no -typeobject: other vendors reject Fast DDS's type information.
function(c2g_idl stem subdir)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/include/c2g/${subdir})
  set(idl ${PROJECT_SOURCE_DIR}/idl/${stem}.idl)
  add_custom_command(
    OUTPUT ${out}/${stem}.cxx ${out}/${stem}.h ${out}/${stem}PubSubTypes.cxx ${out}/${stem}PubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${FASTDDSGEN} -replace -d ${out} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${stem}.idl"
    VERBATIM)
endfunction()
set(C2G_IDL ${PROJECT_SOURCE_DIR}/idl/c2g.idl)
set(C2G_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/include/c2g/msg)
c2g_idl(c2g msg)
# The version-free hello topic's type (never changes).
set(C2G_HELLO_IDL ${PROJECT_SOURCE_DIR}/idl/c2g_hello.idl)
set(C2G_HELLO_OUT ${CMAKE_CURRENT_BINARY_DIR}/include/c2g/hello)
c2g_idl(c2g_hello hello)

add_library(c2g_protocol SHARED ${C2G_IDL_OUT}/c2g.cxx ${C2G_IDL_OUT}/c2gPubSubTypes.cxx ${C2G_HELLO_OUT}/c2g_hello.cxx
                                ${C2G_HELLO_OUT}/c2g_helloPubSubTypes.cxx src/wire.cpp
                                src/content_hash.cpp src/dds.cpp src/security.cpp)
add_library(c2g::protocol ALIAS c2g_protocol)
target_include_directories(c2g_protocol PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                               $<INSTALL_INTERFACE:include>)
target_link_libraries(c2g_protocol PUBLIC c2g_params fastcdr fastrtps PRIVATE OpenSSL::Crypto)
set_source_files_properties(src/wire.cpp src/content_hash.cpp src/dds.cpp src/security.cpp
                            PROPERTIES COMPILE_OPTIONS "${C2G_WARNINGS}")
set_target_properties(c2g_protocol PROPERTIES EXPORT_NAME protocol VERSION ${PROJECT_VERSION}
                                              SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS c2g_protocol EXPORT c2gTargets LIBRARY DESTINATION lib COMPONENT c2g_client
        ARCHIVE DESTINATION lib COMPONENT c2g_client RUNTIME DESTINATION bin COMPONENT c2g_client)
install(DIRECTORY include/ DESTINATION include COMPONENT c2g_client)
install(FILES ${C2G_IDL_OUT}/c2g.h ${C2G_IDL_OUT}/c2gPubSubTypes.h DESTINATION include/c2g/msg COMPONENT c2g_client)
install(FILES ${C2G_HELLO_OUT}/c2g_hello.h ${C2G_HELLO_OUT}/c2g_helloPubSubTypes.h DESTINATION include/c2g/hello
        COMPONENT c2g_client)
install(FILES ${C2G_IDL} ${C2G_HELLO_IDL} DESTINATION share/c2g/idl COMPONENT c2g_client)
