# Independent physics checks of the generated five-bar kernel (README, "How kernels are verified").
# The oracle (five_bar_model.hpp) shares no code with the generator.
#
# Used from the parent project after it defines the library target
# kedyn_five_bar (include path to five_bar_idm.hpp):
#     add_subdirectory(tests/physics)
# Configured on its own, only the oracle's self test is built.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(kedyn_physics_tests LANGUAGES CXX)
  enable_testing()
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
if(NOT TARGET Catch2::Catch2)
  find_package(Catch2 2 REQUIRED)
endif()

# One Catch2 main, compiled once and linked into every test executable.
add_library(kedyn_physics_catch_main OBJECT catch_main.cpp)
target_link_libraries(kedyn_physics_catch_main PUBLIC Catch2::Catch2)
target_compile_features(kedyn_physics_catch_main PUBLIC cxx_std_17)

# A table-driven suite (robot_table.hpp) over every bundled robot: one
# executable linking the seven kernels, one ctest per robot row
# (physics.<name>.<robot>, the Catch2 tag [<robot>]).
set(kedyn_physics_table_robots five_bar rrr3 delta orthoglide gough_stewart h4 quattro)
function(kedyn_physics_table_test name)
  add_executable(${name} ${name}.cpp)
  set(kernels)
  foreach(robot ${kedyn_physics_table_robots})
    list(APPEND kernels kedyn_${robot})
  endforeach()
  target_link_libraries(${name} PRIVATE kedyn_physics_catch_main Catch2::Catch2 Eigen3::Eigen ${kernels})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  foreach(robot ${kedyn_physics_table_robots})
    add_test(NAME physics.${name}.${robot} COMMAND ${name} "[${robot}]")
    set_tests_properties(physics.${name}.${robot} PROPERTIES TIMEOUT 60 LABELS physics)
  endforeach()
endfunction()

function(kedyn_physics_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kedyn_physics_catch_main Catch2::Catch2 Eigen3::Eigen ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_test(NAME physics.${name} COMMAND ${name})
  set_tests_properties(physics.${name} PROPERTIES TIMEOUT 60 LABELS physics)
endfunction()

# The oracle alone.
kedyn_physics_test(test_five_bar_reference_self)

# The generated kernel against the oracle.
if(TARGET kedyn_five_bar)
  kedyn_physics_test(test_five_bar_kernel_specific kedyn_five_bar)
  kedyn_physics_test(test_five_bar_static kedyn_five_bar)
  kedyn_physics_test(test_five_bar_fdm kedyn_five_bar)
  kedyn_physics_test(test_five_bar_singular_path kedyn_five_bar)
else()
  message(STATUS "tests/physics: target kedyn_five_bar not defined; only the oracle self test is built")
endif()

# Oracles of the other robots: one fragment per robot (<robot>.cmake).
file(GLOB kedyn_physics_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment ${kedyn_physics_fragments})
  include(${fragment})
endforeach()

# The external wrench and the Jacobian of every bundled robot: one table-driven
# suite over per-robot traits (wrench_robots.hpp), linking the seven kernels.
set(kedyn_physics_wrench_kernels kedyn_five_bar kedyn_rrr3 kedyn_delta kedyn_orthoglide kedyn_gough_stewart
    kedyn_h4 kedyn_quattro)
set(kedyn_physics_wrench_ok TRUE)
foreach(kernel ${kedyn_physics_wrench_kernels})
  if(NOT TARGET ${kernel})
    set(kedyn_physics_wrench_ok FALSE)
  endif()
endforeach()
if(kedyn_physics_wrench_ok)
  kedyn_physics_test(test_wrench_jacobian ${kedyn_physics_wrench_kernels})
  # from_pose against every oracle's state, over the same traits.
  kedyn_physics_test(test_from_pose_oracle ${kedyn_physics_wrench_kernels})
  # The shared checks, one row per robot (robot_table.hpp).
  kedyn_physics_table_test(test_power_balance)
  kedyn_physics_table_test(test_kernel_reference)
  kedyn_physics_table_test(test_alloc_free)
  kedyn_physics_table_test(test_static)
else()
  message(STATUS "tests/physics: not every bundled kernel target is defined; the table-driven suites are not built")
endif()
