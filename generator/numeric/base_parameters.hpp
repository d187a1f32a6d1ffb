// The base parameters (docs/identification.md): the columns of the regressor
// Y that are independent, and how each dependent column regroups into them.
// Y is stacked over random consistent states near home: (a fixed seed; the
// result does not depend on it), its columns taken in the order of the
// dynamic parameters: a column whose norm is below base_zero_column of the
// largest is not identifiable; one whose component outside the span of the
// columns kept before it is below base_dependence of its norm is a
// combination of them, Y_j = sum_i C_ij Y_i, and
//   beta_i = pi_i + sum_j C_ij pi_j,   Gamma = Y pi = Yb beta,
// with Yb the kept columns. The coefficients C depend on the geometry at the
// parameters' defaults.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "derive/derivation.hpp"
#include "slp/slp.hpp"

namespace kedyn {

inline constexpr double base_zero_column = 1e-9;
inline constexpr double base_dependence = 1e-8;
inline constexpr std::uint64_t base_seed = 20261215;
inline constexpr int base_states = 40;

struct BaseParameter {
  std::string name;    // the kept parameter's name, with R appended when others regroup into it
  size_t column = 0;   // its column of Y (index of the dynamic parameter)
  std::vector<std::pair<size_t, double>> combination;  // (dynamic parameter, coefficient), the kept one first
};

struct BaseParameters {
  std::vector<BaseParameter> list;
  std::vector<size_t> unidentifiable;  // dynamic parameters with a zero column
  // The margins of the decisions: the smallest relative residual among the
  // kept columns and the largest among the regrouped ones.
  double smallest_kept = 0, largest_regrouped = 0;
  int states = 0;                      // consistent states stacked
  std::vector<size_t> columns() const;
};

// `regressor` and `from_pose` are the kernel's programs, `d` the regressor's
// derivation (d.pi). Throws FrontEndUnavailable when no consistent state is
// found near home: (or the robot file has none).
BaseParameters base_parameters(const Derivation& d, const Slp& regressor, const Slp& from_pose,
                               std::uint64_t seed = base_seed);

}  // namespace kedyn
