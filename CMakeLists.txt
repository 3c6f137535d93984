cmake_minimum_required(VERSION 3.16)
project(parallax CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PARALLAX_WERROR "Treat warnings as errors" OFF)
option(PARALLAX_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(PARALLAX_WERROR)
  add_compile_options(-Werror)
endif()
if(PARALLAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options system)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# One library holds every stage; each folder under src/ is one stage (see docs/architecture.md).
file(GLOB PARALLAX_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/geom/*.cpp
  ${CMAKE_SOURCE_DIR}/src/rcss/*.cpp
  ${CMAKE_SOURCE_DIR}/src/physics/*.cpp
  ${CMAKE_SOURCE_DIR}/src/world/*.cpp
  ${CMAKE_SOURCE_DIR}/src/skills/*.cpp
  ${CMAKE_SOURCE_DIR}/src/tactics/*.cpp
  ${CMAKE_SOURCE_DIR}/src/play/*.cpp
  ${CMAKE_SOURCE_DIR}/src/comm/*.cpp
  ${CMAKE_SOURCE_DIR}/src/coach/*.cpp
  ${CMAKE_SOURCE_DIR}/src/agent/*.cpp
  ${CMAKE_SOURCE_DIR}/src/net/*.cpp
  ${CMAKE_SOURCE_DIR}/src/replay/*.cpp
  ${CMAKE_SOURCE_DIR}/src/analysis/*.cpp)
add_library(parallax STATIC ${PARALLAX_SOURCES})
target_include_directories(parallax PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(parallax PUBLIC Eigen3::Eigen Boost::boost Boost::program_options
  Boost::system Threads::Threads ZLIB::ZLIB nlohmann_json::nlohmann_json)

add_executable(parallax_player src/app/player_main.cpp)
target_link_libraries(parallax_player PRIVATE parallax)
add_executable(parallax_coach src/app/coach_main.cpp)
target_link_libraries(parallax_coach PRIVATE parallax)
file(GLOB PARALLAX_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/tool_*.cpp)
foreach(tool_src ${PARALLAX_TOOLS})
  get_filename_component(tool_name ${tool_src} NAME_WE)
  string(REPLACE "tool_" "parallax_" tool_name ${tool_name})
  add_executable(${tool_name} ${tool_src})
  target_link_libraries(${tool_name} PRIVATE parallax)
endforeach()

option(PARALLAX_TESTS "Build the tests" ON)
if(PARALLAX_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE PARALLAX_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(parallax_tests ${PARALLAX_TEST_SOURCES})
  target_include_directories(parallax_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(parallax_tests PRIVATE parallax GTest::gtest GTest::gtest_main)
  target_compile_definitions(parallax_tests PRIVATE
    PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PARALLAX_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(parallax_tests parallax_player parallax_coach)
  include(GoogleTest)
  gtest_discover_tests(parallax_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

option(PARALLAX_BENCH "Build the benchmarks" ON)
find_package(benchmark QUIET)
if(PARALLAX_BENCH AND benchmark_FOUND)
  file(GLOB PARALLAX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*_bench.cpp)
  if(PARALLAX_BENCH_SOURCES)
    add_executable(parallax_bench ${PARALLAX_BENCH_SOURCES})
    target_link_libraries(parallax_bench PRIVATE parallax benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(parallax_bench PRIVATE PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# libFuzzer target for the message parser (clang only): configure a separate build directory with
# -DCMAKE_CXX_COMPILER=clang++ -DPARALLAX_FUZZ=ON and build parallax_parser_fuzz (scripts/fuzz.sh).
option(PARALLAX_FUZZ "Build the libFuzzer target for the message parser (needs clang)" OFF)
if(PARALLAX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PARALLAX_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  file(GLOB PARALLAX_FUZZ_RCSS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/rcss/*.cpp)
  add_executable(parallax_parser_fuzz ${CMAKE_SOURCE_DIR}/fuzz/parser_fuzz.cpp ${PARALLAX_FUZZ_RCSS_SOURCES})
  target_include_directories(parallax_parser_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(parallax_parser_fuzz PRIVATE Eigen3::Eigen)
  target_compile_options(parallax_parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(parallax_parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
