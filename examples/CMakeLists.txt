# kedyn examples.
#
# In the kedyn tree (add_subdirectory(examples), option KEDYN_BUILD_EXAMPLES)
# they link the kernel the top-level build regenerates, target kedyn_five_bar.
# On their own, against an installed kedyn:
#   cmake -S examples -B ex-build -DCMAKE_PREFIX_PATH=<kedyn prefix>
# they generate that kernel themselves with kedyn_generate().
cmake_minimum_required(VERSION 3.20)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(kedyn_examples LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(kedyn REQUIRED)
  set(KEDYN_FIVE_BAR_ROBOT ${CMAKE_CURRENT_SOURCE_DIR}/../robots/five_bar.yaml
      CACHE FILEPATH "Robot file of the five-bar kernel")
  kedyn_generate(TARGET kedyn_five_bar ROBOT ${KEDYN_FIVE_BAR_ROBOT})
  set(kedyn_examples_in_tree OFF)
else()
  set(kedyn_examples_in_tree ON)
endif()

add_executable(computed_torque_five_bar computed_torque_five_bar.cpp)
target_link_libraries(computed_torque_five_bar PRIVATE kedyn_five_bar)
set_target_properties(computed_torque_five_bar PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
target_compile_options(computed_torque_five_bar PRIVATE -Wall -Wextra -Werror)

add_executable(identify_five_bar identify_five_bar.cpp)
target_link_libraries(identify_five_bar PRIVATE kedyn_five_bar)
set_target_properties(identify_five_bar PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                      CXX_EXTENSIONS OFF)
target_compile_options(identify_five_bar PRIVATE -Wall -Wextra -Werror)

if(kedyn_examples_in_tree AND KEDYN_BUILD_TESTS)
  add_test(NAME "example: computed torque five-bar"
           COMMAND computed_torque_five_bar --duration 0.5)
  set_tests_properties("example: computed torque five-bar" PROPERTIES LABELS example TIMEOUT 60)
  # simulate -> kedyn identify -> predict (identify_five_bar.cmake); fails
  # unless the identified model predicts the true torques well
  add_test(NAME "example: identify five-bar"
           COMMAND ${CMAKE_COMMAND} -DKEDYN=$<TARGET_FILE:kedyn> -DEXE=$<TARGET_FILE:identify_five_bar>
                   -DROBOT=${CMAKE_SOURCE_DIR}/robots/five_bar.yaml
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/identify_five_bar.out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/identify_five_bar.cmake)
  set_tests_properties("example: identify five-bar" PROPERTIES LABELS example TIMEOUT 120)
endif()
