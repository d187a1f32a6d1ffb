// The Gough–Stewart's forward dynamic model and second-order kinematics
// against the oracle (gough_stewart_model.hpp), which shares no code with the
// generator:
//  * fdm(s, sd, Gamma_ref) returns the platform acceleration (a, alpha) that
//    the oracle's inverse kinematics used to build the state, Gamma_ref from
//    the oracle's own reference idm;
//  * accelerations(s, sd, xdd) returns the oracle's element accelerations;
//  * random forces survive Gamma -> fdm -> accelerations -> idm;
//  * a free fall with friction off conserves T + V (energies from the
//    bodies), integrated two ways: in task space (p, unit quaternion, v,
//    omega) through the oracle's inverse kinematics, and as a simulator does,
//    on (s, sd) with accelerations(fdm(...)) (R integrated as 9 numbers by
//    R_dot = [omega]x R); with viscous friction and forces on, the energy
//    change equals the work of the forces minus the dissipated energy.
// The checks shared by every robot are in fdm_checks.hpp.
#include "fdm_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;
using fdm_checks::rk4;

static_assert(kk::n_xdd == 6, "spatial platform: xdd = (a, alpha)");

namespace {

KEDYN_FDM_KERNEL(Kernel, gough_stewart);

// The oracle draws poses from its own defaults, not from p.
bool draw(std::mt19937& rng, const GoughStewartParams&, GoughStewartState& st) { return random_state(rng, st); }

// The oracle's energy state from a kernel state (s, sd): the pose (p, R as
// stored, v, omega; the energies read only the pose) and the strut lengths
// and rates (the input power reads d_dot).
GoughStewartState oracle_state(const double* s, const double* sd) {
  GoughStewartState st;
  for (int k = 0; k < n_state; ++k) st.s[k] = s[k];
  for (int k = 0; k < n_rate; ++k) st.sd[k] = sd[k];
  st.pose.p = load3(s, off_p);
  st.pose.R = load_R(s);
  st.pose.v = load3(sd, off_v);
  st.pose.w = load3(sd, off_w);
  for (int i = 0; i < n_legs; ++i) {
    st.d[i] = s[4 * i + 3];
    st.dd[i] = sd[4 * i + 3];
  }
  return st;
}

double energy(const GoughStewartState& st, const GoughStewartParams& p) {
  const Energies e = energies(st, p);
  return e.T + e.V;
}

}  // namespace

TEST_CASE("gough_stewart fdm: the platform acceleration of consistent states, from the reference's forces",
          "[physics][gough_stewart][fdm]") {
  std::mt19937 rng(1011);
  const GoughStewartParams cases[] = {GoughStewartParams{}, GoughStewartParams{}.without_friction().without_rotor(),
                                      perturbed_params(rng), perturbed_params(rng)};
  double worst_a = 0, worst_alpha = 0;
  const fdm_checks::OracleFit fit = fdm_checks::fdm_against_oracle<Kernel, GoughStewartState>(
      rng, cases, 300, draw, [&](const GoughStewartState& st, const double* xdd) {
        worst_a = std::max(worst_a, (Vec3(xdd[0], xdd[1], xdd[2]) - st.pose.a).norm() / (1.0 + st.pose.a.norm()));
        worst_alpha =
            std::max(worst_alpha, (Vec3(xdd[3], xdd[4], xdd[5]) - st.pose.al).norm() / (1.0 + st.pose.al.norm()));
      });
  std::printf("gough_stewart fdm (%d states): |a - oracle| %.2e, |alpha - oracle| %.2e, |sdd - oracle| %.2e, "
              "reference idm round trip %.2e\n",
              fit.states, worst_a, worst_alpha, fit.worst_sdd, fit.worst_round_trip);
  CHECK(worst_a < 1e-12);
  CHECK(worst_alpha < 1e-12);
  CHECK(fit.worst_sdd < 1e-12);
  CHECK(fit.worst_round_trip < 1e-12);
}

TEST_CASE("gough_stewart fdm: random forces survive the round trip through the kernel's idm",
          "[physics][gough_stewart][fdm]") {
  std::mt19937 rng(1012);
  const double scale = 100.0;  // N
  const double worst = fdm_checks::kernel_round_trip<Kernel, GoughStewartState>(
      rng, GoughStewartParams{}, 300, scale, draw, [&](double* gamma) {
        for (int k = 0; k < n_actuators; ++k) gamma[k] = uniform(rng, -scale, scale);
      });
  std::printf("gough_stewart fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-13);
}

namespace {

constexpr double dt = 2e-4;
constexpr int steps = 500;  // 0.1 s: the platform falls a few cm and turns by a few degrees

// Home, with an initial twist (the rotation and its gyroscopic terms at work).
const Vec3 p0(home_p[0], home_p[1], home_p[2]);
const Vec3 v0(0.05, -0.03, 0.02), w0(0.6, -0.5, 0.8);

PoseMotion pose(const Vec3& p, const Mat3& R, const Vec3& v, const Vec3& w) {
  PoseMotion m;
  m.p = p;
  m.R = R;
  m.v = v;
  m.w = w;
  return m;  // a, alpha = 0: the idm's inputs are not used by fdm
}

}  // namespace

TEST_CASE("gough_stewart fdm: free fall in task space conserves energy (friction off)",
          "[physics][gough_stewart][fdm][energy]") {
  const GoughStewartParams p = GoughStewartParams{}.without_friction();
  const kk::Params kp = kernel_params(p);
  const double zero[n_actuators] = {0, 0, 0, 0, 0, 0};
  bool ok = true;
  // y = (p, q, v, omega), q = (w, x, y, z) the orientation as a quaternion,
  // q_dot = ½ (0, omega) ⊗ q for the world-frame omega; q is renormalised
  // after each step and read normalised in the stages. The oracle's inverse
  // kinematics gives the kernel its state.
  constexpr int n_y = 13;
  using Y = std::array<double, n_y>;
  auto rotation = [](const Y& y) {
    return Eigen::Quaterniond(y[3], y[4], y[5], y[6]).normalized().toRotationMatrix();
  };
  auto f = [&](const Y& y, Y& dy) {
    GoughStewartState st;
    const Vec3 v(y[7], y[8], y[9]), w(y[10], y[11], y[12]);
    ok = ok && inverse_kinematics(pose(Vec3(y[0], y[1], y[2]), rotation(y), v, w), st, false);
    double xdd[kk::n_xdd] = {0, 0, 0, 0, 0, 0};
    ok = ok && kk::fdm(st.s.data(), st.sd.data(), zero, kp, xdd) == kk::Status::ok;
    const double qw = y[3], qx = y[4], qy = y[5], qz = y[6];
    // (0, w) ⊗ (qw, qv) = (−w·qv, qw w + w × qv)
    const Vec3 qv(qx, qy, qz);
    const Vec3 dqv = 0.5 * (qw * w + w.cross(qv));
    dy = {v.x(), v.y(), v.z(), -0.5 * w.dot(qv), dqv.x(), dqv.y(), dqv.z(), xdd[0], xdd[1], xdd[2],
          xdd[3], xdd[4], xdd[5]};
  };
  Y y = {p0.x(), p0.y(), p0.z(), 1.0, 0.0, 0.0, 0.0, v0.x(), v0.y(), v0.z(), w0.x(), w0.y(), w0.z()};
  GoughStewartState st;
  REQUIRE(inverse_kinematics(pose(p0, Mat3::Identity(), v0, w0), st));
  const double e0 = energy(st, p);
  double worst = 0, t_max = 0, min_cond = 1;
  for (int n = 0; n < steps && ok; ++n) {
    rk4(y, dt, f);
    const double qn = std::sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6]);
    for (int k = 3; k < 7; ++k) y[k] /= qn;
    REQUIRE(inverse_kinematics(
        pose(Vec3(y[0], y[1], y[2]), rotation(y), Vec3(y[7], y[8], y[9]), Vec3(y[10], y[11], y[12])), st));
    const Energies e = energies(st, p);
    t_max = std::max(t_max, e.T);
    worst = std::max(worst, std::abs(e.T + e.V - e0));
    min_cond = std::min(min_cond, st.platform_cond);
  }
  REQUIRE(ok);
  const double angle = Eigen::AngleAxisd(rotation(y)).angle();
  std::printf("gough_stewart free fall (task space): max |T+V - E0| %.2e J, max T %.3e J, p moved to (%.4f, %.4f, "
              "%.4f), turned %.4f rad, min platform cond %.3f\n",
              worst, t_max, y[0], y[1], y[2], angle, min_cond);
  CHECK(t_max > 1e-1);  // it did fall
  CHECK(min_cond > 0.02);
  CHECK(y[2] < p0.z() - 0.01);  // it fell by more than 1 cm
  CHECK(worst < 1e-11 * t_max);
}

TEST_CASE("gough_stewart fdm: a simulator integrating (s, sd) with accelerations(fdm) keeps energy and closures",
          "[physics][gough_stewart][fdm][energy]") {
  // y = (s, sd, W), as a simulator linking the kernel holds (s, sd); W, the
  // work of the forces minus the dissipated energy, integrated alongside.
  auto run = [](const GoughStewartParams& p, const double* gamma) {
    GoughStewartState st;
    REQUIRE(inverse_kinematics(pose(p0, Mat3::Identity(), v0, w0), st));
    return fdm_checks::simulate<Kernel>(
        p, gamma, st.s.data(), st.sd.data(), steps, dt,
        [](const double* s, const double* sd, double* ds) {
          // Struts' x, d and p: their rates; R: R_dot = [omega]x R.
          for (int i = 0; i < off_R; ++i) ds[i] = sd[i];
          const Mat3 dR = skew(load3(sd, off_w)) * load_R(s);
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) ds[off_R + 3 * r + c] = dR(r, c);
        },
        [&](const double* s, const double* sd) {
          const GoughStewartState o = oracle_state(s, sd);
          return input_power(gamma, o) - dissipated_power(o, p);
        },
        [&](const double* s, const double* sd) {
          const Energies e = energies(oracle_state(s, sd), p);
          return fdm_checks::TV{e.T, e.V};
        });
  };
  const double zero[n_actuators] = {0, 0, 0, 0, 0, 0};
  auto r = run(GoughStewartParams{}.without_friction(), zero);
  Vec3 pe = load3(r.s.data(), off_p);
  std::printf("gough_stewart free fall (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max residual %.2e, p -> "
              "(%.4f, %.4f, %.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y(), pe.z());
  CHECK(r.t_max > 1e-1);
  CHECK(r.worst_energy < 1e-11 * r.t_max);
  CHECK(r.worst_residual < 1e-10);
  CHECK(pe.z() < p0.z() - 0.01);  // it fell

  // Viscous friction (actuators, base joints, tips; Coulomb off) and
  // constant forces: energy change = work - dissipation.
  GoughStewartParams viscous = GoughStewartParams{}.without_friction();
  viscous.fv = GoughStewartParams{}.fv;
  viscous.fu = GoughStewartParams{}.fu;
  viscous.ft = GoughStewartParams{}.ft;
  const double forces[n_actuators] = {30.0, 10.0, 25.0, 5.0, 20.0, 15.0};
  r = run(viscous, forces);
  pe = load3(r.s.data(), off_p);
  std::printf("gough_stewart driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max residual %.2e, p -> "
              "(%.4f, %.4f, %.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y(), pe.z());
  CHECK(r.t_max > 1e-2);
  CHECK(r.worst_energy < 1e-11 * r.t_max);
  CHECK(r.worst_residual < 1e-10);
}
