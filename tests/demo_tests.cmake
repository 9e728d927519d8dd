# Every test a demo gets, whoever wrote it: gltexlab_add_demo_tests(DEMO GOLDEN_DIR FIXTURE)
#   unit.link_order.DEMO                OSMesa bound before any libGL/libOpenGL
#   snapshot.DEMO.BACKEND.DRIVER        every variant inside the reference's bounds and its golden
#   snapshot.DEMO.egl_equals_osmesa.*   both backends, same driver: byte-identical renders
#   snapshot.DEMO.mutations.DRIVER      every one-option change drawn in GL must fail
#   snapshot.DEMO.token_swaps           every one-token change in its GL calls must fail
#   unit.cli.DEMO                       bad command lines get one clear line
#   window.DEMO                         a real window reacts to every key as headless says
#   snapshot.DEMO.determinism           the same bytes over runs and thread counts
#   snapshot.DEMO.size_WxH.DRIVER       every variant at two more sizes, against the reference
# and a GLSL demo (its demos/DEMO.c calls gt_shader_program("X.vert", "Y.frag")) also:
#   snapshot.DEMO.shader_mutations      every one-token change in its shaders must fail
#   unit.shader_errors.DEMO             compile, link and missing-file errors name the file
#   window.DEMO.shader_reload           a shader edited in an open window shows within a second
# FIXTURE, if not empty, is a fixture the golden images come from.

# "DEMO DRIVER" pairs with Mesa defects kept as expected failures (expected_failures.txt): their
# snapshot tests run through expect_failures.sh.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/expected_failures.txt _defect_lines REGEX "^[a-z]")
set(_defect_keys "")
foreach(line IN LISTS _defect_lines)
  string(REGEX MATCH "^[^ ]+ +[^ ]+" key "${line}")
  string(REGEX REPLACE " +" " " key "${key}")
  list(APPEND _defect_keys "${key}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_LIST_DIR}/expected_failures.txt)

# The two more framebuffer sizes every demo is verified at, chosen so that pixel centres land
# on texel centres and edges; only against the reference (--no-golden: the golden images are
# at the default size). GLTEXLAB_EXTRA_SIZES_DEMO for a demo whose texture is known, else the
# default: odd sizes, whose middle column and row lie on the centre of anything drawn
# symmetrically (a texel edge for a quad over an even number of texels) and on the quad's
# diagonal, and whose 2x2 quads straddle it.
set(GLTEXLAB_EXTRA_SIZES 97x61 61x97)
# 32 texels across (four periods of 8): 3 pixels each, every pixel centre a texel centre or a
# third of a texel off; 97x61: the middle column and row on the edge at texcoord 0.5.
set(GLTEXLAB_EXTRA_SIZES_wrap_modes 96x96 97x61)
# 4 texels across: 3 pixels each; 97x61 as above (texcoord 0.5 is the edge between texels 1 and 2).
set(GLTEXLAB_EXTRA_SIZES_magnification 12x12 97x61)
# Variants a Mesa defect makes fail at a size, GLTEXLAB_EXPECTED_FAILURES_DEMO_WxH_DRIVER (stems):
# they must fail, the rest of the demo pass. softpipe's GL_LINEAR under GL_MIRRORED_REPEAT at
# a texel centre of a mirrored copy reads the next texel (docs/mesa_defects.md); 3 pixels per
# texel puts a pixel centre on every texel centre.
set(GLTEXLAB_EXPECTED_FAILURES_wrap_modes_96x96_softpipe wrap-mirrored_repeat_filter-linear)
# softpipe's 3D GL_LINEAR reads another slice's tile where the 8 texels straddle x = 32 (the wood
# is 64 texels wide, docs/mesa_defects.md), a band one texel wide through the ball's middle: at
# 97x61 two pixels of GL_LINEAR fall in it (measured), none of the mipmapped filter's, which
# reads coarser levels there, and at 61x97 none of either.
set(GLTEXLAB_EXPECTED_FAILURES_texture3d_97x61_softpipe filter-linear)
# The default-size defects (expected_failures.txt, tests/CMakeLists.txt) show at the extra sizes
# too, measured per size: llvmpipe's uncapped anisotropy (N = 16 happens to stay inside at 61x97)
# and softpipe's cube-map LOD, which ignores the face projection.
set(GLTEXLAB_EXPECTED_FAILURES_anisotropic_97x61_llvmpipe aniso-2 aniso-16)
set(GLTEXLAB_EXPECTED_FAILURES_anisotropic_61x97_llvmpipe aniso-2)
set(GLTEXLAB_EXPECTED_FAILURES_cube_map_97x61_softpipe faces-uploaded faces-rendered)
set(GLTEXLAB_EXPECTED_FAILURES_cube_map_61x97_softpipe faces-uploaded faces-rendered)
# The size the shader mutation test renders at (GLTEXLAB_SHADER_MUTATION_SIZE_DEMO to change it):
# small, since every mutant is compiled and JIT-compiled again; a mutant is caught at its first
# failing variant. llvmpipe only: the test asks whether the reference sees a one-token change
# in the program, which the driver does not decide (the snapshots run both drivers).
set(GLTEXLAB_SHADER_MUTATION_SIZE 64x64)
function(gltexlab_add_shader_tests demo vert frag)
  set(size ${GLTEXLAB_SHADER_MUTATION_SIZE})
  if(DEFINED GLTEXLAB_SHADER_MUTATION_SIZE_${demo})
    set(size ${GLTEXLAB_SHADER_MUTATION_SIZE_${demo}})
  endif()
  set(tests ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME snapshot.${demo}.shader_mutations
    COMMAND $<TARGET_FILE:${demo}> --headless --shader-mutation-test --size ${size})
  set_tests_properties(snapshot.${demo}.shader_mutations PROPERTIES LABELS snapshot ENVIRONMENT
    "GALLIUM_DRIVER=llvmpipe;GT_SHADER_EQUIVALENCES=${tests}/shader_mutation_equivalences.txt")
  add_test(NAME unit.shader_errors.${demo} COMMAND bash ${tests}/shader_error_test.sh
    $<TARGET_FILE:${demo}> ${PROJECT_SOURCE_DIR}/shaders ${out}/shader-errors-${demo} ${vert} ${frag})
  set_tests_properties(unit.shader_errors.${demo} PROPERTIES LABELS unit)
  add_test(NAME window.${demo}.shader_reload COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
    bash ${tests}/shader_reload_test.sh $<TARGET_FILE:${demo}> ${PROJECT_SOURCE_DIR}/shaders
    ${out}/shader-reload-${demo} ${vert} ${frag})
  set_tests_properties(window.${demo}.shader_reload PROPERTIES LABELS window RESOURCE_LOCK xvfb)
endfunction()

# softpipe moves point sprites by (+1/8, -1/8) pixel (docs/mesa_defects.md): at 61x97 an edge
# of some square then passes a pixel centre in the additive variant (3 pixels); at 97x61 none
# does, and every variant passes.
set(GLTEXLAB_EXPECTED_FAILURES_particles_61x97_softpipe primitive-point_sprites_blend-additive)
# The window test's size, GLTEXLAB_WINDOW_SIZE_DEMO where 128x96 cannot show every option:
# render_to_texture's monitor is minified beyond its last level (3) everywhere at 128x96, so
# its three min filters draw the same bytes there; at its own 320x240 they differ.
set(GLTEXLAB_WINDOW_SIZE_render_to_texture 320x240)
function(gltexlab_add_demo_tests demo golden fixture)
  add_test(NAME unit.link_order.${demo}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${demo}> -P ${CMAKE_CURRENT_SOURCE_DIR}/link_order.cmake)
  set_tests_properties(unit.link_order.${demo} PROPERTIES LABELS unit)
  foreach(driver IN LISTS drivers)
    foreach(backend IN LISTS backends)
      set(name snapshot.${demo}.${backend}.${driver})
      # A demo whose reference depends on the driver (glGenerateMipmap's chain is each
      # driver's own) keeps that driver's golden images in GOLDEN_DIR/DRIVER.
      set(goldens ${golden})
      if(IS_DIRECTORY ${golden}/${driver})
        set(goldens ${golden}/${driver})
      endif()
      set(run $<TARGET_FILE:${demo}> --headless --all-variants --backend ${backend}
        --out-dir ${out}/${demo}/${backend}-${driver} --references ${goldens})
      if("${demo} ${driver}" IN_LIST _defect_keys)
        set(run bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_failures.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/expected_failures.txt ${run})
      endif()
      add_test(NAME ${name} COMMAND ${run})
      set_tests_properties(${name} PROPERTIES ENVIRONMENT GALLIUM_DRIVER=${driver}
        LABELS snapshot FIXTURES_SETUP renders.${demo}.${driver})
      if(fixture)
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${fixture})
      endif()
    endforeach()
    set(name snapshot.${demo}.egl_equals_osmesa.${driver})
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DDIR_A=${out}/${demo}/egl-${driver}
      -DDIR_B=${out}/${demo}/osmesa-${driver} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_renders.cmake)
    set_tests_properties(${name} PROPERTIES LABELS snapshot FIXTURES_REQUIRED renders.${demo}.${driver})
    set(name snapshot.${demo}.mutations.${driver})
    add_test(NAME ${name} COMMAND ${demo} --headless --mutation-test)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
  endforeach()
  if(DEFINED GLTEXLAB_EXTRA_SIZES_${demo})
    set(sizes ${GLTEXLAB_EXTRA_SIZES_${demo}})
  else()
    set(sizes ${GLTEXLAB_EXTRA_SIZES})
  endif()
  foreach(size IN LISTS sizes)
    foreach(driver IN LISTS drivers)
      set(name snapshot.${demo}.size_${size}.${driver})
      add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_size_test.sh
        $<TARGET_FILE:${demo}> ${size} ${out}/${demo}/size-${size}-${driver}
        ${GLTEXLAB_EXPECTED_FAILURES_${demo}_${size}_${driver}})
      set_tests_properties(${name} PROPERTIES ENVIRONMENT GALLIUM_DRIVER=${driver} LABELS snapshot)
    endforeach()
  endforeach()
  add_test(NAME snapshot.${demo}.token_swaps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/token_swap_test.sh
    $<TARGET_FILE:token_swap_shim> $<TARGET_FILE:${demo}> ${out}/token-swaps-${demo})
  set_tests_properties(snapshot.${demo}.token_swaps PROPERTIES LABELS snapshot)
  add_test(NAME snapshot.${demo}.determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh
    $<TARGET_FILE:${demo}> ${out}/determinism-${demo})
  set_tests_properties(snapshot.${demo}.determinism PROPERTIES LABELS snapshot)
  add_test(NAME unit.cli.${demo} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
    $<TARGET_FILE:${demo}> ${out}/cli-${demo})
  set_tests_properties(unit.cli.${demo} PROPERTIES LABELS unit)
  add_test(NAME window.${demo} COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
    bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:${demo}> ${out}/window-${demo}
    ${GLTEXLAB_WINDOW_SIZE_${demo}})
  set_tests_properties(window.${demo} PROPERTIES LABELS window RESOURCE_LOCK xvfb)
  # A GLSL demo: the shader tests for its first program (the mutation test covers them all).
  set(source ${PROJECT_SOURCE_DIR}/demos/${demo}.c)
  if(EXISTS ${source})
    file(STRINGS ${source} calls REGEX "gt_shader_program\\(\"")
    if(calls)
      list(GET calls 0 call)
      string(REGEX MATCH "gt_shader_program\\(\"([^\"]+)\", *\"([^\"]+)\"\\)" matched "${call}")
      if(NOT matched)
        message(FATAL_ERROR "${source}: gt_shader_program's file names must be string literals")
      endif()
      gltexlab_add_shader_tests(${demo} ${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
    endif()
  endif()
endfunction()
