include(GoogleTest)
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(XDOTOOL xdotool REQUIRED)
find_program(READELF readelf REQUIRED)

# unit: the reference's formulas and the verifier, no GL.
add_executable(ref_tests ref_wrap_test.cpp ref_sampling_test.cpp verify_test.cpp)
target_link_libraries(ref_tests PRIVATE gltexlab_verify GTest::gtest_main)
target_compile_options(ref_tests PRIVATE ${GLTEXLAB_WARNINGS})
gtest_discover_tests(ref_tests TEST_PREFIX unit. PROPERTIES LABELS unit)

# unit: one executable per part of the reference, so each builds and runs on its own.
foreach(part mipmap texgen cube_map texenv raster lod anisotropic llvmpipe_profile)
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
foreach(demo IN LISTS GLTEXLAB_DEMOS)
  add_test(NAME unit.link_order.${demo}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${demo}> -P ${CMAKE_CURRENT_SOURCE_DIR}/link_order.cmake)
  set_tests_properties(unit.link_order.${demo} PROPERTIES LABELS unit)
  foreach(driver IN LISTS drivers)
    # Every variant against the reference's bounds and its golden image, on each backend.
    foreach(backend IN LISTS backends)
      set(name snapshot.${demo}.${backend}.${driver})
      add_test(NAME ${name} COMMAND ${demo} --headless --all-variants --backend ${backend}
        --out-dir ${out}/${demo}/${backend}-${driver}
        --references ${PROJECT_SOURCE_DIR}/reference_images/${demo})
      set_tests_properties(${name} PROPERTIES ENVIRONMENT GALLIUM_DRIVER=${driver}
        LABELS snapshot FIXTURES_SETUP renders.${demo}.${driver})
    endforeach()
    # EGL and OSMesa drive the same Mesa driver: their bytes must be identical.
    set(name snapshot.${demo}.egl_equals_osmesa.${driver})
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DDIR_A=${out}/${demo}/egl-${driver}
      -DDIR_B=${out}/${demo}/osmesa-${driver} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_renders.cmake)
    set_tests_properties(${name} PROPERTIES LABELS snapshot FIXTURES_REQUIRED renders.${demo}.${driver})
    # Every one-token change of an option in the GL calls (not in the reference) must fail.
    set(name snapshot.${demo}.mutations.${driver})
    add_test(NAME ${name} COMMAND ${demo} --headless --mutation-test)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
  endforeach()
endforeach()

add_test(NAME unit.cli.wrap_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:wrap_modes> ${out}/cli)
set_tests_properties(unit.cli.wrap_modes PROPERTIES LABELS unit)

# window: a real GLFW window under Xvfb; a key press must change what it shows.
add_test(NAME window.wrap_modes.key_w COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
  bash ${CMAKE_CURRENT_SOURCE_DIR}/window_key_test.sh $<TARGET_FILE:wrap_modes> w
  "wrap=mirrored_repeat filter=nearest" "--set wrap=mirrored_repeat" ${out}/window-wrap_modes)
add_test(NAME window.magnification.key_f COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
  bash ${CMAKE_CURRENT_SOURCE_DIR}/window_key_test.sh $<TARGET_FILE:magnification> f
  "filter=linear" "--set filter=linear" ${out}/window-magnification)
set_tests_properties(window.wrap_modes.key_w window.magnification.key_f PROPERTIES
  LABELS window RESOURCE_LOCK xvfb)

# snapshot: one token changed in the demo's own GL calls (through an LD_PRELOAD shim), not in
# its reference, must fail its test.
add_library(token_swap_shim MODULE token_swap_shim.c)
target_compile_options(token_swap_shim PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(token_swap_shim PRIVATE ${CMAKE_DL_LIBS})
foreach(demo IN LISTS GLTEXLAB_DEMOS)
  add_test(NAME snapshot.${demo}.token_swaps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/token_swap_test.sh
    $<TARGET_FILE:token_swap_shim> $<TARGET_FILE:${demo}> ${out}/token-swaps-${demo})
  set_tests_properties(snapshot.${demo}.token_swaps PROPERTIES LABELS snapshot)
endforeach()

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
