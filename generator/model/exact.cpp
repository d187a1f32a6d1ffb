#include "model/exact.hpp"

#include <cmath>
#include <stdexcept>

namespace kedyn {

GiNaC::numeric exact_from_double(double v) {
  if (v == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(v, &exponent);      // v = mantissa * 2^exponent
  const auto integer = static_cast<long long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(integer) * GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(2), exponent - 53));
}

double to_double(const GiNaC::ex& constant) {
  GiNaC::ex e = constant;
  if (!GiNaC::is_a<GiNaC::numeric>(e)) e = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(e)) throw std::logic_error("to_double: not a constant");
  const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
  if (!n.is_real()) throw std::logic_error("to_double: complex constant");
  return n.to_double();
}

bool has_symbols(const GiNaC::ex& e) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
  return false;
}

}  // namespace kedyn
