# A C11 program uses the five-bar kernel through NAME_idm.h alone: the kernel
# compiles as C++17 with g++, the consumer as C11 with gcc and -Werror, and
# gcc links them with libm only (no libstdc++), with and without exceptions.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(kernel ${GEN}/five_bar)
foreach(flags "-fexceptions" "-fno-exceptions")
  execute_process(COMMAND g++ -std=c++17 -O2 -Wall -Wextra -Werror ${flags} -I${kernel} -c ${kernel}/five_bar_idm.cpp
                          -o ${WORK}/kernel.o RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "g++ ${flags} failed on the kernel:\n${err}")
  endif()
  execute_process(COMMAND gcc -std=c11 -O2 -Wall -Wextra -Werror -pedantic -I${kernel}
                          -c ${SRC}/tests/c_consumer/five_bar_statics.c -o ${WORK}/consumer.o
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gcc -std=c11 failed on the C consumer:\n${err}")
  endif()
  execute_process(COMMAND gcc ${WORK}/consumer.o ${WORK}/kernel.o -lm -o ${WORK}/consumer
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gcc could not link the kernel without libstdc++ (${flags}):\n${err}")
  endif()
  execute_process(COMMAND ${WORK}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${flags}: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the C consumer failed (${flags}): ${out}")
  endif()
endforeach()
