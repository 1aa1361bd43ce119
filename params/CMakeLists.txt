# c2g_params: the field lists that the engine, the protocol, the CLI and Python share (header-only, standard library
# only). Each parameter a request can carry is written once here, with its default, unit and help; the wire copy,
# the content hash, the CLI flags, the Python keywords and the docs tables are made from these lists.
add_library(c2g_params INTERFACE)
add_library(c2g::params ALIAS c2g_params)
target_include_directories(c2g_params INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
set_target_properties(c2g_params PROPERTIES EXPORT_NAME params)
install(TARGETS c2g_params EXPORT c2gTargets COMPONENT c2g_client)
install(DIRECTORY include/ DESTINATION include COMPONENT c2g_client)
