# athletics_pipeline: what every stage shares (shot loading, errors, hashing, meshes, caches,
# progress). No Simbody or Embree types in its headers.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(athletics_pipeline STATIC ${PIPELINE_SOURCES})
target_include_directories(athletics_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(athletics_pipeline PUBLIC yaml-cpp
                      PRIVATE assimp::assimp ${HDF5_C_LIBRARIES} PNG::PNG)
target_compile_definitions(athletics_pipeline PRIVATE ${HDF5_DEFINITIONS})

# The command-line front end: build/bin/athletics.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(athletics ${CLI_SOURCES})
target_link_libraries(athletics PRIVATE athletics_pipeline athletics_sim athletics_render)
