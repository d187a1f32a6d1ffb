#include "slp/cpp_literal.hpp"

#include <fmt/format.h>

namespace kedyn {

std::string cpp_double(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace kedyn
