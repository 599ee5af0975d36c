# athletics_sim: the simulation stage. Simbody types stay inside src/.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(athletics_sim STATIC ${SIM_SOURCES})
target_include_directories(athletics_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(athletics_sim PUBLIC athletics_pipeline PRIVATE ${Simbody_LIBRARIES})
target_include_directories(athletics_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
