// Reassociation of sums and products. Each tree of single-use +, -, x and
// negations is read as a sum of terms, coefficient x factors, where a
// coefficient is a constant times parameter-only values (free where they
// are prepared or baked; see opt/hoist_parameters), and rebuilt so that
//   * a term's constants and parameters gather into one coefficient
//     (x mp lp^2 / 12 is one multiplication, c17 x, not three),
//   * a coefficient that every term of a sum carries is taken out of the
//     sum (lp x F + lp y t9 = lp (x F + y t9)) and joins the coefficient
//     outside it,
//   * a coefficient goes into a sum whose terms all carry one already
//     (0.5 (2 lp a + lp mp b) = lp a + (0.5 lp mp) b),
//   * a coefficient multiplies first the factor it shares with other
//     terms, so that the product is built once (2 dd xd_x, 2 dd xd_y,
//     2 dd xd_z: one 2 dd).
// Shared values (used more than once) stay as they are: the pass never
// duplicates work, and never cancels or combines terms, so every input
// still reaches the results it reached (slp/finite_check relies on that).
#pragma once

#include "derive/layout.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// parameters_free: parameter-only values count as coefficients (the
// functions with prepared parameters); else only constants do.
Slp reassociate(const Slp& p, const Layout& layout, bool parameters_free);

}  // namespace kedyn
