# Install kedyn into a temporary prefix, then configure, build and run the
# downstream project of tests/downstream against it with find_package(kedyn).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
# tests/downstream is C++; tests/downstream_c is declared project(x C).
foreach(project downstream downstream_c)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC}/tests/${project} -B ${WORK}/${project}
                          -DCMAKE_PREFIX_PATH=${WORK}/prefix -DROBOT=${SRC}/robots/five_bar.yaml
                          -DKEDYN_SRC=${SRC}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${project}: configure failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/${project} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${project}: build failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${WORK}/${project}/${project} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${project}: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${project}: the kernel failed: ${out}")
  endif()
endforeach()
