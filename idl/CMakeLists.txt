# Wire types: fastddsgen runs at build time (-replace: otherwise it silently keeps stale files; no -typeobject:
# other vendors reject Fast DDS's type information).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(C2G_IDL ${CMAKE_CURRENT_SOURCE_DIR}/c2g.idl)
set(C2G_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/include/c2g/msg)
set(C2G_IDL_GENERATED ${C2G_IDL_OUT}/c2g.cxx ${C2G_IDL_OUT}/c2g.h ${C2G_IDL_OUT}/c2gPubSubTypes.cxx
                      ${C2G_IDL_OUT}/c2gPubSubTypes.h)
add_custom_command(
  OUTPUT ${C2G_IDL_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${C2G_IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${C2G_IDL_OUT} ${C2G_IDL}
  DEPENDS ${C2G_IDL}
  COMMENT "fastddsgen c2g.idl"
  VERBATIM)

add_library(c2g_idl SHARED ${C2G_IDL_OUT}/c2g.cxx ${C2G_IDL_OUT}/c2gPubSubTypes.cxx)
add_library(c2g::idl ALIAS c2g_idl)
target_include_directories(c2g_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                          $<INSTALL_INTERFACE:include>)
target_link_libraries(c2g_idl PUBLIC fastcdr fastrtps)
set_target_properties(c2g_idl PROPERTIES EXPORT_NAME idl VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS c2g_idl EXPORT c2gTargets LIBRARY DESTINATION lib COMPONENT c2g_client
        ARCHIVE DESTINATION lib COMPONENT c2g_client RUNTIME DESTINATION bin COMPONENT c2g_client)
install(FILES ${C2G_IDL_OUT}/c2g.h ${C2G_IDL_OUT}/c2gPubSubTypes.h DESTINATION include/c2g/msg COMPONENT c2g_client)
install(FILES ${C2G_IDL} DESTINATION share/c2g/idl COMPONENT c2g_client)
