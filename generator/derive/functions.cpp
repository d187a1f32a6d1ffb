#include "derive/functions.hpp"

namespace kedyn {

using namespace GiNaC;

namespace {
ex kd_sign_eval(const ex& x) {
  if (is_exactly_a<numeric>(x)) return ex_to<numeric>(x).csgn();
  return kd_sign(x).hold();
}
ex kd_safe_div_eval(const ex& a, const ex& n) {
  if (a.is_zero()) return 0;
  if (is_exactly_a<numeric>(a) && is_exactly_a<numeric>(n)) return n.is_zero() ? ex(0) : a / n;
  return kd_safe_div(a, n).hold();
}
}  // namespace

REGISTER_FUNCTION(kd_sign, eval_func(kd_sign_eval))
REGISTER_FUNCTION(kd_safe_div, eval_func(kd_safe_div_eval))

}  // namespace kedyn
