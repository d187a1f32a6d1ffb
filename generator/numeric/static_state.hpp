// Numeric evaluation of a derived robot at a pose: the model's expressions
// at the parameters' defaults, and a consistent static state of every leg
// (closed-form inverse kinematics of the supported leg structures, in the
// working mode of home: branches). Used by the home check, the plot and the
// LU's static pivot order.
#pragma once

#include <array>
#include <string>

#include "derive/derivation.hpp"
#include "model/at_defaults.hpp"
#include "slp/interpret.hpp"

namespace kedyn {

// Q R, Q the rotation by `angle` about the unit `axis` (Rodrigues; the
// generator may use trigonometry, kernels never do).
std::array<std::array<double, 3>, 3> rotated(const std::array<double, 3>& axis, double angle,
                                             const std::array<std::array<double, 3>, 3>& R);

// A consistent static state (zero rates) for a platform pose (E for a point
// platform; a nacelle's pose is p and x = R x_home, R a turn about its
// axis), default parameters; false with `why` and the leg's index when a
// leg cannot reach its tip.
bool static_state_at(const Derivation& d, const std::array<double, 3>& p,
                     const std::array<std::array<double, 3>, 3>& R, NumericInputs& in, std::string& why,
                     int& failed_leg);

}  // namespace kedyn
