# The operations: request readers, the published schema, the engine calls and the documents
# they answer with.
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp REQUIRED)
indicial_service_layer(api)
target_include_directories(indicial_api SYSTEM PRIVATE ${VALIJSON_INCLUDE_DIR})
find_package(ZLIB REQUIRED)  # crc32 of the .npz entries
target_link_libraries(indicial_api PUBLIC indicial_store indicial_core indicial_engine
                      PRIVATE ZLIB::ZLIB)

# The published OpenAPI document, compiled in as raw string literals of at most 16000 bytes.
set(openapi_file ${PROJECT_SOURCE_DIR}/schemas/openapi.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${openapi_file})
file(READ ${openapi_file} openapi_text)
string(LENGTH "${openapi_text}" openapi_length)
set(INDICIAL_OPENAPI_PIECES "")
set(offset 0)
while(offset LESS openapi_length)
  string(SUBSTRING "${openapi_text}" ${offset} 16000 piece)
  string(APPEND INDICIAL_OPENAPI_PIECES "      R\"openapi_json(${piece})openapi_json\",\n")
  math(EXPR offset "${offset} + 16000")
endwhile()
configure_file(published_openapi.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/published_openapi.cpp @ONLY)
target_sources(indicial_api PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/published_openapi.cpp)
