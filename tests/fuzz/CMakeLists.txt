# Fuzz targets for the PNG reader and the command-line parser. Every stored input (seeds and
# the crashers fuzzing found) is replayed by a plain executable in the normal build; the
# libFuzzer executables themselves only with -DGLTEXLAB_FUZZ=ON and clang (preset "fuzz").
option(GLTEXLAB_FUZZ "Build the libFuzzer targets fuzz_png and fuzz_cli (needs clang)" OFF)

set(common ${PROJECT_SOURCE_DIR}/common)
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# The code under test is compiled into each target (not the project's libraries), so the
# fuzz build instruments it without building the reference with clang.
function(gltexlab_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${common} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE GT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference_images")
  target_compile_options(${name} PRIVATE ${GLTEXLAB_WARNINGS})
  target_link_libraries(${name} PRIVATE OpenImageIO::OpenImageIO)
endfunction()

set(png_sources fuzz_png.cpp ${common}/image.cpp)
set(cli_sources fuzz_cli.cpp ${common}/cli.cpp ${common}/variants.cpp)

gltexlab_fuzz_target(fuzz_png_replay replay_main.cpp ${png_sources})
gltexlab_fuzz_target(fuzz_cli_replay replay_main.cpp ${cli_sources})
add_test(NAME unit.fuzz_replay.png COMMAND fuzz_png_replay ${corpus}/png
  ${CMAKE_CURRENT_SOURCE_DIR}/../data/png)
add_test(NAME unit.fuzz_replay.cli COMMAND fuzz_cli_replay ${corpus}/cli)
set_tests_properties(unit.fuzz_replay.png unit.fuzz_replay.cli PROPERTIES LABELS unit)

if(GLTEXLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLTEXLAB_FUZZ needs clang for libFuzzer (cmake --preset fuzz)")
  endif()
  foreach(target png cli)
    gltexlab_fuzz_target(fuzz_${target} ${${target}_sources})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined
      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
