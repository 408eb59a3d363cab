include(Catch)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
add_executable(indicial_tests test_main.cpp ${TEST_SOURCES})
find_package(EXPAT REQUIRED)  # the XML parser of the picture tests (service/svg_document.h)
target_link_libraries(indicial_tests PRIVATE indicial_cli PkgConfig::HTTPLIB Catch2::Catch2
                      EXPAT::EXPAT)
# The engine's internal headers (kernel, wakes, quadrature), for the tests of those parts.
target_include_directories(indicial_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(indicial_tests PRIVATE
                           INDICIAL_BINARY="$<TARGET_FILE:indicial>"
                           INDICIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(indicial_tests indicial)
catch_discover_tests(indicial_tests)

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
