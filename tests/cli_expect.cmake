# expect_exit(CODE COMMAND...): run COMMAND, fail unless it exits with CODE;
# its stdout and stderr are left in last_out and last_err. Included by the CLI
# tests (cli_test.cmake, cli_determinism.cmake).
function(expect_exit code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${code})
    message(FATAL_ERROR "expected exit ${code}, got ${rc}: ${ARGN}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
