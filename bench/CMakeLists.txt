# Benchmarks (not tests): Google Benchmark timings and a call driver for
# callgrind instruction counts (scripts/bench.sh).
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE benchmark::benchmark Eigen3::Eigen kedyn_five_bar kedyn_five_bar_baked)
target_include_directories(bench_kernels PRIVATE ${CMAKE_SOURCE_DIR}/tests/physics)
target_compile_options(bench_kernels PRIVATE -O2 -Wall -Wextra)
set_target_properties(bench_kernels PROPERTIES CXX_STANDARD 17)
