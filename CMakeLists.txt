cmake_minimum_required(VERSION 3.20)
project(athletics VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every dependency is a Debian package (debian-packages.txt), found here; nothing is vendored.
find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest CONFIG REQUIRED)
find_package(PNG REQUIRED)

add_compile_options(-Wall -Wextra)

# The source tree's absolute path, so tools find assets/ and shots/ wherever they are run from.
add_compile_definitions(ATHLETICS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                        ATHLETICS_VERSION="${PROJECT_VERSION}")

add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(assets)
add_subdirectory(cloth)
add_subdirectory(render)

enable_testing()
add_subdirectory(tests)
