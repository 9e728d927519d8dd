# The software reference: C++17 + GLM, no GL library (it only shares the token values).
find_package(Threads REQUIRED)
add_library(gltexlab_ref STATIC
  ref/gl_tokens.cpp ref/texture.cpp ref/mipmap_glu.cpp ref/mipmap_generate.cpp
  ref/mipmap_memory.cpp ref/wrap.cpp ref/sampling.cpp ref/lod.cpp ref/lod_simd.cpp ref/filter.cpp
  ref/cube_map.cpp ref/texgen.cpp ref/texenv.cpp ref/raster.cpp ref/expectation.cpp
  ref/anisotropic.cpp ref/llvmpipe_arithmetic.cpp ref/llvmpipe_profile.cpp ref/screen_quad.cpp
  ref/fast_sampler.cpp ref/scene.cpp ref/projective.cpp ref/c_api.cpp ref/c_api_scene.cpp
  ref/lighting.cpp ref/procedural.cpp ref/c_api_procedural.cpp ref/blend.cpp ref/quad_layer.cpp
  ref/c_api_blend.cpp ref/row_pool.cpp
  ref/freed_memory.cpp)
target_include_directories(gltexlab_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gltexlab_ref PUBLIC glm::glm Threads::Threads)
target_compile_options(gltexlab_ref PRIVATE ${GLTEXLAB_WARNINGS})
# No fused multiply-adds, for the reference and everything inlining its headers: the fast
# ideal's SIMD kernels are bit-identical to its one-pixel path only if neither contracts
# (a -march with FMA would otherwise let the compiler fuse one side).
target_compile_options(gltexlab_ref PUBLIC -ffp-contract=off)

# Image files and verification against the reference: no GL either.
add_library(gltexlab_verify STATIC image.cpp verify.cpp reference_views.cpp)
target_include_directories(gltexlab_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gltexlab_verify PUBLIC gltexlab_ref OpenImageIO::OpenImageIO ZLIB::ZLIB)
target_compile_options(gltexlab_verify PRIVATE ${GLTEXLAB_WARNINGS})

# Headless contexts. Order matters (see the top-level CMakeLists): OSMesa first, then GLU,
# then EGL and GLFW; never libGL or libOpenGL.
add_library(gltexlab_backends STATIC backend_gl.cpp backend_egl.cpp backend_osmesa.cpp
  gl_state.cpp mip_chain.cpp)
target_include_directories(gltexlab_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gltexlab_backends PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(gltexlab_backends PUBLIC
  PkgConfig::OSMesa gltexlab_glu OpenGL::EGL gltexlab_verify)

# The harness: main(), command line, headless runs, the window, and the C helpers the demos
# share (gt_env_gl: meshes and halves; gt_draw: vertex lists drawn in GL). Linked into every demo.
add_library(gltexlab_harness STATIC main.cpp cli.cpp variants.cpp headless.cpp window.cpp
  gl_checks.cpp overlay.cpp report_csv.cpp view.cpp shader.cpp shader_mutation.cpp notes.cpp
  gt_env_gl.c gt_draw.c)
target_include_directories(gltexlab_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gltexlab_harness PRIVATE
  GT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference_images"
  GT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_compile_options(gltexlab_harness PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(gltexlab_harness PUBLIC gltexlab_backends glfw gltexlab_textures)

# gt_report: out/report.md and the gallery out/index.html from each demo's report.csv, and the
# README's demo table.
add_subdirectory(report)

# Simulations and geometry the demos share with their tests (billboards, particles, boids).
add_library(gltexlab_sim STATIC sim/fixed_step.c sim/billboard.c sim/particles.c sim/spatial_grid.c
  sim/boids.c)
target_include_directories(gltexlab_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_compile_options(gltexlab_sim PRIVATE ${GLTEXLAB_WARNINGS} -ffp-contract=off) # bit-exact steps
target_link_libraries(gltexlab_sim PUBLIC m)
target_link_libraries(gltexlab_harness PUBLIC gltexlab_sim)
