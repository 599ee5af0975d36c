# athletics_sim: the simulation stage. Simbody types stay inside src/.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(athletics_sim STATIC ${SIM_SOURCES})
target_include_directories(athletics_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(athletics_sim PUBLIC athletics_pipeline PRIVATE ${Simbody_LIBRARIES})
target_include_directories(athletics_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
# The stage's CPodes driver sets State variables through SimTKcommon's header-inline code
# (State::updTime()). Its out-of-line copies stay hidden in this library: exported from the
# executable, the dynamic linker would bind libSimTKcommon's own calls to them, and those copies
# do not match the layout of Debian's Simbody build (a crash in realizeTopology, session 21).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/integrator/stage_integrator.cpp
                            PROPERTIES COMPILE_OPTIONS "-fvisibility-inlines-hidden")
