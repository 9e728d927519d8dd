include(GoogleTest)
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(XDOTOOL xdotool REQUIRED)
find_program(READELF readelf REQUIRED)
find_program(OIIOTOOL oiiotool REQUIRED) # the window test reads image sizes

# unit: the reference's formulas and the verifier, no GL.
add_executable(ref_tests ref_wrap_test.cpp ref_sampling_test.cpp verify_test.cpp)
target_link_libraries(ref_tests PRIVATE gltexlab_verify GTest::gtest_main)
target_compile_options(ref_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# unit: one executable per part of the reference, so each builds and runs on its own.
foreach(part mipmap texgen cube_map texenv raster lod anisotropic llvmpipe_profile row_pool)
  add_executable(ref_${part}_tests ref_${part}_test.cpp)
  target_link_libraries(ref_${part}_tests PRIVATE gltexlab_ref GTest::gtest_main)
  target_compile_options(ref_${part}_tests PRIVATE ${GLTEXLAB_WARNINGS})
  gtest_discover_tests(ref_${part}_tests TEST_PREFIX unit. PROPERTIES LABELS unit)
endforeach()

# unit: the C API as demos call it, from C.
add_executable(ref_c_api_tests c_api_test.cpp c_api_scene.c)
target_link_libraries(ref_c_api_tests PRIVATE gltexlab_ref GTest::gtest_main)
target_compile_options(ref_c_api_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_c_api_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# stress: the reference far from the origin and at every size, fixed seeds.
add_executable(ref_stress_tests ref_stress_test.cpp)
target_link_libraries(ref_stress_tests PRIVATE gltexlab_ref gltexlab_random_tiles GTest::gtest_main)
target_compile_options(ref_stress_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_stress_tests TEST_PREFIX stress. PROPERTIES LABELS stress)

set(drivers llvmpipe softpipe)
set(backends egl osmesa)

# snapshot: the backends themselves, on both drivers.
add_executable(gl_backend_tests gl_backend_test.cpp)
target_link_libraries(gl_backend_tests PRIVATE gltexlab_backends GTest::gtest_main)
target_compile_options(gl_backend_tests PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME snapshot.backends.${driver} COMMAND gl_backend_tests)
  set_tests_properties(snapshot.backends.${driver} PROPERTIES
    ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
endforeach()
# Random textures, samplers and tiles, shared by the GL and stress tests and the profile bench.
add_library(gltexlab_random_tiles STATIC random_tiles.cpp)
target_include_directories(gltexlab_random_tiles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gltexlab_random_tiles PUBLIC gltexlab_ref)
target_compile_options(gltexlab_random_tiles PRIVATE ${GLTEXLAB_WARNINGS})

# snapshot: the reference texel-exact (mipmaps) or inside its bounds (texenv) against Mesa.
foreach(part mipmap texenv raster differential anisotropic scene)
  add_executable(gl_${part}_tests gl_${part}_test.cpp)
  target_link_libraries(gl_${part}_tests PRIVATE gltexlab_backends gltexlab_random_tiles
    GTest::gtest_main)
  target_compile_options(gl_${part}_tests PRIVATE ${GLTEXLAB_WARNINGS})
  foreach(driver IN LISTS drivers)
    add_test(NAME snapshot.gl_${part}.${driver} COMMAND gl_${part}_tests)
    set_tests_properties(snapshot.gl_${part}.${driver} PROPERTIES
      ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
  endforeach()
endforeach()
add_test(NAME unit.link_order.gl_backend_tests
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gl_backend_tests> -P ${CMAKE_CURRENT_SOURCE_DIR}/link_order.cmake)
set_tests_properties(unit.link_order.gl_backend_tests PROPERTIES LABELS unit)

set(out ${CMAKE_BINARY_DIR}/test-out)
add_library(token_swap_shim MODULE token_swap_shim.c)
target_compile_options(token_swap_shim PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(token_swap_shim PRIVATE ${CMAKE_DL_LIBS})
include(demo_tests.cmake)
foreach(demo IN LISTS GLTEXLAB_DEMOS)
  gltexlab_add_demo_tests(${demo} ${PROJECT_SOURCE_DIR}/reference_images/${demo} "")
endforeach()

# The template of ./gltexlab new, built as the demo template_check: a demo made from it must
# pass every test untouched. Its golden images are its own verified renders, made first.
set(template_golden ${out}/template_check-golden)
add_test(NAME snapshot.template_check.goldens COMMAND template_check --headless --all-variants
  --out-dir ${out}/template_check/goldens --references ${template_golden} --update-references)
set_tests_properties(snapshot.template_check.goldens PROPERTIES LABELS snapshot
  FIXTURES_SETUP template_goldens)
gltexlab_add_demo_tests(template_check ${template_golden} template_goldens)

# unit: the harness's option model (tokens, numbers, reserved keys), no GL.
add_executable(harness_tests harness_test.cpp harness_decl.c
  ${PROJECT_SOURCE_DIR}/common/variants.cpp)
target_include_directories(harness_tests PRIVATE ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(harness_tests PRIVATE GTest::gtest_main)
target_compile_options(harness_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(harness_tests TEST_PREFIX unit. PROPERTIES LABELS unit)


# unit: a demo that declares no reference() is reported as such, not as pixel failures.
add_executable(no_reference_demo no_reference_demo.c)
target_compile_options(no_reference_demo PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(no_reference_demo PRIVATE gltexlab_harness)
add_test(NAME unit.no_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_reference_test.sh
  $<TARGET_FILE:no_reference_demo> ${out}/no-reference)
set_tests_properties(unit.no_reference PROPERTIES LABELS unit)

# unit: GL errors fail the variant naming the call; a too-old GL context is refused.
add_test(NAME unit.gl_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gl_checks_test.sh
  $<TARGET_FILE:token_swap_shim> $<TARGET_FILE:wrap_modes>
  ${PROJECT_SOURCE_DIR}/reference_images/wrap_modes ${out}/gl-checks)
set_tests_properties(unit.gl_checks PROPERTIES LABELS unit)

# --- Backends (OffscreenFramebuffer, GALLIUM_DRIVER checks) -----------------------------------
# unit: GALLIUM_DRIVER naming a driver the backends cannot use gives exit status 1 and one line
# on stderr naming the variable, on both backends (OSMesa used to die of SIGSEGV).
add_test(NAME unit.backend_env.wrap_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/backend_env_test.sh
  $<TARGET_FILE:wrap_modes> ${out}/backend-env)
set_tests_properties(unit.backend_env.wrap_modes PROPERTIES LABELS unit)

# snapshot: float colours becoming bytes (clear colour, glColor, texture environment colour,
# border colour) inside the bounds and a colour one step off outside them, on both drivers.
add_executable(gl_float_color_tests gl_float_color_test.cpp)
target_link_libraries(gl_float_color_tests PRIVATE gltexlab_backends GTest::gtest_main)
target_compile_options(gl_float_color_tests PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME snapshot.gl_float_color.${driver} COMMAND gl_float_color_tests)
  set_tests_properties(snapshot.gl_float_color.${driver} PROPERTIES
    ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
endforeach()

# --- The driver (./gltexlab), its report and gallery, the README's demo table ------------------
set(_driver_out ${CMAKE_BINARY_DIR}/test-out)
# unit: the gallery of a fixture run in headless Chromium: every image loads, placeholders
# where one is missing, rows never wrap, text escaped, failures first.
add_test(NAME unit.gallery COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gallery_test.sh
  $<TARGET_FILE:gt_report> ${_driver_out}/gallery)
# unit: the driver on a scratch project of stand-in demos: build diagnostics, a copied build/,
# crashed and silent demos, the lock, arguments, progress, new and readme.
add_test(NAME unit.driver COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/driver_test.sh
  ${PROJECT_SOURCE_DIR} ${_driver_out}/driver $<TARGET_FILE:gt_report>)
# unit: the README's demo table is what the demos declare (./gltexlab readme rewrites it).
set(_describe_exes "")
foreach(demo IN LISTS GLTEXLAB_DEMOS)
  list(APPEND _describe_exes $<TARGET_FILE:${demo}>)
endforeach()
add_test(NAME unit.readme_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh
  $<TARGET_FILE:gt_report> ${PROJECT_SOURCE_DIR}/README.md ${_describe_exes})
set_tests_properties(unit.gallery unit.driver unit.readme_table PROPERTIES LABELS unit)
# unit: shellcheck on the driver's scripts where shellcheck is installed (not a dependency).
find_program(SHELLCHECK shellcheck)
if(SHELLCHECK)
  add_test(NAME unit.shellcheck.driver COMMAND ${SHELLCHECK} ${PROJECT_SOURCE_DIR}/gltexlab
    ${PROJECT_SOURCE_DIR}/.ci/run ${CMAKE_CURRENT_SOURCE_DIR}/driver_test.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/gallery_test.sh ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh)
  set_tests_properties(unit.shellcheck.driver PROPERTIES LABELS unit)
endif()

# --- Benchmarks (bench/) ------------------------------------------------------------------------
# unit: `bench/run.sh --quick` runs every benchmark on tiny frames (one round, a crop of the
# scenes, one demo) and bench/check_outputs.py checks what it wrote: every CSV's columns, the
# machine, driver and Mesa version on every filters.csv row, every plot a valid PNG and SVG.
# No timing is asserted; the benchmarks proper are run by hand (bench/run.sh), never by ctest.
# Needs Python 3 with matplotlib and scikit-image (Debian: python3-matplotlib python3-skimage).
add_test(NAME unit.bench_quick COMMAND bash ${PROJECT_SOURCE_DIR}/bench/run.sh --quick
  --out ${out}/bench-quick --build ${CMAKE_BINARY_DIR})
set_tests_properties(unit.bench_quick PROPERTIES LABELS unit TIMEOUT 600)

# --- Reliability (issue "no silent loss, no crash, every failure explained") ---------------
# unit: image.cpp's write and read failure paths, without GL.
add_executable(image_tests image_test.cpp)
target_link_libraries(image_tests PRIVATE gltexlab_verify GTest::gtest_main)
target_compile_options(image_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(image_tests TEST_PREFIX unit. PROPERTIES LABELS unit)
# unit: what a demo does on a full disk, forged or foreign golden images, leftover temporaries,
# a directory in the way, outputs aimed at golden images and sizes that do not fit in memory.
add_test(NAME unit.reliability.wrap_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability_test.sh
  $<TARGET_FILE:wrap_modes> ${out}/reliability)
set_tests_properties(unit.reliability.wrap_modes PROPERTIES LABELS unit)
# unit: every stored fuzz input (tests/fuzz/corpus) replayed through the PNG reader and the
# command-line parser; the libFuzzer targets themselves build only with GLTEXLAB_FUZZ=ON.
add_subdirectory(fuzz)
# The asan test preset's helpers: a dlclose that keeps Mesa's driver mapped, and lsan.supp.
add_subdirectory(sanitizers)

# --- Texture environment, lighting, texgen, environment maps, bump mapping -------------------
# The token-change test's recorder (token_record_shim.c): token_swap_test.sh finds it beside
# the swap shim and tries only the tokens a demo passes.
add_library(token_record_shim MODULE token_record_shim.c)
target_compile_options(token_record_shim PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(token_record_shim PRIVATE ${CMAKE_DL_LIBS})

# unit: the lighting equation and the float latitude of lighting and texgen (running_error.hpp).
add_executable(ref_lighting_tests ref_lighting_test.cpp)
target_link_libraries(ref_lighting_tests PRIVATE gltexlab_ref GTest::gtest_main)
target_compile_options(ref_lighting_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_lighting_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# snapshot: light_map's multipass (left) and multitexture (right) halves agree within the
# bound their roundings allow (halves_agree.cpp derives 6), on each driver's renders.
add_executable(halves_agree halves_agree.cpp)
target_link_libraries(halves_agree PRIVATE gltexlab_verify)
target_compile_options(halves_agree PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME snapshot.light_map.methods_agree.${driver} COMMAND halves_agree 6
    ${out}/light_map/egl-${driver}/shift-0.png ${out}/light_map/egl-${driver}/shift-0.25.png)
  set_tests_properties(snapshot.light_map.methods_agree.${driver} PROPERTIES LABELS snapshot
    FIXTURES_REQUIRED renders.light_map.${driver})
endforeach()

# cube_map on softpipe is an expected failure: softpipe's cube-map LOD ignores the face
# projection (gl_scene_tests GlScene.SoftpipeCubeMapLodIgnoresTheFaceProjection reproduces it),
# so its mipmapped reflections leave the bounds. The run must still end in a verification
# failure, never a GL error or a crash; once softpipe is fixed it passes and this test fails,
# asking for the expectation to go.
foreach(backend IN LISTS backends)
  set_tests_properties(snapshot.cube_map.${backend}.softpipe PROPERTIES
    PASS_REGULAR_EXPRESSION "FAIL faces=uploaded: [0-9]+ pixels outside the bound.*FAIL faces=rendered: [0-9]+ pixels outside the bound"
    FAIL_REGULAR_EXPRESSION "GL error")
endforeach()

# unit: the environment demos' generated images against GL's formulas.
add_executable(env_patterns_tests env_patterns_test.cpp solid_patterns_test.cpp)
target_link_libraries(env_patterns_tests PRIVATE gltexlab_textures gltexlab_ref GTest::gtest_main)
target_compile_options(env_patterns_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(env_patterns_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# unit.shader_errors.DEMO (a broken GLSL program stops the demo with the driver's log naming
# the file and line) comes with every GLSL demo's tests (demo_tests.cmake).
# unit: displacement's vertex shader beyond the generic test: an error on its height fetch's
# line, a fetch form a vertex shader may not use (texture2D with a bias), a link error and a
# missing file.
add_test(NAME unit.shader_errors.displacement_vertex_fetch COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/displacement_shader_error_test.sh
  $<TARGET_FILE:displacement> ${PROJECT_SOURCE_DIR}/shaders ${out}/shader-errors-displacement-vertex-fetch)
set_tests_properties(unit.shader_errors.displacement_vertex_fetch PROPERTIES LABELS unit)
# --- How tight the bounds are (docs/reference.md) ---------------------------------------------
# unit: the coordinate latitude against llvmpipe's modelled setup and interpolation.
add_executable(ref_latitude_tests ref_latitude_test.cpp)
target_link_libraries(ref_latitude_tests PRIVATE gltexlab_random_tiles GTest::gtest_main)
target_compile_options(ref_latitude_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_latitude_tests TEST_PREFIX unit. PROPERTIES LABELS unit)
# snapshot: each latitude constant needed by a Mesa render and a GL state perturbed just beyond
# it rejected, on both drivers; tests/latitude_sweep.sh patches each constant x4 and x0.5.
add_executable(gl_latitude_tests gl_latitude_test.cpp)
target_link_libraries(gl_latitude_tests PRIVATE gltexlab_backends GTest::gtest_main)
target_compile_options(gl_latitude_tests PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME snapshot.gl_latitude.${driver} COMMAND gl_latitude_tests)
  set_tests_properties(snapshot.gl_latitude.${driver} PROPERTIES
    ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
endforeach()

# stress: numerical stress against Mesa on both drivers (far coordinates, extreme LOD, grazing
# angles, bias, 1x1 and 8192-wide textures, NPOT through GLU, cube edges and r = 0); each run
# writes its sweep tables, which tests/stress_report.sh gathers into docs/stress_report.md.
add_executable(gl_stress_tests gl_stress_test.cpp)
target_link_libraries(gl_stress_tests PRIVATE gltexlab_backends gltexlab_random_tiles
  GTest::gtest_main)
target_compile_options(gl_stress_tests PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME stress.gl_stress.${driver} COMMAND gl_stress_tests)
  set_tests_properties(stress.gl_stress.${driver} PROPERTIES LABELS stress
    ENVIRONMENT "GALLIUM_DRIVER=${driver};GT_STRESS_REPORT=${out}/stress-${driver}.md")
endforeach()

# unit: Perlin noise, the C code against stb_perlin.h (libstb-dev) and the reference.
find_path(STB_INCLUDE_DIR stb/stb_perlin.h REQUIRED)
add_executable(ref_procedural_tests ref_procedural_test.cpp)
target_include_directories(ref_procedural_tests PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(ref_procedural_tests PRIVATE gltexlab_ref gltexlab_textures GTest::gtest_main)
target_compile_options(ref_procedural_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_procedural_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# stress: how far from the origin the demo's GLSL noise survives float (docs/procedural.md).
add_executable(noise_precision_tests noise_precision.cpp)
target_link_libraries(noise_precision_tests PRIVATE gltexlab_backends gltexlab_textures GTest::gtest_main)
target_compile_definitions(noise_precision_tests PRIVATE GT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_compile_options(noise_precision_tests PRIVATE ${GLTEXLAB_WARNINGS})
foreach(driver IN LISTS drivers)
  add_test(NAME stress.noise_precision.${driver} COMMAND noise_precision_tests)
  set_tests_properties(stress.noise_precision.${driver} PROPERTIES
    ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS stress)
endforeach()
# ==== Blending, alpha test, zoomed glDrawPixels (sprites, billboards, particles) ====
add_executable(ref_blend_tests ref_blend_test.cpp)
target_link_libraries(ref_blend_tests PRIVATE gltexlab_ref GTest::gtest_main)
target_compile_options(ref_blend_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_blend_tests TEST_PREFIX unit. PROPERTIES LABELS unit)
# The billboard orientations by their defining properties.
add_executable(sim_billboard_tests sim_billboard_test.cpp)
target_link_libraries(sim_billboard_tests PRIVATE gltexlab_sim GTest::gtest_main)
target_compile_options(sim_billboard_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(sim_billboard_tests TEST_PREFIX unit. PROPERTIES LABELS unit)
# Point sprites' placement on Mesa: llvmpipe centres the square on the point as GL 2.1 section
# 3.3.1 says; softpipe shifts it by (+1/8, -1/8) pixel (a Mesa defect, docs/mesa_defects.md),
# which its own test reproduces exactly, so a fixed softpipe fails it and asks for the
# expected failures of particles to go.
add_executable(gl_point_sprite_tests gl_point_sprite_test.cpp)
target_link_libraries(gl_point_sprite_tests PRIVATE gltexlab_backends GTest::gtest_main)
target_compile_options(gl_point_sprite_tests PRIVATE ${GLTEXLAB_WARNINGS})
add_test(NAME snapshot.gl_point_sprite.llvmpipe COMMAND gl_point_sprite_tests
  --gtest_filter=GlPointSprite.SquareIsCentredOnThePoint)
add_test(NAME snapshot.gl_point_sprite.softpipe COMMAND gl_point_sprite_tests
  --gtest_filter=GlPointSprite.SoftpipeShiftsTheSquareByAnEighth)
foreach(driver IN LISTS drivers)
  set_tests_properties(snapshot.gl_point_sprite.${driver} PROPERTIES
    ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
endforeach()
# The fountain: determinism (unit) and 10^5 steps (stress).
add_executable(sim_particles_tests sim_particles_test.cpp)
target_link_libraries(sim_particles_tests PRIVATE gltexlab_sim GTest::gtest_main)
target_compile_options(sim_particles_tests PRIVATE ${GLTEXLAB_WARNINGS})
add_test(NAME unit.sim_particles COMMAND sim_particles_tests --gtest_filter=Particles.*)
set_tests_properties(unit.sim_particles PROPERTIES LABELS unit)
add_test(NAME stress.sim_particles COMMAND sim_particles_tests --gtest_filter=ParticlesStress.*)
set_tests_properties(stress.sim_particles PROPERTIES LABELS stress)
# The flock: grid against all pairs, invariants, the recorded state (unit); 10^5 steps (stress).
add_executable(sim_boids_tests sim_boids_test.cpp)
target_link_libraries(sim_boids_tests PRIVATE gltexlab_sim GTest::gtest_main)
target_compile_options(sim_boids_tests PRIVATE ${GLTEXLAB_WARNINGS})
add_test(NAME unit.sim_boids COMMAND sim_boids_tests --gtest_filter=Boids.*)
set_tests_properties(unit.sim_boids PROPERTIES LABELS unit)
add_test(NAME stress.sim_boids COMMAND sim_boids_tests --gtest_filter=BoidsStress.*)
set_tests_properties(stress.sim_boids PROPERTIES LABELS stress)
