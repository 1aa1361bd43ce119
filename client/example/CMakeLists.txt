# A standalone project that uses the installed c2g client: cmake -S . -B build -DCMAKE_PREFIX_PATH=<c2g prefix>
cmake_minimum_required(VERSION 3.22)
project(c2g_client_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(c2g 0.1 REQUIRED)
add_executable(plan_remote plan_remote.cpp)
target_link_libraries(plan_remote PRIVATE c2g::client)
