include(Catch)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
add_executable(indicial_tests test_main.cpp ${TEST_SOURCES})
target_link_libraries(indicial_tests PRIVATE indicial_service Catch2::Catch2)
target_compile_definitions(indicial_tests PRIVATE
                           INDICIAL_BINARY="$<TARGET_FILE:indicial>"
                           INDICIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(indicial_tests indicial)
catch_discover_tests(indicial_tests)

if(INDICIAL_BUILD_BENCHMARKS)
  add_executable(indicial_bench benchmarks/bench_main.cpp)
  target_link_libraries(indicial_bench PRIVATE indicial_service)
endif()
