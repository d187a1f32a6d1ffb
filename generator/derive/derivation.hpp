// The symbolic derivation of docs/method.md / docs/method.md, one stage per file:
//   kinematics.cpp          element kinematics (eq. 11-15, 27-33)
//   constraints.cpp         motion constraints by projection (eq. 37-46)
//   forces.cpp              forces and torques (Table 2, eq. 16-21)
//   dynamic_coordinates.cpp dynamic coordinates and constraints (eq. 52-57)
//   solve.cpp               A Gamma + b = 0 and its solution (eq. 58-59)
// Each stage reads the Model and the previous stages' results and interns
// its own results in the StageProgram.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "derive/dynamic_parameters.hpp"
#include "derive/layout.hpp"
#include "derive/stage_program.hpp"
#include "model/model.hpp"

namespace kedyn {

struct PartState {
  const Part* part = nullptr;
  ex lever = 0;      // dS/dx_dot = lever I3: c (input part) or d - c (output part)
  Vec3 ecc{0, 0, 0}; // eccentricity e (world)
  Vec3 acc;          // S_ddot of the part's axis point plus eccentric terms
  Vec3 force;        // resultant f = m (g - S_ddot)
  Vec3 torque;       // resultant about the part's axis point (incl. e x f)
};

// Torque about the element's own joint axis z, and about the next element's
// joint axis (its reaction), kept as scalars: then the dynamic coordinate of
// the joint rate is z . tau exactly (x unit and x perpendicular to z).
struct ElementState {
  const Element* element = nullptr;
  int leg = 0, index = 0;
  bool fixed = false;      // x constant
  bool varying_d = false;  // telescopic
  Vec3 x, xd, xdd;
  ex d, dd, ddd;
  Vec3 z;                  // joint axis (revolute; n in a plane)
  Vec3 y;                  // z x x (revolute)
  Vec3 omega, omegad;
  Vec3 acc_input;          // A_ddot
  std::vector<PartState> parts;
  Vec3 joint_torque{0, 0, 0};  // joint, actuator and friction torques on the element
  ex d_force = 0;          // actuator and friction forces along d (generalised force of d_dot)
  Vec3 F_x{0, 0, 0};       // dynamic coordinate of x_dot
  ex F_d = 0;              // dynamic coordinate of d_dot
  // A cardan-driven shaft (cardan.cpp): its spin theta_dot = omega . x, set
  // by the cardans, theta_dot = rho psi_dot + k . x_dot, and theta_ddot.
  ex spin_d = 0, spin_dd = 0;
  ex xt = 0, inv_s2 = 0;  // x . t and 1 / (1 - (x . t)^2)
  ex rho = 0;
  Vec3 t_cross_x{0, 0, 0};  // k = (x . t) inv_s2 (t cross x)
};

enum class LegRate { revolute, slider, strut };

struct LegState {
  int first = 0;        // index of the leg's first element in Derivation::elements
  int last = 0;         // index of its last element (n)
  LegRate rate = LegRate::revolute;
  int rate_element = 0; // element carrying the scalar rate u
  Vec3 g;               // direction of u in the closure
  ex kappa;             // x_n . g
  Vec3 r{0, 0, 0};      // spatial platform: R b (tip offset, world)
  Vec3 w;               // generalised force on the tip velocity
  // fdm: the leg's own unknowns, each symbol mapped to its value in xdd.
  // The leg is derived from them, so that its results split into few parts
  // (not one per component of xdd), and dynamic_coordinates.cpp substitutes
  // them into w = w0 + W a_tip + w_u u once, at the leg's end:
  //   a_tip_LEG_x..  its tip's acceleration (spatial platform, nacelle:
  //                  3 components where xdd has up to 6);
  //   u_LEG          its rate's acceleration (the rate element's results
  //                  then split into 2 parts, not 4).
  GiNaC::exmap leg_unknowns;
  // fdm: u_LEG and its value in the tip's unknowns (u = j . a_tip + u0;
  // xdd itself for a point or translating platform).
  GiNaC::symbol u;
  ex u_of_tip = 0;
  Vec3 tip_unknowns{0, 0, 0};  // fdm: a_tip_LEG_x.. (or xdd's) by axis, 0 where none
};

struct PlatformState {
  Vec3 p, v, a;              // translating/spatial/nacelle; point: E from leg 1
  Vec3 omega{0, 0, 0}, alpha{0, 0, 0};  // nacelle: theta_dot z, theta_ddot z (the links')
  // Nacelle (docs/method.md, "The articulated nacelle"): the axis z, the
  // links' direction x and its rates, t = z x x, x_h = t x z (x without its
  // z component), theta_dot = t . x_dot, theta_ddot = t . x_ddot.
  // A tool (docs/method.md, "The cardan-driven shaft") likewise: x is the
  // tool's direction t of the file, theta_dot its psi_dot.
  Vec3 z{0, 0, 0}, x, xd, xdd, t, xh;
  ex theta_d = 0, theta_dd = 0;
  Mat3 R;
  Vec3 force{0, 0, 0}, torque{0, 0, 0};  // W_platform
  ex moment = 0;                         // nacelle: W_platform's theta_dot row
};

// What a derivation computes from (s, sd) and the parameters:
//   inverse        Gamma from sdd (idm)
//   forward        the platform acceleration xdd from Gamma (fdm): the
//                  equations are affine in xdd, M xdd + b(Gamma) = 0
//   accelerations  sdd from xdd (second-order kinematics)
//   jacobian       J with q_dot = J X_dot, from s alone
//   from_pose      (s, sd, sdd) from the platform's pose, twist and accel
//   dynamic_parameters  pi from the parameters (derive/dynamic_parameters.hpp);
//                  the regressor itself is `inverse` with options.regressor
//   fj_*           from_joints' internal steps (from_joints.cpp): the joint
//                  points of q, the guess's pose, a leg's closure and its
//                  Jacobian, the Newton update, the velocity and acceleration
//                  equations, and (s, sd, sdd) of the solution
enum class Direction { inverse, forward, accelerations, jacobian, from_pose, dynamic_parameters,
                       fj_joint_points, fj_guess, fj_closure, fj_update, fj_velocity, fj_acceleration, fj_finish };

// What else a derivation takes in: the environment's wrench on the platform
// (idm_wrench, fdm_wrench); or, for the regressor, every dynamic parameter as
// an unknown the equations are linear in (derive/dynamic_parameters.hpp).
struct DeriveOptions {
  bool wrench = false;
  bool regressor = false;
  bool operator==(const DeriveOptions& o) const { return wrench == o.wrench && regressor == o.regressor; }
};

// The idm's unknown in actuator k's place when k drives leg l's rate u: the
// leg's force along x_n, mu_l = (F_u - g . F_x_n / d_n) / kappa_l (eq. 57),
// and then Gamma_k = (kappa_l mu_l - n0) / c with n0 and c from
// kappa_l mu_l = n0 + c Gamma_k. A's column is C_l^T x_n (no division by
// kappa), b loses the leg's mu x_n, and the division by kappa is gone.
struct LegForce {
  size_t actuator = 0;
  GiNaC::symbol mu;  // named mu_LEG
  ex kappa, n0, c;
};

struct Derivation {
  Derivation(const Model& m, Direction dir, DeriveOptions opt = {},
             std::shared_ptr<const DynamicParameters> dynamic = nullptr)
      : pi(std::move(dynamic)), model(pi ? pi->model : m), layout(model), direction(dir), options(opt) {}
  // The regressor's dynamic parameters; then `model` is pi->model, the
  // robot with its dynamic quantities replaced by their symbols.
  std::shared_ptr<const DynamicParameters> pi;
  const Model& model;
  Layout layout;
  Direction direction;
  DeriveOptions options;
  StageProgram program;
  std::vector<ElementState> elements;  // file order
  std::vector<LegState> legs;
  PlatformState platform;
  // Retained components of the twist: 0-2 v, 3-5 omega; a nacelle's
  // rotation about its axis, or a tool's, is row axis_row (theta_dot, psi_dot).
  std::vector<int> rows;
  std::vector<GiNaC::symbol> gamma;    // actuator efforts, in actuator order
  std::vector<std::vector<ex>> A;      // rows x unknowns: A (inverse) or M (forward)
  // When lu_solve, rows x lu_columns entries, row-major (row i, column j at
  // i * lu_columns + j): one solve of A against several right-hand sides.
  std::vector<ex> b;
  size_t lu_columns = 1;
  // The program's outputs: Gamma in actuator order (inverse), xdd (forward,
  // n_xdd entries), sdd (accelerations), J row-major (jacobian), Y row-major
  // (regressor: n_actuators x n_dynamic); closed form unless lu_solve.
  std::vector<ex> solution;
  bool lu_solve = false;               // r = k > 3: -A^-1 b by the kernel's LU (A, b above)
  // The unknowns' leg forces (idm, regressor), and with an LU the output
  // lu_scale_i x_ij + lu_offset_ij (x = -A^-1 b; both empty: x itself).
  std::vector<LegForce> leg_forces;
  std::vector<ex> lu_scale, lu_offset;
  Vec3 n{0, 0, 0};                     // plane normal (planar robots)

  // check_state: residuals of a measured state (unit norms, x . x_dot = 0,
  // leg closures in position and velocity, R orthonormal), over s and sd.
  StageProgram residual_program;
  std::vector<ex> residuals;
  std::vector<std::string> residual_names;
};

inline constexpr int axis_row = 6;

// Thresholds of the status checks (dimensionless, docs/kernel-api.md).
inline constexpr double leg_singular_threshold = 1e-9;
inline constexpr double platform_singular_threshold = 1e-9;

// Retained components of the platform twist (0-2 v, 3-5 omega) after the plane restriction.
std::vector<int> retained_rows(const Model& m);
// Name of twist component r: E_dot_x (point platform), v_x, ..., omega_z.
std::string twist_name(const Model& m, int r);

// d.legs: each leg's first and last element in d.elements (file order).
void add_leg_records(Derivation& d);
// d.elements with their constant directions and lengths, then d.legs.
void add_element_records(Derivation& d);

// A leg's chain (constraints.cpp checks its structure): the element carrying
// its rate (the last one for a strut), and the point where the moving part
// begins plus every constant step after it.
struct LegChain {
  int rate = -1;
  LegRate kind = LegRate::revolute;
  Vec3 offset;  // base + sum of d_j x_j over the leg's constant elements (not the last)
};
LegChain leg_chain(const Derivation& d, int l);

// A robot that a front end cannot serve (the generator leaves that function out).
struct FrontEndUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The actuator (index in actuator order) on leg l's rate element, else FrontEndUnavailable.
int leg_actuator(const Derivation& d, int l);
// from_joints' joint point of leg l (order 0: P, 1: P_dot, 2: P_ddot) as
// input symbols; the out-of-plane component of a planar robot is 0.
Vec3 joint_point(const Derivation& d, int l, int order);

// The platform's motion (d.platform) from the pose and the twist (or, for
// fj_finish, X_dot), each leg's tip and tip velocity.
void platform_from_pose(Derivation& d, std::vector<Vec3>& tips, std::vector<Vec3>& tip_velocities);

// The cardan-driven shaft's spin (cardan.cpp): theta_dot and omega (order
// 1), then theta_ddot and omega_dot (order 2); needs the platform's motion.
void cardan_spin(Derivation& d, ElementState& es, int order);
// Its leg singularity guards (x . z small, or x along t).
void cardan_guards(Derivation& d, const ElementState& es);

void derive_kinematics(Derivation& d);              // velocities; accelerations too when inverse
void derive_constraints(Derivation& d);
void derive_element_accelerations(Derivation& d);  // forward, accelerations: sdd from xdd
void derive_acceleration_kinematics(Derivation& d); // forward: omega_dot, input points, centres of mass
void derive_forces(Derivation& d);
void derive_dynamic_coordinates(Derivation& d);
void derive_solve(Derivation& d);
void derive_state_residuals(Derivation& d);  // needs derive_kinematics
void derive_jacobian(Derivation& d);         // needs derive_constraints
void derive_from_pose(Derivation& d);        // the whole of from_pose, and fj_finish
void derive_from_joints_step(Derivation& d); // the other fj_* directions

// All stages in order. Throws RobotFileError for robots that do not fit.
std::unique_ptr<Derivation> derive(const Model& m, Direction direction = Direction::inverse,
                                   DeriveOptions options = {});

}  // namespace kedyn
