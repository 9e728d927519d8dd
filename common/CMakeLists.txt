# The software reference: C++17 + GLM, no GL library (it only shares the token values).
add_library(gltexlab_ref STATIC
  ref/texture.cpp ref/wrap.cpp ref/sampling.cpp ref/expectation.cpp ref/screen_quad.cpp ref/c_api.cpp)
target_include_directories(gltexlab_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gltexlab_ref PUBLIC glm::glm)
target_compile_options(gltexlab_ref PRIVATE ${GLTEXLAB_WARNINGS})

# The harness: main(), backends, snapshot, verify, report. Linked into every demo.
add_library(gltexlab_harness STATIC
  main.cpp cli.cpp variants.cpp headless.cpp window.cpp image.cpp verify.cpp
  backend_gl.cpp backend_egl.cpp backend_osmesa.cpp)
target_include_directories(gltexlab_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gltexlab_harness PRIVATE
  GT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference_images")
target_compile_options(gltexlab_harness PRIVATE ${GLTEXLAB_WARNINGS})
# Order matters (see the top-level CMakeLists): OSMesa first, then GLU, then EGL and GLFW.
target_link_libraries(gltexlab_harness PUBLIC
  PkgConfig::OSMesa gltexlab_glu OpenGL::EGL glfw gltexlab_ref OpenImageIO::OpenImageIO)
