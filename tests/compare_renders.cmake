# Every PNG in DIR_A has a byte-identical twin in DIR_B (same pixels, same encoder).
# cmake -DDIR_A=... -DDIR_B=... -P compare_renders.cmake
file(GLOB images RELATIVE "${DIR_A}" "${DIR_A}/*.png")
list(FILTER images EXCLUDE REGEX "\\.(diff|mask)\\.png$")
list(LENGTH images count)
if(count EQUAL 0)
  message(FATAL_ERROR "no renders in ${DIR_A}")
endif()
foreach(image IN LISTS images)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${DIR_A}/${image}" "${DIR_B}/${image}"
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${image}: ${DIR_A} and ${DIR_B} differ (or it is missing)")
  endif()
endforeach()
message(STATUS "${count} renders byte-identical between ${DIR_A} and ${DIR_B}")
