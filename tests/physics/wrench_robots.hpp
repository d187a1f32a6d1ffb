// One trait per bundled robot for the table-driven wrench and Jacobian suite
// (test_wrench_jacobian.cpp): the generated kernel's entry points through its
// public API (C++ and C ABI), the robot's oracle (tests/physics/<robot>_model.hpp:
// reference idm with an external wrench, inverse kinematics, random states),
// how to perturb the pose along each retained twist direction and how to read
// each actuator's joint coordinate from two states. Oracle side only: no
// generator code.
//
// A trait R gives:
//   name; Params (oracle), State (oracle), KernelParams; n_state, n_rate,
//   n_actuators, n_params, n_xdd, n_wrench, n_dof (the kernel's);
//   retained[n_dof]: the wrench entry paired with each twist component
//     (the power of the wrench is W·Ẋ: force·v + moment·ω);
//   ignored: the wrench entries the kernel must not react to (plane: the
//     out-of-plane ones; translating platform: the moment);
//   has_leg_singularity, n_legs;
//   idm, idm_wrench, fdm, fdm_wrench, jacobian (C++), *_c (C ABI), reference;
//   param_sets(rng): parameter sets of the model;
//   draw(rng, p, st, moving): a random consistent state, moving (rates and
//     accelerations) or at rest;
//   at_rest(st, p, out): the same pose with zero rates and accelerations;
//   step(k): the difference step along twist component k [m or rad]: the
//     8th-order stencil reaches ±4 step, which must stay well inside the
//     drawn state's distance to the boundary of the workspace (a leg
//     stretched or folded), where q(X) has a square-root branch point;
//   perturbed(st, p, k, dx, out): the pose moved by dx along twist
//     component k (a translation of the reference point; a rotation
//     R' = exp([dx e]×) R about the world axis e), rebuilt by the oracle's
//     inverse kinematics (positions only; rates zero);
//   joint_delta(from, to, i): q_i(to) − q_i(from), q the joint coordinate of
//     actuator i (revolute: the signed angle of the actuated element's x about
//     its joint axis z; mobility d: the difference of d);
//   platform_acc(st, xdd): the state's platform acceleration in fdm's layout;
//   force_scale(p), moment_scale(p): wrench magnitudes like the robot's weight;
//   make_leg_singular(st, leg): the state's arrays with leg `leg` at κ = 0.
#pragma once

#include "delta_kernel_access.hpp"
#include "gough_stewart_kernel_access.hpp"
#include "kernel_access.hpp"  // five-bar
#include "nacelle_kernel_access.hpp"  // h4, quattro
#include "orthoglide_kernel_access.hpp"
#include "rrr3_kernel_access.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace kedyn_physics {
namespace wrench {

using V3 = Eigen::Vector3d;

// The signed angle from x_from to x_to about the axis z (unit):
// atan2(z·(x_from × x_to), x_from·x_to).
inline double signed_angle(const V3& x_from, const V3& x_to, const V3& z) {
  return std::atan2(z.dot(x_from.cross(x_to)), x_from.dot(x_to));
}

template <class S>
V3 vec_at(const S& s, int o) {
  return V3(s[o], s[o + 1], s[o + 2]);
}

template <class S>
void set_vec(S& s, int o, const V3& v) {
  for (int c = 0; c < 3; ++c) s[o + c] = v(c);
}

// The kernel's entry points on an oracle state, C++ and C ABI (ROBOT: the
// namespace name in kedyn:: and kedyn_physics::, the prefix of the C ABI).
#define KEDYN_WRENCH_KERNEL(ROBOT)                                                                               \
  using KernelParams = kedyn::ROBOT::Params;                                                                     \
  static constexpr int n_state = kedyn::ROBOT::n_state, n_rate = kedyn::ROBOT::n_rate;                          \
  static constexpr int n_actuators = kedyn::ROBOT::n_actuators, n_params = kedyn::ROBOT::n_params;              \
  static constexpr int n_xdd = kedyn::ROBOT::n_xdd, n_wrench = kedyn::ROBOT::n_wrench;                          \
  static constexpr int n_dof = kedyn::ROBOT::n_dof;                                                              \
  static KernelParams kparams(const Params& p) { return kedyn_physics::ROBOT::kernel_params(p); }               \
  static int idm(const State& x, const KernelParams& kp, double* g) {                                            \
    return static_cast<int>(kedyn::ROBOT::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, g));                  \
  }                                                                                                              \
  static int idm_wrench(const State& x, const KernelParams& kp, const double* w, double* g) {                   \
    return static_cast<int>(kedyn::ROBOT::idm_wrench(x.s.data(), x.sd.data(), x.sdd.data(), kp, w, g));        \
  }                                                                                                              \
  static int idm_wrench_c(const State& x, const double* pa, const double* w, double* g) {                       \
    return kedyn_##ROBOT##_idm_wrench(x.s.data(), x.sd.data(), x.sdd.data(), pa, w, g);                         \
  }                                                                                                              \
  static int fdm(const State& x, const KernelParams& kp, const double* g, double* xdd) {                         \
    return static_cast<int>(kedyn::ROBOT::fdm(x.s.data(), x.sd.data(), g, kp, xdd));                            \
  }                                                                                                              \
  static int fdm_wrench(const State& x, const KernelParams& kp, const double* g, const double* w, double* xdd) { \
    return static_cast<int>(kedyn::ROBOT::fdm_wrench(x.s.data(), x.sd.data(), g, kp, w, xdd));                  \
  }                                                                                                              \
  static int fdm_wrench_c(const State& x, const double* pa, const double* g, const double* w, double* xdd) {    \
    return kedyn_##ROBOT##_fdm_wrench(x.s.data(), x.sd.data(), g, pa, w, xdd);                                  \
  }                                                                                                              \
  static int jacobian(const State& x, const KernelParams& kp, double* J) {                                       \
    return static_cast<int>(kedyn::ROBOT::jacobian(x.s.data(), kp, J));                                          \
  }                                                                                                              \
  static int jacobian_c(const State& x, const double* pa, double* J) {                                           \
    return kedyn_##ROBOT##_jacobian(x.s.data(), pa, J);                                                          \
  }                                                                                                              \
  static int reference(const State& x, const Params& p, const double* w, double* g) {                           \
    return kedyn_physics::ROBOT::reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, g, w);                 \
  }

// ---------------------------------------------------------------------------
// Five-bar: point platform E in the plane z = 0; wrench (f_x, f_y, f_z) at E,
// f_z out of the plane; Ẋ = (Ė_x, Ė_y); q_i the angle of p_i about +z.
// ---------------------------------------------------------------------------
struct FiveBarRobot {
  static constexpr const char* name = "five_bar";
  using Params = five_bar::FiveBarParams;
  using State = five_bar::FiveBarState;
  KEDYN_WRENCH_KERNEL(five_bar)
  static constexpr int n_legs = 2;
  static constexpr bool has_leg_singularity = true;
  static constexpr std::array<int, 2> retained = {0, 1};
  static constexpr std::array<int, 1> ignored = {2};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    return {Params{}, Params{}.without_friction().without_rotor(), five_bar::perturbed_params(rng),
            five_bar::perturbed_params(rng)};
  }
  static bool draw(std::mt19937& rng, const Params& p, State& st, bool moving) {
    return five_bar::random_state(rng, p, st, moving ? 1.0 : 0.0, moving ? 10.0 : 0.0);
  }
  static bool at_rest(const State& st, const Params& p, State& out) {
    return five_bar::inverse_kinematics(st.E, five_bar::Vec2::Zero(), five_bar::Vec2::Zero(), p, out);
  }
  // |sin| of an elbow >= 0.15 leaves E about 1e-3 m from the reach of its
  // short legs (lp + la = 0.35 m): a smaller step than the other robots'.
  static double step(int) { return 3e-5; }
  static bool perturbed(const State& st, const Params& p, int k, double dx, State& out) {
    five_bar::Vec2 E = st.E;
    E(k) += dx;
    return five_bar::inverse_kinematics(E, five_bar::Vec2::Zero(), five_bar::Vec2::Zero(), p, out);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return signed_angle(vec_at(from.s, 6 * i), vec_at(to.s, 6 * i), V3::UnitZ());
  }
  static void platform_acc(const State& st, double* xdd) {
    xdd[0] = st.Edd.x();
    xdd[1] = st.Edd.y();
    xdd[2] = 0.0;
  }
  static double force_scale(const Params& p) { return p.g0 * (p.mE + 2.0 * (p.mp + p.ma)); }
  static double moment_scale(const Params&) { return 0.0; }  // no moment entries
  // The stretched leg: x_a = x_p (x_a ⟂ y_p, κ = 0).
  static void make_leg_singular(State& st, int leg) { set_vec(st.s, 6 * leg + 3, vec_at(st.s, 6 * leg)); }
};

// ---------------------------------------------------------------------------
// 3-RRR (plane: z): spatial platform at its centre of mass p; wrench (f, m)
// about p, f_z, m_x, m_y out of the plane; Ẋ = (v_x, v_y, ω_z); q_i the angle
// of p_i about +z.
// ---------------------------------------------------------------------------
struct RRR3Robot {
  static constexpr const char* name = "rrr3";
  using Params = rrr3::RRR3Params;
  using State = rrr3::RRR3State;
  KEDYN_WRENCH_KERNEL(rrr3)
  static constexpr int n_legs = 3;
  static constexpr bool has_leg_singularity = true;
  static constexpr std::array<int, 3> retained = {0, 1, 5};
  static constexpr std::array<int, 3> ignored = {2, 3, 4};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    return {Params{}, Params{}.without_friction().without_rotor(), rrr3::perturbed_params(rng),
            rrr3::perturbed_params(rng)};
  }
  static bool draw(std::mt19937& rng, const Params& p, State& st, bool moving) {
    return rrr3::random_state(rng, p, st, moving ? 1.0 : 0.0, moving ? 10.0 : 0.0);
  }
  static bool at_rest(const State& st, const Params& p, State& out) {
    const rrr3::Vec2 z2 = rrr3::Vec2::Zero();
    return rrr3::inverse_kinematics(st.p, z2, z2, st.phi, 0.0, 0.0, p, out);
  }
  static double step(int) { return 1e-4; }
  // k = 0, 1: p + dx e_k; k = 2: exp([dx e_z]×) R, i.e. φ + dx.
  static bool perturbed(const State& st, const Params& p, int k, double dx, State& out) {
    rrr3::Vec2 pos = st.p;
    double phi = st.phi;
    if (k < 2) pos(k) += dx;
    else phi += dx;
    const rrr3::Vec2 z2 = rrr3::Vec2::Zero();
    return rrr3::inverse_kinematics(pos, z2, z2, phi, 0.0, 0.0, p, out);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return signed_angle(vec_at(from.s, rrr3::off_p(i)), vec_at(to.s, rrr3::off_p(i)), V3::UnitZ());
  }
  static void platform_acc(const State& st, double* xdd) {
    xdd[0] = st.a.x();
    xdd[1] = st.a.y();
    xdd[2] = xdd[3] = xdd[4] = 0.0;
    xdd[5] = st.wd;
  }
  static double force_scale(const Params& p) { return p.g0 * (p.mP + 3.0 * (p.mp + p.ma)); }
  static double moment_scale(const Params& p) { return 0.1 * force_scale(p); }  // 0.1 m lever
  static void make_leg_singular(State& st, int leg) {
    set_vec(st.s, rrr3::off_a(leg), vec_at(st.s, rrr3::off_p(leg)));
  }
};

// ---------------------------------------------------------------------------
// Delta: translating platform; wrench (f, m), the moment carried by the legs;
// Ẋ = v; q_i the angle of p_i about its (normalised) joint axis.
// ---------------------------------------------------------------------------
struct DeltaRobot {
  static constexpr const char* name = "delta";
  using Params = delta::DeltaParams;
  using State = delta::DeltaState;
  KEDYN_WRENCH_KERNEL(delta)
  static constexpr int n_legs = 3;
  static constexpr bool has_leg_singularity = true;
  static constexpr std::array<int, 3> retained = {0, 1, 2};
  static constexpr std::array<int, 3> ignored = {3, 4, 5};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    return {Params{}, Params{}.without_friction().without_rotor(), delta::perturbed_params(rng),
            delta::perturbed_params(rng)};
  }
  static bool draw(std::mt19937& rng, const Params& p, State& st, bool moving) {
    return delta::random_state(rng, p, st, moving ? 1.0 : 0.0, moving ? 10.0 : 0.0);
  }
  static bool at_rest(const State& st, const Params& p, State& out) {
    return delta::inverse_kinematics(st.p, V3::Zero(), V3::Zero(), p, out);
  }
  static double step(int) { return 1e-4; }
  static bool perturbed(const State& st, const Params& p, int k, double dx, State& out) {
    V3 pos = st.p;
    pos(k) += dx;
    return delta::inverse_kinematics(pos, V3::Zero(), V3::Zero(), p, out);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return signed_angle(vec_at(from.s, 6 * i), vec_at(to.s, 6 * i), delta::axis(i));
  }
  static void platform_acc(const State& st, double* xdd) {
    for (int c = 0; c < 3; ++c) xdd[c] = st.a(c);
  }
  static double force_scale(const Params& p) { return p.g0 * (p.mP + 3.0 * (p.mp + p.ma)); }
  static double moment_scale(const Params& p) { return 0.1 * force_scale(p); }
  // The stretched arm: x_a = x_p (x_a ⟂ y_p, κ = 0).
  static void make_leg_singular(State& st, int leg) { set_vec(st.s, 6 * leg + 3, vec_at(st.s, 6 * leg)); }
};

// ---------------------------------------------------------------------------
// Orthoglide: translating platform; wrench (f, m), the moment carried by the
// legs; Ẋ = v; q_i the slider length d_i.
// ---------------------------------------------------------------------------
struct OrthoglideRobot {
  static constexpr const char* name = "orthoglide";
  using Params = orthoglide::OrthoglideParams;
  using State = orthoglide::OrthoglideState;
  KEDYN_WRENCH_KERNEL(orthoglide)
  static constexpr int n_legs = 3;
  static constexpr bool has_leg_singularity = true;
  static constexpr std::array<int, 3> retained = {0, 1, 2};
  static constexpr std::array<int, 3> ignored = {3, 4, 5};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    return {Params{}, Params{}.without_friction().without_rotor(), orthoglide::perturbed_params(rng),
            orthoglide::perturbed_params(rng)};
  }
  static bool draw(std::mt19937& rng, const Params& p, State& st, bool moving) {
    return orthoglide::random_state(rng, p, st, moving ? 1.0 : 0.0, moving ? 10.0 : 0.0);
  }
  static bool at_rest(const State& st, const Params& p, State& out) {
    return orthoglide::inverse_kinematics(st.p, V3::Zero(), V3::Zero(), p, out);
  }
  static double step(int) { return 1e-4; }
  static bool perturbed(const State& st, const Params& p, int k, double dx, State& out) {
    V3 pos = st.p;
    pos(k) += dx;
    return orthoglide::inverse_kinematics(pos, V3::Zero(), V3::Zero(), p, out);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return to.s[orthoglide::off_d(i)] - from.s[orthoglide::off_d(i)];
  }
  static void platform_acc(const State& st, double* xdd) {
    for (int c = 0; c < 3; ++c) xdd[c] = st.a(c);
  }
  static double force_scale(const Params& p) { return p.g0 * (p.mP + 3.0 * (p.mc + p.mb)); }
  static double moment_scale(const Params& p) { return 0.1 * force_scale(p); }
  // The bar perpendicular to its slider (κ = x·u = 0).
  static void make_leg_singular(State& st, int leg) {
    const V3 u = orthoglide::axis(leg);
    set_vec(st.s, orthoglide::off_x(leg), u.cross(V3(0.3, 0.5, 0.8)).normalized());
  }
};

// ---------------------------------------------------------------------------
// Gough–Stewart: spatial platform at its centre of mass p; wrench (f, m)
// about p; Ẋ = (v, ω); q_i the strut length d_i. The struts have κ = 1: no
// leg singularity. The oracle's states do not depend on the parameters.
// ---------------------------------------------------------------------------
struct GoughStewartRobot {
  static constexpr const char* name = "gough_stewart";
  using Params = gough_stewart::GoughStewartParams;
  using State = gough_stewart::GoughStewartState;
  KEDYN_WRENCH_KERNEL(gough_stewart)
  static constexpr int n_legs = 6;
  static constexpr bool has_leg_singularity = false;
  static constexpr std::array<int, 6> retained = {0, 1, 2, 3, 4, 5};
  static constexpr std::array<int, 0> ignored = {};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    return {Params{}, Params{}.without_friction().without_rotor(), gough_stewart::perturbed_params(rng),
            gough_stewart::perturbed_params(rng)};
  }
  static bool draw(std::mt19937& rng, const Params&, State& st, bool moving) {
    const double k = moving ? 1.0 : 0.0;
    return gough_stewart::random_state(rng, st, 0.5 * k, 1.0 * k, 5.0 * k, 10.0 * k);
  }
  static bool at_rest(const State& st, const Params&, State& out) {
    gough_stewart::PoseMotion m;
    m.p = st.pose.p;
    m.R = st.pose.R;
    return gough_stewart::inverse_kinematics(m, out);
  }
  static double step(int) { return 1e-4; }
  // k < 3: p + dx e_k; k >= 3: R' = exp([dx e_{k-3}]×) R.
  static bool perturbed(const State& st, const Params&, int k, double dx, State& out) {
    gough_stewart::PoseMotion m;
    m.p = st.pose.p;
    m.R = st.pose.R;
    if (k < 3) m.p(k) += dx;
    else m.R = Eigen::AngleAxisd(dx, V3::Unit(k - 3)).toRotationMatrix() * st.pose.R;
    return gough_stewart::inverse_kinematics(m, out, false);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return to.s[4 * i + 3] - from.s[4 * i + 3];
  }
  static void platform_acc(const State& st, double* xdd) {
    for (int c = 0; c < 3; ++c) {
      xdd[c] = st.pose.a(c);
      xdd[3 + c] = st.pose.al(c);
    }
  }
  static double force_scale(const Params& p) { return p.g0 * (p.mP + 6.0 * (p.mcyl + p.mrod)); }
  static double moment_scale(const Params& p) { return 0.3 * force_scale(p); }  // 0.3 m lever
  static void make_leg_singular(State&, int) {}
};

// ---------------------------------------------------------------------------
// Nacelle robots (h4, quattro): wrench (f at p, moment about the nacelle axis
// z), power f·v + m θ̇; Ẋ = (v, θ̇), θ̇ = (z × x)·ẋ; q_i the angle of p_i about
// its (normalised) joint axis. One oracle (nacelle_model.hpp) for both.
// ---------------------------------------------------------------------------
template <class D>
struct NacelleRobotBase {
  using Params = D;
  using State = nacelle::State;
  static constexpr int n_legs = 4;
  static constexpr bool has_leg_singularity = true;
  static constexpr std::array<int, 4> retained = {0, 1, 2, 3};
  static constexpr std::array<int, 0> ignored = {};

  static std::vector<Params> param_sets(std::mt19937& rng) {
    const Params d{};
    return {d, Params(d.without_friction().without_rotor()), Params(nacelle::perturbed(rng, d)),
            Params(nacelle::perturbed(rng, d))};
  }
  static bool draw(std::mt19937& rng, const Params& p, State& st, bool moving) {
    return nacelle::random_state(rng, p, st, moving ? 1.0 : 0.0, moving ? 10.0 : 0.0);
  }
  static bool at_rest(const State& st, const Params& p, State& out) {
    return nacelle::pose_state(p, st.m.p, st.m.psi, out);
  }
  static double step(int) { return 1e-4; }
  // k < 3: p + dx e_k; k = 3: the nacelle turned by dx about z.
  static bool perturbed(const State& st, const Params& p, int k, double dx, State& out) {
    return nacelle::moved_pose(p, st, k, dx, out);
  }
  static double joint_delta(const State& from, const State& to, int i) {
    return signed_angle(vec_at(from.s, nacelle::off_arm(i)), vec_at(to.s, nacelle::off_arm(i)),
                        Params{}.axis(i));
  }
  static void platform_acc(const State& st, double* xdd) {
    for (int c = 0; c < 6; ++c) xdd[c] = st.sdd[nacelle::off_p + c];
  }
  static double force_scale(const Params& p) { return p.g0 * p.total_mass(); }
  static double moment_scale(const Params& p) { return 0.1 * force_scale(p); }  // 0.1 m lever
  // The stretched arm: x_a = x_p (x_a ⟂ y_p, κ = 0).
  static void make_leg_singular(State& st, int leg) {
    set_vec(st.s, nacelle::off_rod(leg), vec_at(st.s, nacelle::off_arm(leg)));
  }
};

struct H4Robot : NacelleRobotBase<nacelle::H4Desc> {
  static constexpr const char* name = "h4";
  KEDYN_WRENCH_KERNEL(h4)
};

struct QuattroRobot : NacelleRobotBase<nacelle::QuattroDesc> {
  static constexpr const char* name = "quattro";
  KEDYN_WRENCH_KERNEL(quattro)
};

#undef KEDYN_WRENCH_KERNEL

}  // namespace wrench
}  // namespace kedyn_physics
