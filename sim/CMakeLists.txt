# athletics_sim: the simulation stage. Simbody types stay inside src/.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(athletics_sim STATIC ${SIM_SOURCES})
target_include_directories(athletics_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(athletics_sim PUBLIC athletics_pipeline PRIVATE ${Simbody_LIBRARIES})
target_include_directories(athletics_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
# The stage's CPodes driver calls SimTKcommon's header-inline State code (State::updTime() and
# what it calls). Without this flag the out-of-line copies the compiler emits for it are exported
# from the executable, the dynamic linker binds libSimTKcommon's own calls to them, and the
# stage crashed in realizeTopology before integrating at all (session 21): Debian's library and
# the headers do not agree on that code. (State::updY() and updU() crash even when they stay
# hidden, so the driver sets q and u through MobilizedBody instead: stage_integrator.hpp.)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/integrator/stage_integrator.cpp
                            PROPERTIES COMPILE_OPTIONS "-fvisibility-inlines-hidden")
