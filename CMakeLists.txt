# Relevo: material authoring with hardware-tessellated displacement beside parallax occlusion mapping.
cmake_minimum_required(VERSION 3.25)
project(relevo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(RELEVO_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
# A render-only build has no OpenImageIO, GLFW or ImGui: it is what travels to a GPU machine
# that has nothing but libepoxy and the driver.
option(RELEVO_RENDER_ONLY "Build only core, the GL renderer and relevo-render" OFF)
option(RELEVO_TESTS "Build the tests" ON)

set(RELEVO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(RELEVO_WERROR)
  list(APPEND RELEVO_WARNINGS -Werror)
endif()

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
if(NOT RELEVO_RENDER_ONLY)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # Debian 12's OpenImageIO CMake config demands the command-line tools; its pkg-config file does not.
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
endif()

add_subdirectory(shaders)
add_subdirectory(core)
add_subdirectory(app)

if(RELEVO_TESTS AND NOT RELEVO_RENDER_ONLY)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
