// Output must not depend on GiNaC's symbol serial numbers (its operand
// order follows them): regenerate after creating dummy symbols and require
// byte-identical kernels and reports. The emitted text is real-time safe.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <regex>

#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

std::string all_outputs(const std::string& robot, bool bake, size_t dummies) {
  std::vector<GiNaC::symbol> shift;
  for (size_t i = 0; i < dummies; ++i) shift.emplace_back("dummy");
  const Model m = read_robot_text(robot_text(robot), robot + ".yaml");
  GenerateOptions o;
  o.bake = bake;
  const Generated g = generate(m, o, robot + ".yaml");
  return g.kernel.header + g.kernel.source + g.report_json + g.report_md;
}

}  // namespace

TEST_CASE("regeneration is byte-identical whatever the symbol serials") {
  for (const char* robot : {"five_bar"}) {
    for (bool bake : {false, true}) {
      const std::string reference = all_outputs(robot, bake, 0);
      for (size_t dummies : {1u, 7u, 1000u, 4099u}) CHECK(all_outputs(robot, bake, dummies) == reference);
    }
  }
}

TEST_CASE("emitted code uses only the standard library, no heap, no exceptions, no trigonometry") {
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  const Generated g = generate(m, {}, "five_bar.yaml");
  std::string code = g.kernel.header + g.kernel.source;
  // The one exception: from_joints' joint points take cos and sin of the joint
  // angles (an encoder's reading is an angle), once per call, outside Newton.
  const size_t points = code.find("static Status fj_joint_points(");
  REQUIRE(points != std::string::npos);
  const size_t points_end = code.find("\n}\n", points);
  const std::string joint_points = code.substr(points, points_end - points);
  CHECK(std::regex_search(joint_points, std::regex(R"(std::cos\(q_p1\))")));
  code.erase(points, points_end - points);
  for (const char* banned : {R"(\bnew\b)", R"(\bmalloc\b)", R"(\bthrow\b)", R"(\btry\b)", R"(std::vector)",
                             R"(printf)", R"(iostream)", R"(\b(a?sin|a?cos|a?tan|atan2|exp|log|pow)\s*\()",
                             R"(\bstatic\s+double\b)", R"(\bthread_local\b)"}) {
    INFO(banned);
    CHECK_FALSE(std::regex_search(code, std::regex(banned)));
  }
  const std::regex include(R"(#include <([^>]+)>)");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), include); it != std::sregex_iterator(); ++it)
    CHECK((*it)[1] == "cmath");
  CHECK(code.find("noexcept") != std::string::npos);
}
