# kedyn_add_kernel(NAME ROBOT_FILE [BAKE]): regenerate the kernel of one robot
# file into ${KEDYN_GENERATED_DIR}/NAME with the freshly built generator, and
# wrap it in a static library target kedyn_NAME (kernels are C++17 and
# warning-free). BAKE folds the parameters in (target kedyn_NAME_baked).
function(kedyn_add_kernel name robot_file)
  cmake_parse_arguments(ARG "BAKE" "" "" ${ARGN})
  set(flags)
  if(ARG_BAKE)
    set(flags --bake --name ${name}_baked)
    set(name ${name}_baked)
  endif()
  set(out ${KEDYN_GENERATED_DIR}/${name})
  set(outputs ${out}/${name}_idm.hpp ${out}/${name}_idm.h ${out}/${name}_idm.cpp
              ${out}/${name}.report.json ${out}/${name}.report.md)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND kedyn generate ${robot_file} -o ${out} ${flags}
    DEPENDS kedyn ${robot_file}
    COMMENT "kedyn: generating ${name}"
    VERBATIM)
  add_library(kedyn_${name} STATIC ${out}/${name}_idm.cpp)
  target_include_directories(kedyn_${name} PUBLIC ${out})
  set_target_properties(kedyn_${name} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF
                        POSITION_INDEPENDENT_CODE ON)
  # -pedantic as well: the g++ build of these libraries is the g++ -fexceptions
  # case of the kernels' compile test (tests/compile_kernels.cmake).
  target_compile_options(kedyn_${name} PRIVATE -Wall -Wextra -Werror -pedantic)
endfunction()
