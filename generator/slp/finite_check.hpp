// How a function with a status keeps every NaN and infinity of its inputs
// from reaching its outputs with ok (docs/kernel-api.md, "Singular
// configurations and invalid input"). IEEE arithmetic carries a non-finite
// value through +, -, x, sqrt and a division's numerator (inf - inf, 0 x inf
// and inf / inf are NaN), but not through a division's denominator (x / inf
// = 0), a sign or a comparison. So instead of testing every input before
// anything else, the kernel tests the sum of its results, plus the few
// inputs that reach no result along such a path, before it writes anything:
// a non-finite input makes that sum non-finite. A failing singularity check
// tests every input first, so that a NaN still reads invalid_input there.
// A solve by the kernel's LU with a fast path (opt/static_pivot_lu) tests
// the fast path's results; its fallback, the pivoted LU, tests the entries
// of A and b before it (a pivot of inf would hide an input's infinity as a
// zero) and its solution after it.
#pragma once

#include <vector>

#include "slp/slp.hpp"

namespace kedyn {

struct FiniteCheck {
  enum class Mode { none, inputs, results } mode = Mode::none;
  // inputs: every input node the function reads (the old up-front test), in node order.
  // results: the result nodes (no constants) and the input nodes that reach none, summed at the end.
  std::vector<int> terms;
  std::vector<int> all_inputs;  // the failure path's test (results mode), in node order
  // results mode with the LU's fast path: A's and b's entries (no constants)
  // and the inputs that reach none of them, tested before the pivoted LU.
  std::vector<int> fallback_terms;
};

// The cheaper of the two tests for p (finite_inputs set); programs that
// end in the kernel's pivoted LU alone test their inputs up front.
FiniteCheck plan_finite_check(const Slp& p);

}  // namespace kedyn
