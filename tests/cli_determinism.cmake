# Separate processes (each with its own address-space layout, which GiNaC's
# internal order depends on) emit byte-identical files: RUNS processes
# generate ROBOT (robots/ROBOT.yaml) and their kernels must be equal. With
# RUNS=1 (the ASan/UBSan build: generating is 10x slower there, and the
# address-space layouts the sanitizers make are the point) the one kernel is
# compared with the checked-in generated/ROBOT, the other process.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
if(NOT RUNS GREATER 0)
  message(FATAL_ERROR "RUNS must be a positive number, not '${RUNS}'")
endif()
set(robot_file ${SRC}/robots/${ROBOT}.yaml)
set(hashes)
foreach(run RANGE 1 ${RUNS})
  expect_exit(0 ${KEDYN} generate ${robot_file} -o ${WORK}/runs${run})
  file(SHA256 ${WORK}/runs${run}/${ROBOT}_idm.cpp hash)
  list(APPEND hashes ${hash})
endforeach()
if(RUNS EQUAL 1)
  file(SHA256 ${SRC}/generated/${ROBOT}/${ROBOT}_idm.cpp hash)
  list(APPEND hashes ${hash})
endif()
list(REMOVE_DUPLICATES hashes)
list(LENGTH hashes n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "${ROBOT}: regeneration differs between processes")
endif()
