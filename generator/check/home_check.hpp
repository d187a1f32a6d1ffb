// Numerical self-check of a derived robot at its home pose and at seeded
// random poses near it (docs/robot-file.md, "home"): every leg must close
// (inverse kinematics of the supported leg structures), and the kernel's
// program must return ok there: no leg singularity, and A of full rank,
// i.e. the actuators determine the motion. Failures are RobotFileErrors:
// one about a single leg (it does not close, it is singular) is located at
// that leg's entry (its name:), every other one at the home: key.
#pragma once

#include <string>
#include <vector>

#include "derive/derivation.hpp"
#include "numeric/static_state.hpp"
#include "slp/interpret.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct HomeCheck {
  int poses = 0;  // poses checked (home first)
};

// How far the near-home poses go, scaled to the robot: each in-plane
// coordinate of p moves by up to `step`, near_home_fraction of the shortest
// leg's length at home (the sum of its elements' lengths d), and a spatial
// platform (a nacelle: about its axis) turns by up to `turn` radians, so
// that its attach points (a nacelle's leg tips) move by up to about `step`
// too, never more than near_home_max_turn. The poses are drawn from a fixed
// seed: the same robot file checks the same poses.
// (The generated kernel depends only on the home pose itself: the LU's
// static pivot order is taken there, never at the near-home poses.)
inline constexpr double near_home_fraction = 0.02;
inline constexpr double near_home_max_turn = 0.05;  // rad, about 2.9 degrees
struct NearHome {
  double leg_length = 0;  // m, the shortest leg's at home
  double step = 0;        // m
  double turn = 0;        // rad; 0 unless the platform is spatial or a nacelle (which turns about its axis)
};
NearHome near_home(const Derivation& d, const NumericInputs& home);

// Throws RobotFileError when a check fails. Does nothing without home:.
// With `fdm`, also checks at every pose that the forward model is regular
// (M invertible: every motion direction carries inertia) and returns zero
// acceleration under the idm's static efforts, the two models' agreement.
HomeCheck check_home(const Derivation& d, const Slp& idm, const Slp* fdm = nullptr);

}  // namespace kedyn
