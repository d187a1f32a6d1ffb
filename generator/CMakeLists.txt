set(KEDYN_TEMPLATE_DIR ${CMAKE_SOURCE_DIR}/templates)
set(KEDYN_TEMPLATE_HEADER ${CMAKE_CURRENT_BINARY_DIR}/emit/templates.inc)
include(${CMAKE_CURRENT_SOURCE_DIR}/emit/templates.cmake)

add_library(kedyn_generator STATIC
  model/exact.cpp
  model/expression.cpp
  model/read_robot.cpp
  model/at_defaults.cpp
  derive/functions.cpp
  derive/layout.cpp
  derive/stage_program.cpp
  derive/recollect.cpp
  derive/kinematics.cpp
  derive/cardan.cpp
  derive/constraints.cpp
  derive/forces.cpp
  derive/dynamic_coordinates.cpp
  derive/solve.cpp
  derive/state_residuals.cpp
  derive/accelerations.cpp
  derive/jacobian.cpp
  derive/from_pose.cpp
  derive/from_joints.cpp
  derive/derivation.cpp
  derive/dynamic_parameters.cpp
  derive/evaluate.cpp
  slp/interpret.cpp
  slp/finite_check.cpp
  slp/slp.cpp
  slp/lower.cpp
  slp/lu_solve.cpp
  numeric/static_state.cpp
  numeric/base_parameters.cpp
  numeric/from_joints_twin.cpp
  opt/dead_code.cpp
  opt/reassociate.cpp
  opt/static_pivot_lu.cpp
  opt/hoist_parameters.cpp
  opt/select_columns.cpp
  report/op_count.cpp
  report/report.cpp
  emit/emit_cpp.cpp
  emit/lu_source.cpp
  emit/from_joints_source.cpp
  check/home_check.cpp
  check/sample_trajectory.cpp
  check/plot_svg.cpp
  identify/samples_csv.cpp
  identify/least_squares.cpp
  identify/identify.cpp
  identify/problem_from_kernel.cpp
  kernel_functions.cpp
  pipeline.cpp)
target_include_directories(kedyn_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(kedyn_generator PUBLIC PkgConfig::GINAC fmt::fmt yaml-cpp)
# identify/least_squares.cpp only: no public header of the library uses Eigen
target_link_libraries(kedyn_generator PRIVATE Eigen3::Eigen)
target_compile_definitions(kedyn_generator PRIVATE KEDYN_VERSION="${PROJECT_VERSION}")
target_compile_options(kedyn_generator PRIVATE -Wall -Wextra)

add_executable(kedyn cli/main.cpp)
target_link_libraries(kedyn PRIVATE kedyn_generator)
target_compile_options(kedyn PRIVATE -Wall -Wextra)
install(TARGETS kedyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
