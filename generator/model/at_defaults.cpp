#include "model/at_defaults.hpp"

#include "model/exact.hpp"

namespace kedyn {

AtDefaults::AtDefaults(const Model& m) {
  for (const auto& prm : m.parameters) defaults[prm.symbol] = exact_from_double(prm.value);
}

double AtDefaults::operator()(const ex& e) const { return to_double(e.subs(defaults)); }

}  // namespace kedyn
