# JSON <-> engine mapping, storage, jobs, HTTP, and the indicial binary.
file(GLOB SERVICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SERVICE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(indicial_service STATIC ${SERVICE_SOURCES})
target_include_directories(indicial_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(indicial_service PUBLIC indicial_engine nlohmann_json::nlohmann_json
                      SQLite::SQLite3 OpenSSL::Crypto PkgConfig::HTTPLIB Threads::Threads)
target_compile_definitions(indicial_service PUBLIC
                           INDICIAL_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/schemas")

add_executable(indicial main.cpp)
target_link_libraries(indicial PRIVATE indicial_service)
