// The one Catch2 v2 main of the test executables in tests/ (tests/CMakeLists.txt,
// kedyn_catch_main): compiled once instead of once per executable.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
