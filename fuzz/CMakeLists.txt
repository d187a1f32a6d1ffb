# libFuzzer target for the robot-file reader and the derivation behind it.
#
# Wired in by the top CMakeLists.txt:   if(KEDYN_FUZZ) add_subdirectory(fuzz) endif()
# (after add_subdirectory(generator)). Configure with clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DKEDYN_FUZZ=ON -DKEDYN_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target robot_reader_fuzz
# or simply run scripts/fuzz.sh.
#
# The generator library itself is instrumented here (coverage feedback for
# libFuzzer plus ASan/UBSan); its users get the sanitizer runtimes at link
# time, so the kedyn CLI and the tests still link in such a build tree.
# GiNaC, CLN, yaml-cpp and fmt are the system's, not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KEDYN_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++); "
                      "the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()
if(NOT TARGET kedyn_generator)
  message(FATAL_ERROR "fuzz/ must be added after generator/ (add_subdirectory(fuzz) after add_subdirectory(generator))")
endif()
if(KEDYN_SANITIZE)
  message(WARNING "KEDYN_FUZZ already builds the generator with ASan/UBSan; KEDYN_SANITIZE is redundant here")
endif()

set(KEDYN_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers for the fuzz build (besides fuzzer)")
# -UNDEBUG keeps assert()s of a release build type; _GLIBCXX_ASSERTIONS makes
# out-of-range operator[] on std containers a crash (no ABI change).
set(kedyn_fuzz_common -fno-omit-frame-pointer -fno-sanitize-recover=all -g -UNDEBUG -D_GLIBCXX_ASSERTIONS)

target_compile_options(kedyn_generator PRIVATE
  -fsanitize=fuzzer-no-link,${KEDYN_FUZZ_SANITIZERS} ${kedyn_fuzz_common})
target_link_options(kedyn_generator INTERFACE -fsanitize=${KEDYN_FUZZ_SANITIZERS})
# Compiled into each executable that links the generator (a static library
# would drop an unreferenced object): detect_leaks=0 by default.
target_sources(kedyn_generator INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_defaults.cpp)

add_executable(robot_reader_fuzz robot_reader_fuzz.cpp)
target_link_libraries(robot_reader_fuzz PRIVATE kedyn_generator)
target_compile_options(robot_reader_fuzz PRIVATE
  -fsanitize=fuzzer,${KEDYN_FUZZ_SANITIZERS} ${kedyn_fuzz_common} -Wall -Wextra)
target_link_options(robot_reader_fuzz PRIVATE -fsanitize=fuzzer,${KEDYN_FUZZ_SANITIZERS})
