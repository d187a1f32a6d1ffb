#include "derive/derivation.hpp"

namespace kedyn {

std::unique_ptr<Derivation> derive(const Model& m) {
  auto d = std::make_unique<Derivation>(m);
  derive_kinematics(*d);
  derive_constraints(*d);
  derive_forces(*d);
  derive_dynamic_coordinates(*d);
  derive_solve(*d);
  derive_state_residuals(*d);
  return d;
}

}  // namespace kedyn
