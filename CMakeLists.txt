cmake_minimum_required(VERSION 3.25)
project(indicial VERSION 0.1.0 LANGUAGES CXX)

option(INDICIAL_WERROR "Treat compiler warnings as errors (on in the project's build scripts and CI)" OFF)
option(INDICIAL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(INDICIAL_BUILD_BENCHMARKS "Build the benchmark programs" ON)
set(INDICIAL_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined | thread")
option(INDICIAL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (tools/tidy.sh)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(INDICIAL_WERROR)
  add_compile_options(-Werror)
endif()
if(INDICIAL_SANITIZE)
  add_compile_options(-fsanitize=${INDICIAL_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${INDICIAL_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto SSL)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_subdirectory(engine)
add_subdirectory(service)

# `cmake --install build [--prefix DIR]`: the binary, which carries its OpenAPI document, and the
# document itself for clients and code generators.
include(GNUInstallDirs)
install(TARGETS indicial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES schemas/openapi.json DESTINATION ${CMAKE_INSTALL_DATADIR}/indicial/schemas)

if(INDICIAL_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(INDICIAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
