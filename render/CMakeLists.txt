# athletics_render: the render stage (docs/render.md). One narrow public header,
# include/athletics/render.hpp; Embree, OpenEXR and assimp stay in src/.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(athletics_render STATIC ${RENDER_SOURCES})
target_include_directories(athletics_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(athletics_render PUBLIC athletics_pipeline
                      PRIVATE embree OpenEXR::OpenEXR TBB::tbb yaml-cpp)
# preview.cpp writes PNGs with the pipeline's libpng writer (pipeline/src/plot_png.hpp).
target_include_directories(athletics_render PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src)
