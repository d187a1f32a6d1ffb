// Operation counts of an SLP, by stage (docs/report.md): subtraction counts
// as add, negation is free, x*x is one mul, division is div; sign() is a
// function call (fn), a status check one comparison (cmp), safe_div a div
// and a cmp. Counted on the program, never on emitted text.
#pragma once

#include <array>
#include <string>

#include "slp/slp.hpp"

namespace kedyn {

struct OpCount {
  int add = 0, mul = 0, div = 0, sqrt = 0, fn = 0, cmp = 0;
  int trig = 0;  // cos, sin: from_joints' joint points only
  int arithmetic() const { return add + mul + div + sqrt; }
  OpCount& operator+=(const OpCount& o);
};

struct OpReport {
  OpCount total;
  std::array<OpCount, n_stages> stages{};
};

OpReport count_ops(const Slp& p);

}  // namespace kedyn
