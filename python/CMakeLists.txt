# The Python package c2g (import c2g): the pybind11 module c2g._c2g (engine in-process; the service client when
# it is built) and python/c2g/__init__.py, laid out in ${CMAKE_BINARY_DIR}/python/c2g so that
# PYTHONPATH=build/python finds it, and installed under <prefix>/${C2G_PYTHON_INSTALL_DIR}/c2g (Debian's python3
# looks in /usr/local/lib/python3.X/dist-packages).
set(C2G_PYTHON_OUT ${CMAKE_BINARY_DIR}/python/c2g)
set(C2G_PYTHON_SOURCES src/module.cpp src/scene.cpp)
if(TARGET c2g_client)
  list(APPEND C2G_PYTHON_SOURCES src/client.cpp)
endif()
# NO_EXTRAS: no LTO pass over the module (minutes on two cores for a few milliseconds of Python glue).
pybind11_add_module(c2g_python MODULE NO_EXTRAS ${C2G_PYTHON_SOURCES})
# The installed module finds libc2g_client and libc2g_render in <prefix>/lib (three folders up from .../c2g/); the
# built one in build/lib. The render library is not linked: it is opened when a Scene draws (render_loader.hpp), so
# that `import c2g` loads no OpenCV (nor the BLAS, LAPACK and TBB behind it).
set_target_properties(c2g_python PROPERTIES OUTPUT_NAME _c2g LIBRARY_OUTPUT_DIRECTORY ${C2G_PYTHON_OUT}
                                            BUILD_RPATH ${CMAKE_BINARY_DIR}/lib INSTALL_RPATH "$ORIGIN/../../..")
target_compile_options(c2g_python PRIVATE ${C2G_WARNINGS})
target_compile_definitions(c2g_python PRIVATE C2G_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(c2g_python PRIVATE c2g_engine)
add_dependencies(c2g_python c2g_render)
if(TARGET c2g_client)
  target_link_libraries(c2g_python PRIVATE c2g_client)
  target_compile_definitions(c2g_python PRIVATE C2G_PYTHON_WITH_CLIENT)
endif()
add_custom_command(TARGET c2g_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/c2g/__init__.py
                           ${C2G_PYTHON_OUT}/__init__.py)

set(C2G_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the c2g package, relative to the prefix")
install(TARGETS c2g_python LIBRARY DESTINATION ${C2G_PYTHON_INSTALL_DIR}/c2g COMPONENT python)
install(FILES c2g/__init__.py DESTINATION ${C2G_PYTHON_INSTALL_DIR}/c2g COMPONENT python)
# The shipped robots and models, where the installed module looks for them (robot_files.hpp: <prefix>/share/c2g).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/c2g/models COMPONENT python)

if(C2G_BUILD_TESTS)
  # pytest against the package in the build tree: in-process planning, and a real `c2g serve` on loopback.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;C2G_BIN=$<TARGET_FILE:c2g>;C2G_SOURCE_DIR=${PROJECT_SOURCE_DIR};C2G_CACHE_DIR=${CMAKE_BINARY_DIR}/test-table-cache"
                       TIMEOUT 600 LABELS python)
endif()
