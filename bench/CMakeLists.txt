# Benchmarks (not tests): Google Benchmark timings and a call driver for
# callgrind instruction counts (scripts/bench.sh), for every bundled robot:
# run-time kernel, --bake kernel, prepared kernel (prepare() once, then the
# prepared idm), the Eigen reference or oracle of tests/physics, the
# planner path (from_pose + kernel) and the encoder paths (from_joints +
# kernel, and the five-bar's hand-written forward kinematics + kernel).
# No optimisation flag of its own: the bench and the kernel libraries are
# compiled with the same flags (those of CMAKE_BUILD_TYPE; Release in
# scripts/bench.sh), so kernel and reference are compared like for like.
set(KEDYN_BENCH_ROBOTS five_bar rrr3 delta orthoglide gough_stewart h4 quattro delta4)
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE benchmark::benchmark Eigen3::Eigen)
foreach(robot ${KEDYN_BENCH_ROBOTS})
  target_link_libraries(bench_kernels PRIVATE kedyn_${robot} kedyn_${robot}_baked)
endforeach()
target_include_directories(bench_kernels PRIVATE ${CMAKE_SOURCE_DIR}/tests/physics)
target_compile_options(bench_kernels PRIVATE -Wall -Wextra)
set_target_properties(bench_kernels PROPERTIES CXX_STANDARD 17)
