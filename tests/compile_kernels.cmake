# The generated kernels of one robot (ROBOT: ${GEN}/ROBOT and its --bake
# variant ${GEN}/ROBOT_baked) compile as C++17 with -Wall -Wextra -Werror
# -pedantic under g++ and clang++, with and without exceptions (real-time
# builds disable them). One ctest per robot (tests/CMakeLists.txt), so that
# ctest -j runs them beside the other tests.
#
# The four cases, and where each is compiled:
#   g++     -fexceptions     the build itself: the kedyn_ROBOT and kedyn_ROBOT_baked
#                            libraries (cmake/KedynKernels.cmake) are these very
#                            files with -Wall -Wextra -Werror -pedantic, at the
#                            build type's optimisation (-O3 in CI's Release build)
#   g++     -fno-exceptions  here, -O2 -c (g++ warns from its optimisers too)
#   clang++ -fno-exceptions  here, -O2 -c
#   clang++ -fexceptions     here, -fsyntax-only: clang++ emits its -Wall -Wextra
#                            -pedantic diagnostics from the front end, which
#                            -fsyntax-only runs in full; the -O2 code generation
#                            is the -fno-exceptions case's
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(GLOB sources ${GEN}/${ROBOT}/*_idm.cpp ${GEN}/${ROBOT}_baked/*_idm.cpp)
if(NOT sources)
  message(FATAL_ERROR "no generated kernels of ${ROBOT} under ${GEN}")
endif()

function(compile cxx src)
  get_filename_component(dir ${src} DIRECTORY)
  execute_process(COMMAND ${cxx} -std=c++17 -Wall -Wextra -Werror -pedantic ${ARGN} -I${dir} ${src}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " flags "${ARGN}")
    message(FATAL_ERROR "${cxx} ${flags} failed on ${src}:\n${err}")
  endif()
endfunction()

foreach(cxx g++ clang++)
  find_program(compiler_${cxx} ${cxx})
  if(NOT compiler_${cxx})
    message(FATAL_ERROR "${cxx} not found")
  endif()
endforeach()
foreach(src ${sources})
  get_filename_component(stem ${src} NAME_WE)
  compile(${compiler_g++} ${src} -fno-exceptions -O2 -c -o ${WORK}/${stem}.o)
  compile(${compiler_clang++} ${src} -fno-exceptions -O2 -c -o ${WORK}/${stem}.o)
  compile(${compiler_clang++} ${src} -fexceptions -fsyntax-only)
endforeach()
