include(Catch)
find_package(EXPAT REQUIRED)  # the XML parser of the picture tests (service/svg_document.h)

# indicial_test_program(name source...): a Catch2 program of test sources, with the engine's
# internal headers (kernel, wakes, quadrature) for the tests of those parts and the path of the
# indicial binary for the tests that run it.
function(indicial_test_program name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE indicial_cli PkgConfig::HTTPLIB Catch2::Catch2
                        EXPAT::EXPAT)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  target_compile_definitions(${name} PRIVATE INDICIAL_BINARY="$<TARGET_FILE:indicial>"
                             INDICIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} indicial)
endfunction()

file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
file(GLOB SERVICE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
indicial_test_program(indicial_tests ${ENGINE_TEST_SOURCES} ${SERVICE_TEST_SOURCES})
catch_discover_tests(indicial_tests)

# The service's tests alone, for tools/sanitize.sh: the code with threads (store, HTTP, jobs,
# the application) under ThreadSanitizer without compiling the engine's tests. Not built by
# default: indicial_tests has the same sources.
indicial_test_program(indicial_service_tests ${SERVICE_TEST_SOURCES})
set_target_properties(indicial_service_tests PROPERTIES EXCLUDE_FROM_ALL ON)

# Each benchmarks/bench_NAME.cpp is a program that prints its figures (not a test).
if(INDICIAL_BUILD_BENCHMARKS)
  file(GLOB BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
  foreach(source ${BENCHMARK_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE indicial_cli PkgConfig::HTTPLIB)
    target_compile_definitions(${name} PRIVATE INDICIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# Regenerates the tables of docs/validation.md.
add_executable(validation_tables tools/validation_tables.cpp)
target_link_libraries(validation_tables PRIVATE indicial_engine)

# Regenerates docs/figures/*.svg and the tables of docs/results.md.
add_executable(docs_figures tools/docs_figures.cpp)
target_link_libraries(docs_figures PRIVATE indicial_api)
target_compile_definitions(docs_figures PRIVATE INDICIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The load test's HTTP driver (tools/load.sh).
add_subdirectory(load)
