cmake_minimum_required(VERSION 3.20)
project(kedyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(KEDYN_BUILD_TESTS "Build the test suite" ON)
option(KEDYN_SANITIZE "Build kernels, reader and reference tests with ASan/UBSan" OFF)

if(KEDYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)

add_subdirectory(generator)

option(KEDYN_FUZZ "Build the libFuzzer target of the robot-file reader (clang)" OFF)
if(KEDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

# The CMake package: find_package(kedyn) and kedyn_generate() downstream.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(KEDYN_INSTALL_BINDIR ${CMAKE_INSTALL_BINDIR})
set(KEDYN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kedyn)
configure_package_config_file(cmake/kedynConfig.cmake.in ${CMAKE_BINARY_DIR}/kedynConfig.cmake
                              INSTALL_DESTINATION ${KEDYN_CMAKE_DIR} PATH_VARS KEDYN_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/kedynConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/kedynConfig.cmake ${CMAKE_BINARY_DIR}/kedynConfigVersion.cmake
        DESTINATION ${KEDYN_CMAKE_DIR})

# Every bundled robot is regenerated into the build tree; the tests link these
# copies and a test diffs them against the checked-in generated/.
file(GLOB KEDYN_ROBOT_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/robots/*.yaml)
set(KEDYN_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
include(cmake/KedynKernels.cmake)
foreach(robot_file ${KEDYN_ROBOT_FILES})
  get_filename_component(robot ${robot_file} NAME_WE)
  kedyn_add_kernel(${robot} ${robot_file})
  kedyn_add_kernel(${robot} ${robot_file} BAKE)
endforeach()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

if(KEDYN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 REQUIRED)
  add_subdirectory(tests)
endif()

option(KEDYN_BUILD_EXAMPLES "Build the examples (examples/)" ON)
if(KEDYN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# scripts/test.sh runs part of the suite again under ASan and UBSan (its
# `ctest -R` list); this target builds only what that part runs.
if(KEDYN_BUILD_TESTS)
  add_custom_target(kedyn_sanitized_tests)
  add_dependencies(kedyn_sanitized_tests kedyn test_reader test_slp test_identify test_invalid_input test_from_pose test_from_joints
                  test_no_alloc)
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/physics/CMakeLists.txt)
    get_property(kedyn_physics_targets DIRECTORY tests/physics PROPERTY BUILDSYSTEM_TARGETS)
    add_dependencies(kedyn_sanitized_tests ${kedyn_physics_targets})
  endif()
  foreach(example computed_torque_five_bar identify_five_bar)
    if(TARGET ${example})
      add_dependencies(kedyn_sanitized_tests ${example})
    endif()
  endforeach()
endif()
