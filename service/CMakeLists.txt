# The service in layers, each a folder and a static library that links only the layers below it:
#
#   core <- store (SQLite), http (cpp-httplib) <- api (the operations, on the engine) <- jobs,
#        report (the HTML pages) <- app (the routes) <- cli (the indicial binary)
#
# A layer's public include directory is its own folder, so a header of a layer that is not
# linked does not resolve: a dependency that goes up or sideways is a build error.
function(indicial_service_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_library(indicial_${name} STATIC ${sources})
  target_include_directories(indicial_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

add_subdirectory(core)
add_subdirectory(store)
add_subdirectory(http)
add_subdirectory(api)
add_subdirectory(jobs)
add_subdirectory(report)
add_subdirectory(app)
add_subdirectory(cli)
