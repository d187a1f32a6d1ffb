// Consistent states along a test trajectory around the home pose, and the
// actuator efforts the IDM program gives there (`kedyn check --plot`).
//
// The platform's reference point (E for a point platform, p otherwise) runs
// once around a circle centred at home, in the robot's plane (plane: robots;
// its two in-plane axes in increasing index order) or in the x-y plane; a
// spatial platform also turns to and fro about a fixed axis (n for plane:
// robots), a nacelle about its own axis z (x = R x_home, R that turn; see
// nacelle_turn_amplitude). The circle's default radius is
// default_test_radius below.
// Positions come from the legs' inverse kinematics (static_state_at); the
// elements' rates and accelerations are central finite differences of those
// positions in time, the platform's are analytic. The IDM program is
// evaluated by the SLP interpreter.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "derive/derivation.hpp"
#include "slp/interpret.hpp"
#include "slp/slp.hpp"

namespace kedyn {

using Point3 = std::array<double, 3>;
using Rot3 = std::array<Point3, 3>;

// The robot's geometry at one state: what a picture of it needs.
struct RobotGeometry {
  struct Segment {
    std::string element;
    bool fixed = false;     // fixed direction (a slider's rail)
    int actuator = -1;      // index in Layout::actuators(), or -1
    bool force = false;     // the actuator drives d (prismatic), else the joint
  };
  struct LegPolyline {
    std::string name;
    std::vector<Point3> points;     // the base point, then one point per element: + d_j x_j
    std::vector<Segment> segments;  // one per element
  };
  std::vector<LegPolyline> legs;
  PlatformKind platform = PlatformKind::point;
  Point3 p{0, 0, 0};        // E (point platform), the platform's centre of mass, or a nacelle's p
  std::vector<Point3> tips; // each leg's tip point (its last joint point)
  Point3 gravity{0, 0, 0};
  // A nacelle: each link's joints (J_left + o_j, J_right + o_j); each part's
  // points (left, right): its joints of the links, then the tips of the legs
  // that end on it; and the tool, a marker from p to tool_end that turns
  // with the links (at the tool's ratio k): perpendicular to x (z x x) at
  // home, turned by k theta about z, theta the links' turn from home.
  std::vector<std::array<Point3, 2>> links;
  std::array<std::vector<Point3>, 2> parts;
  Point3 tool_end{0, 0, 0};
  bool tool = false;  // a nacelle's tool, or a tool on a translating platform (its direction t)
};

// Joint points of every leg for a state `in` (its s; default parameters).
RobotGeometry robot_geometry(const Derivation& d, const NumericInputs& in);

struct TrajectorySample {
  // 0 ok, 1 leg_singular, 2 platform_singular (the kernel's status),
  // 3 no consistent state (a leg cannot reach its tip), 4 non-finite result
  int status = 0;
  double t = 0;
  Point3 p{0, 0, 0};           // the platform's reference point
  std::vector<double> gamma;   // actuators in layout order; zeros unless ok
};

struct TestTrajectory {
  double period = 1.0;            // s
  double radius = 0;              // m, of the circle of the reference point
  int axis_u = 0, axis_v = 1;     // the circle's plane: p = home + r (cos e_u + sin e_v)
  double rotation_amplitude = 0;  // rad; spatial and nacelle platforms only
  Point3 rotation_axis{0, 0, 1};  // world frame, unit (a nacelle's axis z)
  std::vector<TrajectorySample> samples;  // t = k period / n, k = 0..n (closed)
};

// Platform pose at time t: p, v, a and R, omega, alpha (world frame); for a
// nacelle also x = R x_home and its rates x_dot = theta_dot (z x x) and
// x_ddot = theta_ddot (z x x) - theta_dot^2 x (R a turn by theta about z).
struct PlatformMotion {
  Point3 p, v, a, omega, alpha;
  Rot3 R;
  Point3 x, x_dot, x_ddot;
};
PlatformMotion trajectory_motion(const Model& m, const TestTrajectory& traj, double t);

// The default radius of the test circle, from the platform's own reach: 5 %
// of the shortest distal length, i.e. of the legs' last elements (those that
// touch the platform; a telescopic one at its length at home). Moving the
// reference point by r turns a distal element of length L by at most about
// r / L rad, so each distal element swings by about 0.05 rad (2.9 degrees,
// the spatial platform's rotation amplitude too) or less. The lengths before
// the last element (proximal bars, a slider's stroke from where its rail
// starts) do not enter. 10 mm when the legs do not close at home.
double default_test_radius(const Derivation& d);

// A nacelle's turn amplitude for a test circle of `radius`: radius / rho,
// rho the farthest leg tip from p at home (|b + sigma (L/2) x_home|), so
// that the turn moves the tips by about the radius too and each distal
// element swings by about 0.05 rad more; at most 0.5 rad (29 degrees).
double nacelle_turn_amplitude(const Model& m, double radius);

// Requires home: (std::logic_error otherwise). n intervals, n + 1 samples;
// radius in m, or 0 (or anything not positive and finite) for
// default_test_radius.
TestTrajectory sample_trajectory(const Derivation& d, const Slp& idm, int n = 200, double radius = 0);

// A consistent state (positions, rates, accelerations) at time t; false when
// a leg cannot reach its tip at t or at t +- the finite-difference step.
bool trajectory_state(const Derivation& d, const TestTrajectory& traj, double t, NumericInputs& in);

}  // namespace kedyn
