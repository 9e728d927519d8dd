# Every test a demo gets, whoever wrote it: gltexlab_add_demo_tests(DEMO GOLDEN_DIR FIXTURE)
#   unit.link_order.DEMO                OSMesa bound before any libGL/libOpenGL
#   snapshot.DEMO.BACKEND.DRIVER        every variant inside the reference's bounds and its golden
#   snapshot.DEMO.egl_equals_osmesa.*   both backends, same driver: byte-identical renders
#   snapshot.DEMO.mutations.DRIVER      every one-option change drawn in GL must fail
#   snapshot.DEMO.token_swaps           every one-token change in its GL calls must fail
#   unit.cli.DEMO                       bad command lines get one clear line
#   window.DEMO                         a real window reacts to every key as headless says
#   snapshot.DEMO.determinism           the same bytes over runs and thread counts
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
    bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:${demo}> ${out}/window-${demo})
  set_tests_properties(window.${demo} PROPERTIES LABELS window RESOURCE_LOCK xvfb)
endfunction()
