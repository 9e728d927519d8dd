cmake_minimum_required(VERSION 3.20)
project(gltexlab LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GLTEXLAB_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
set(GLTEXLAB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
# In C a brace initializer that stops early zeroes the fields after it (C11 6.7.9p21): the
# demos' vertex tables leave out gt_ref_vertex's latitude fields, which are zero unless set.
list(APPEND GLTEXLAB_WARNINGS $<$<COMPILE_LANGUAGE:C>:-Wno-missing-field-initializers>)
if(GLTEXLAB_WERROR)
  list(APPEND GLTEXLAB_WARNINGS -Werror)
endif()

# Dependencies, found the CMake way. No vendored copies.
# The OpenGL component (glvnd's libOpenGL) is found for its headers; see the trap below for why
# no target links it.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(ZLIB REQUIRED) # image.cpp checks a PNG's compressed data itself
# Debian 12's OpenImageIO config names /usr/include/opencv4 as an include directory although
# nothing of OpenImageIO's public API needs OpenCV; CMake rejects a missing path. Keep only the
# directories that exist rather than install OpenCV for nothing.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")
find_package(GTest REQUIRED)

# Linking trap (README.md, "Linking"): libOSMesa exports every gl* entry point and dispatches through
# Mesa's shared libglapi, which Mesa's EGL and GLX drivers use too. Bound first, its symbols
# serve OSMesa, EGL and GLFW contexts alike. libGL/libOpenGL must never come before it (GLU's
# calls would bind to glvnd, which has no context under OSMesa), so GLU is imported bare here:
# CMake's OpenGL::GLU would drag OpenGL::GL onto the link line.
if(NOT OPENGL_GLU_FOUND)
  message(FATAL_ERROR "GLU not found (Debian: libglu1-mesa-dev)")
endif()
add_library(gltexlab_glu UNKNOWN IMPORTED)
set_target_properties(gltexlab_glu PROPERTIES IMPORTED_LOCATION "${OPENGL_glu_LIBRARY}")

enable_testing()

add_subdirectory(common)
add_subdirectory(textures)
add_subdirectory(demos)
add_subdirectory(tests)
add_subdirectory(bench)
