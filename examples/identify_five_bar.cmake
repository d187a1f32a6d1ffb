# The identification example's whole chain, for ctest and by hand:
#   cmake -DKEDYN=<kedyn> -DEXE=<identify_five_bar> -DROBOT=<robots/five_bar.yaml> -DDIR=<output dir>
#         -P identify_five_bar.cmake
# 1. identify_five_bar simulate DIR  (DIR/identify_data.csv, DIR/identify_check.csv)
# 2. kedyn identify ROBOT DIR/identify_data.csv --validate DIR/identify_check.csv -o DIR/result.json
# 3. identify_five_bar predict DIR   (prints the RMS errors, writes DIR/identify_prediction.svg)
# It fails if a step fails; predict fails unless the identified model's RMS
# error is below 1/3 of the file model's and below 2 % of the RMS torque on
# both motors (and this script checks its PASS line).
cmake_minimum_required(VERSION 3.20)

foreach(var KEDYN EXE ROBOT DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "identify_five_bar.cmake: -D${var}=... is required (KEDYN, EXE, ROBOT, DIR)")
  endif()
endforeach()

# remove only this chain's own files, never the directory (it may hold others)
set(outputs identify_data.csv identify_check.csv result.json identify_prediction.svg)
foreach(f ${outputs})
  file(REMOVE "${DIR}/${f}")
endforeach()
file(MAKE_DIRECTORY "${DIR}")

function(run_step name)
  string(JOIN " " cmdline ${ARGN})
  message(STATUS "identify five-bar: ${cmdline}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "identify five-bar: ${name} failed (exit ${rc})")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step(simulate "${EXE}" simulate "${DIR}")
run_step("kedyn identify" "${KEDYN}" identify "${ROBOT}" "${DIR}/identify_data.csv"
         --validate "${DIR}/identify_check.csv" -o "${DIR}/result.json")
run_step(predict "${EXE}" predict "${DIR}")
if(NOT step_output MATCHES "\nPASS: ")
  message(FATAL_ERROR "identify five-bar: predict did not report PASS")
endif()
foreach(f ${outputs})
  if(NOT EXISTS "${DIR}/${f}")
    message(FATAL_ERROR "identify five-bar: ${DIR}/${f} was not written")
  endif()
endforeach()
message(STATUS "identify five-bar: passed; files in ${DIR}")
