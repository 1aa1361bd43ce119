# The client-only configuration: configures this source tree with -DC2G_BUILD_ENGINE=OFF (checks that it looked
# for none of the engine's dependencies), builds and installs its c2g_client component into a scratch prefix, then
# configures and builds client/example against it with find_package(c2g): another project can use the client
# with only Fast DDS and OpenSSL installed.
file(REMOVE_RECURSE ${WORK_DIR})
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
endfunction()

run("client-only configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/client -G Ninja -DC2G_BUILD_ENGINE=OFF
    -DCMAKE_BUILD_TYPE=Release)
file(READ ${WORK_DIR}/client/CMakeCache.txt cache)
foreach(dep Torch fcl octomap OpenCV ompl Eigen3 yaml-cpp spdlog nlohmann_json GTest)
  if(cache MATCHES "\n${dep}_DIR:")
    message(FATAL_ERROR "the client-only configuration looked for ${dep}")
  endif()
endforeach()
run("client-only build" ${CMAKE_COMMAND} --build ${WORK_DIR}/client -j 2)
run("install" ${CMAKE_COMMAND} --install ${WORK_DIR}/client --prefix ${WORK_DIR}/prefix --component c2g_client)
run("configure of the example" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/client/example -B ${WORK_DIR}/example -G Ninja
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run("build of the example" ${CMAKE_COMMAND} --build ${WORK_DIR}/example)
if(NOT EXISTS ${WORK_DIR}/example/plan_remote)
  message(FATAL_ERROR "no plan_remote binary")
endif()
# Every library the installed program needs resolves from the prefix alone (the client library finds the protocol
# library beside it: a program that calls nothing of the protocol directly does not link it itself).
execute_process(COMMAND ldd ${WORK_DIR}/example/plan_remote OUTPUT_VARIABLE libs ERROR_VARIABLE libs)
if(libs MATCHES "not found")
  message(FATAL_ERROR "plan_remote's libraries do not all resolve from the install prefix:\n${libs}")
endif()
