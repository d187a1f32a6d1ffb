// Expressions that used to crash or hang the generator (found by fuzz/):
// each is now a located robot-file error. The inputs are fuzz/reproducers/.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <filesystem>

#include "model/error.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

std::string outcome(const std::string& path) {
  try {
    const Model m = read_robot_file(path);
    generate(m, {}, "x");
  } catch (const RobotFileError& e) {
    return e.formatted().substr(e.formatted().find(": ") + 2);
  }
  return "ok";
}

}  // namespace

TEST_CASE("every fuzz reproducer is a clean error or a valid robot") {
  const std::string dir = std::string(KEDYN_SOURCE_DIR) + "/fuzz/reproducers/";
  CHECK(outcome(dir + "hang_huge_power.yaml") == "in '9^(9^9)': only integer powers up to 64 and sqrt are supported");
  CHECK(outcome(dir + "timeout_expand_power_of_parameter.yaml") ==
        "in '(m+1)^8000': only integer powers up to 64 and sqrt are supported");
  CHECK(outcome(dir + "kernel_inf_constant.yaml") ==
        "expression '1e300*1e300' overflows a double at the parameters' defaults");
  CHECK(outcome(dir + "logic_error_complex_at_defaults.yaml") ==
        "expression 'sqrt(m - 1)' is not a real number at the parameters' defaults");
  CHECK(outcome(dir + "logic_error_lower_unsupported_exponent.yaml") ==
        "in 'sqrt(sqrt(m))': only integer powers up to 64 and sqrt are supported");
  CHECK(outcome(dir + "pole_error_at_defaults.yaml") ==
        "cannot evaluate expression '1/(m - 0.1)': power::eval(): division by zero");
  CHECK(outcome(dir + "ub_inf_literal.yaml") == "in '1e999': 1e999 is out of the range of a double");
  // a slider along the plane normal made kappa zero at every configuration; the reader now rejects it
  CHECK(outcome(dir + "pole_error_slider_along_plane_normal.yaml") ==
        "under plane:, a fixed joint's direction must lie in the plane: its z component must be 0 (it is 1)");
  // A multi-line description is folded into one line of the kernel's comments.
  const Model m = read_robot_file(dir + "kernel_description_block_scalar.yaml");
  CHECK(m.description == "a five-bar");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    INFO(entry.path().string());
    CHECK_NOTHROW(outcome(entry.path().string()));
  }
}
