// `kedyn check --plot`: a self-contained SVG 1.1 picture of a robot at its
// home pose and of the actuator efforts along the test trajectory of
// sample_trajectory.hpp. A plane: robot is drawn in its plane, with its first
// in-plane axis (x before y before z) to the right and the second up, unless
// gravity has a part in the plane: then the in-plane axis along which gravity
// is largest is vertical, pointing up against gravity (flipped if need be),
// and the other one horizontal, pointing right. Any other robot is drawn in a
// top (x-y) and a front (x-z, z up) view. The output is
// deterministic (fixed number formatting, no timestamps) and every text from
// the robot file is XML-escaped.
#pragma once

#include <string>
#include <string_view>

#include "check/sample_trajectory.hpp"
#include "derive/derivation.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// The whole picture: home state, test trajectory, IDM evaluation. Throws a
// RobotFileError (at the robot: key) when the file has no home: pose.
std::string plot_svg(const Derivation& d, const Slp& idm);

// The drawing alone, from a geometry and sampled efforts.
std::string plot_svg(const Derivation& d, const RobotGeometry& home, const TestTrajectory& traj);

// &, <, >, " and ' as entities; control characters other than tab and
// newline (not allowed in XML 1.0) as '?'.
std::string xml_escape(std::string_view text);

}  // namespace kedyn
