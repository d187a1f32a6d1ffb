// `kedyn check --plot`: a self-contained SVG 1.1 picture of a robot at its
// home pose (in the view(s) of PlotView below) and of the actuator efforts
// along the test trajectory of sample_trajectory.hpp. The output is
// deterministic (fixed number formatting, no timestamps) and every text from
// the robot file is XML-escaped.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "check/sample_trajectory.hpp"
#include "derive/derivation.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// Which view(s) of the robot to draw (`--view`):
//  automatic: a plane: robot in its plane, with its first in-plane axis
//    (x before y before z) to the right and the second up, unless gravity
//    has a part in the plane: then the in-plane axis along which gravity is
//    largest is vertical, pointing up against gravity (flipped if need be),
//    and the other one horizontal, pointing right. Any other robot in a top
//    (x-y) and a front (x-z, z up) view.
//  top (x-y), front (x-z), side (y-z): that one view, first axis to the
//    right, second up.
enum class PlotView { automatic, top, front, side };

struct PlotOptions {
  double radius = 0;  // m, of the test circle; 0: default_test_radius
  PlotView view = PlotView::automatic;
};

// "auto", "top", "front", "side"; nothing for anything else.
std::optional<PlotView> parse_plot_view(std::string_view text);
// A positive finite number of metres, the whole text ("0.02", "2e-2");
// nothing for anything else.
std::optional<double> parse_plot_radius(std::string_view text);

// The whole picture: home state, test trajectory, IDM evaluation. Throws a
// RobotFileError (at the robot: key) when the file has no home: pose.
std::string plot_svg(const Derivation& d, const Slp& idm, const PlotOptions& options = {});

// The drawing alone, from a geometry and sampled efforts.
std::string plot_svg(const Derivation& d, const RobotGeometry& home, const TestTrajectory& traj,
                     PlotView view = PlotView::automatic);

// &, <, >, " and ' as entities; control characters other than tab and
// newline (not allowed in XML 1.0) as '?'.
std::string xml_escape(std::string_view text);

}  // namespace kedyn
