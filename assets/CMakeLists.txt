# Generator programs for the committed assets. Their output is committed; run them by hand
# (see assets/README.md) to rescale or regenerate a model.
file(GLOB GENERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generator/*.cpp)
if(GENERATOR_SOURCES)
  add_executable(make_human ${GENERATOR_SOURCES})
  target_link_libraries(make_human PRIVATE athletics_pipeline)
endif()
