# A C project that uses an installed kedyn: project(x C) is enough, the
# package enables CXX for the kernel itself.
cmake_minimum_required(VERSION 3.20)
project(kedyn_downstream_c C)
find_package(kedyn REQUIRED)
kedyn_generate(TARGET five_bar_kernel ROBOT ${ROBOT})
add_executable(downstream_c ${KEDYN_SRC}/tests/c_consumer/five_bar_statics.c)
set_target_properties(downstream_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(downstream_c PRIVATE five_bar_kernel m)
