# A project that uses an installed kedyn the way a robotics engineer would.
cmake_minimum_required(VERSION 3.20)
project(kedyn_downstream LANGUAGES CXX)
find_package(kedyn REQUIRED)
kedyn_generate(TARGET five_bar_kernel ROBOT ${ROBOT})
kedyn_generate(TARGET five_bar_baked_kernel ROBOT ${ROBOT} BAKE)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE five_bar_kernel five_bar_baked_kernel)
