// Provisional: the regressor and base parameters are derived on another
// branch, which replaces this file with the real construction.
#include <stdexcept>

#include "identify/identify.hpp"

namespace kedyn {

IdentifyProblem identify_problem(const Generated&) {
  throw std::runtime_error("identification needs the regressor (not generated yet)");
}

}  // namespace kedyn
