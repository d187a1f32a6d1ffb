// The external wrench (idm_wrench, fdm_wrench) and the Jacobian (jacobian)
// of every bundled robot against physics that shares no code with the
// generator: one table-driven suite over the traits of wrench_robots.hpp,
// on seeded random consistent states (moving and at rest) of several
// parameter sets.
//  1. J against central differences (8th order) of the joint coordinates
//     along each retained twist direction, the perturbed poses rebuilt by
//     the oracle's inverse kinematics; leg_singular and zeros at a leg
//     singularity.
//  2. Virtual work: J_fdᵀ (Γ_W − Γ_0) = −W on the retained twist components
//     (the wrench's power W·Ẋ), at rest and in motion, and Γ_W − Γ_0 the same
//     in both; the wrench entries outside the retained ones (plane: out of
//     plane; translating platform: the moment) do not change Γ at all.
//  3. A zero wrench gives idm (and fdm) to rounding; fdm_wrench(Γ_W, W)
//     returns the state's platform acceleration; the C ABI equals the C++
//     entry points to the bit.
//  4. idm_wrench against the oracle's reference idm with the same wrench on
//     its platform balance (and that reference satisfies check 2 itself).
//  5. Mutations (J with the wrong sign, W's components permuted, J's rows
//     swapped) make checks 1 and 2 fail by far: the suite is not vacuous.
#include "wrench_robots.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>

using namespace kedyn_physics::wrench;
using kedyn_physics::common::uniform;

#define KEDYN_WRENCH_ROBOTS \
  FiveBarRobot, RRR3Robot, DeltaRobot, OrthoglideRobot, GoughStewartRobot, H4Robot, QuattroRobot

namespace {

constexpr double tol_jacobian = 1e-7;      // check 1, relative
constexpr double tol_virtual_work = 1e-7;  // check 2, relative to |W|
constexpr double tol_motion = 1e-10;       // Γ_W − Γ_0 in motion vs at rest, relative
constexpr double tol_round_trip = 1e-10;   // check 3, relative
// check 3: a zero wrench is one more term, 0, in sums the generator
// associates on its own (opt/reassociate): equal to rounding, not in bits
constexpr double tol_zero_wrench = 1e-13;
constexpr double tol_reference = 1e-12;    // check 4, relative
constexpr double caught = 1e-3;            // check 5: a mutant's residual must exceed this

// 8th-order central first derivative from samples f(±k h), k = 1..4.
double diff8(const double f_plus[4], const double f_minus[4], double h) {
  static constexpr double c[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  double d = 0.0;
  for (int k = 0; k < 4; ++k) d += c[k] * (f_plus[k] - f_minus[k]);
  return d / h;
}

// ‖a − b‖∞ / ‖b‖∞ (b the reference); NaN-safe (NaN → +inf).
double rel_dev(const double* a, const double* b, int n) {
  double d = 0.0, m = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = std::abs(a[k] - b[k]);
    d = (e == e && d == d) ? std::max(d, e) : HUGE_VAL;
    m = std::max(m, std::abs(b[k]));
  }
  const double r = d / (m > 0.0 ? m : 1.0);
  return r == r ? r : HUGE_VAL;
}

// ‖a − b‖∞ / max(‖b‖∞, floor): relative, but to `floor` near zero (a
// static state's xdd is zero, up to the rounding of terms of size g0).
double scaled_dev(const double* a, const double* b, int n, double floor) {
  double d = 0.0, m = floor;
  for (int k = 0; k < n; ++k) {
    const double e = std::abs(a[k] - b[k]);
    d = (e == e && d == d) ? std::max(d, e) : HUGE_VAL;
    m = std::max(m, std::abs(b[k]));
  }
  return d / m;
}

bool same_bits(const double* a, const double* b, int n) {
  for (int k = 0; k < n; ++k)
    if (!(a[k] == b[k])) return false;
  return true;
}

template <class R>
using JacobianArray = std::array<double, R::n_actuators * R::n_dof>;

// J_fd(i, k) = ∂q_i/∂X_k by 8th-order central differences of the joint
// coordinates, the pose moved by ±j h along twist component k.
template <class R>
bool fd_jacobian(const typename R::State& st, const typename R::Params& p, double* J) {
  for (int k = 0; k < R::n_dof; ++k) {
    const double h = R::step(k);
    double fp[R::n_actuators][4], fm[R::n_actuators][4];
    for (int j = 1; j <= 4; ++j) {
      typename R::State plus, minus;
      if (!R::perturbed(st, p, k, j * h, plus) || !R::perturbed(st, p, k, -j * h, minus)) return false;
      for (int i = 0; i < R::n_actuators; ++i) {
        fp[i][j - 1] = R::joint_delta(st, plus, i);
        fm[i][j - 1] = R::joint_delta(st, minus, i);
      }
    }
    for (int i = 0; i < R::n_actuators; ++i) J[i * R::n_dof + k] = diff8(fp[i], fm[i], h);
  }
  return true;
}

// Every entry random: forces (entries 0..2) like the robot's weight, moments
// (3..5) like the weight times a lever.
template <class R>
void random_wrench(std::mt19937& rng, const typename R::Params& p, double* w) {
  for (int e = 0; e < R::n_wrench; ++e) {
    const double scale = e < 3 ? R::force_scale(p) : R::moment_scale(p);
    w[e] = uniform(rng, -scale, scale);
  }
}

// max_k |Σ_i J(i, k) ΔΓ_i + W_retained(k)| / max_k |W_retained(k)|: zero when
// the efforts' change balances the wrench's power on every retained twist
// component. NaN → +inf.
template <class R>
double virtual_work_residual(const double* J, const double* dG, const double* w) {
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < R::n_dof; ++k) {
    double r = w[R::retained[k]];
    for (int i = 0; i < R::n_actuators; ++i) r += J[i * R::n_dof + k] * dG[i];
    worst = (r == r && worst == worst) ? std::max(worst, std::abs(r)) : HUGE_VAL;
    scale = std::max(scale, std::abs(w[R::retained[k]]));
  }
  const double rel = worst / (scale > 0.0 ? scale : 1.0);
  return rel == rel ? rel : HUGE_VAL;
}

// Γ_W − Γ_0 from the kernel (C++ entry points).
template <class R>
void kernel_delta_gamma(const typename R::State& st, const typename R::KernelParams& kp, const double* w,
                        double* dG) {
  double g0[R::n_actuators], gw[R::n_actuators];
  REQUIRE(R::idm(st, kp, g0) == 0);
  REQUIRE(R::idm_wrench(st, kp, w, gw) == 0);
  for (int i = 0; i < R::n_actuators; ++i) dG[i] = gw[i] - g0[i];
}

}  // namespace

// ---------------------------------------------------------------------------
// 1. Jacobian
// ---------------------------------------------------------------------------
TEMPLATE_TEST_CASE("jacobian: the kernel's J against finite differences of the joint coordinates",
                   "[physics][wrench][jacobian]", KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  std::mt19937 rng(20261u);
  double worst = 0.0;
  int n = 0;
  for (const auto& p : R::param_sets(rng)) {
    const typename R::KernelParams kp = R::kparams(p);
    for (int k = 0; k < 40; ++k) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, k % 4 != 0));
      JacobianArray<R> J, Jfd;
      REQUIRE(R::jacobian(st, kp, J.data()) == 0);
      REQUIRE(fd_jacobian<R>(st, p, Jfd.data()));
      worst = std::max(worst, rel_dev(J.data(), Jfd.data(), static_cast<int>(J.size())));
      ++n;
    }
  }
  std::printf("[wrench %s] 1 jacobian vs finite differences: %d states, max rel dev %.3e\n", R::name, n, worst);
  CHECK(worst <= tol_jacobian);
}

TEMPLATE_TEST_CASE("jacobian: leg_singular and zeros at a leg singularity", "[physics][wrench][jacobian][status]",
                   KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  if (!R::has_leg_singularity) {
    std::printf("[wrench %s] 1 jacobian at a leg singularity: n/a (kappa = 1 on every strut)\n", R::name);
    return;
  }
  std::mt19937 rng(20262u);
  const typename R::Params p{};
  const typename R::KernelParams kp = R::kparams(p);
  double pa[R::n_params];
  p.to_array(pa);
  int cases = 0;
  for (int leg = 0; leg < R::n_legs; ++leg) {
    for (int rep = 0; rep < 5; ++rep) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, true));
      R::make_leg_singular(st, leg);
      JacobianArray<R> J, Jc;
      J.fill(std::nan(""));
      Jc.fill(std::nan(""));
      INFO("leg " << leg + 1);
      CHECK(R::jacobian(st, kp, J.data()) == 1);
      CHECK(R::jacobian_c(st, pa, Jc.data()) == 1);
      for (std::size_t e = 0; e < J.size(); ++e) {
        CHECK(J[e] == 0.0);
        CHECK(Jc[e] == 0.0);
      }
      ++cases;
    }
  }
  std::printf("[wrench %s] 1 jacobian at a leg singularity: %d states, leg_singular and zeros (C++ and C)\n",
              R::name, cases);
}

// ---------------------------------------------------------------------------
// 2. Virtual work
// ---------------------------------------------------------------------------
TEMPLATE_TEST_CASE("wrench: J_fd^T (Gamma_W - Gamma_0) = -W on the retained twist, at rest and in motion",
                   "[physics][wrench][virtual_work]", KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  std::mt19937 rng(20263u);
  double worst_moving = 0.0, worst_rest = 0.0, worst_motion = 0.0;
  int n = 0, ignored_differ = 0, ignored_checked = 0;
  for (const auto& p : R::param_sets(rng)) {
    const typename R::KernelParams kp = R::kparams(p);
    for (int k = 0; k < 40; ++k) {
      typename R::State st, rest;
      REQUIRE(R::draw(rng, p, st, true));
      REQUIRE(R::at_rest(st, p, rest));
      double w[R::n_wrench];
      random_wrench<R>(rng, p, w);
      JacobianArray<R> Jfd;
      REQUIRE(fd_jacobian<R>(st, p, Jfd.data()));
      double dG[R::n_actuators], dG_rest[R::n_actuators];
      kernel_delta_gamma<R>(st, kp, w, dG);
      kernel_delta_gamma<R>(rest, kp, w, dG_rest);
      worst_moving = std::max(worst_moving, virtual_work_residual<R>(Jfd.data(), dG, w));
      worst_rest = std::max(worst_rest, virtual_work_residual<R>(Jfd.data(), dG_rest, w));
      worst_motion = std::max(worst_motion, rel_dev(dG, dG_rest, R::n_actuators));
      ++n;

      // The entries outside the retained ones: zero, or large random values,
      // give the same Γ to the bit.
      if (!R::ignored.empty()) {
        double gw[R::n_actuators];
        REQUIRE(R::idm_wrench(st, kp, w, gw) == 0);
        for (int variant = 0; variant < 2; ++variant) {
          double w2[R::n_wrench];
          std::copy(w, w + R::n_wrench, w2);
          for (int e : R::ignored) w2[e] = variant == 0 ? 0.0 : uniform(rng, -1e3, 1e3) * R::force_scale(p);
          double g2[R::n_actuators];
          REQUIRE(R::idm_wrench(st, kp, w2, g2) == 0);
          if (!same_bits(g2, gw, R::n_actuators)) ++ignored_differ;
          ++ignored_checked;
        }
      }
    }
  }
  std::printf("[wrench %s] 2 virtual work, J_fd: %d states, max rel residual moving %.3e, at rest %.3e; "
              "Gamma_W - Gamma_0 moving vs rest %.3e; ignored entries (%zu): %d/%d differ\n",
              R::name, n, worst_moving, worst_rest, worst_motion, R::ignored.size(), ignored_differ,
              ignored_checked);
  CHECK(worst_moving <= tol_virtual_work);
  CHECK(worst_rest <= tol_virtual_work);
  CHECK(worst_motion <= tol_motion);
  CHECK(ignored_differ == 0);
}

// ---------------------------------------------------------------------------
// 3. Zero wrench, fdm round trip, C ABI
// ---------------------------------------------------------------------------
TEMPLATE_TEST_CASE("wrench: zero wrench is idm/fdm, fdm_wrench inverts idm_wrench, C ABI equals C++",
                   "[physics][wrench][fdm][abi]", KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  std::mt19937 rng(20264u);
  double worst_rt = 0.0, worst_zero_idm = 0.0, worst_zero_fdm = 0.0;
  int n = 0, idm_differ = 0, fdm_differ = 0, abi_differ = 0, null_differ = 0;
  const auto sets = R::param_sets(rng);
  for (std::size_t set = 0; set < sets.size(); ++set) {
    const typename R::Params& p = sets[set];
    const typename R::KernelParams kp = R::kparams(p);
    double pa[R::n_params];
    p.to_array(pa);
    for (int k = 0; k < 50; ++k) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, k % 5 != 0));
      const double zero[R::n_wrench] = {};
      double g[R::n_actuators], gz[R::n_actuators];
      REQUIRE(R::idm(st, kp, g) == 0);
      REQUIRE(R::idm_wrench(st, kp, zero, gz) == 0);
      if (!same_bits(g, gz, R::n_actuators)) ++idm_differ;
      worst_zero_idm = std::max(worst_zero_idm, rel_dev(gz, g, R::n_actuators));
      double x0[R::n_xdd], xz[R::n_xdd];
      REQUIRE(R::fdm(st, kp, g, x0) == 0);
      REQUIRE(R::fdm_wrench(st, kp, g, zero, xz) == 0);
      if (!same_bits(x0, xz, R::n_xdd)) ++fdm_differ;
      worst_zero_fdm = std::max(worst_zero_fdm, scaled_dev(xz, x0, R::n_xdd, p.g0));

      // Γ_W that moves the state against W; fdm_wrench gives its acceleration back.
      double w[R::n_wrench];
      random_wrench<R>(rng, p, w);
      double gw[R::n_actuators], xdd[R::n_xdd], acc[R::n_xdd];
      REQUIRE(R::idm_wrench(st, kp, w, gw) == 0);
      REQUIRE(R::fdm_wrench(st, kp, gw, w, xdd) == 0);
      R::platform_acc(st, acc);
      worst_rt = std::max(worst_rt, rel_dev(xdd, acc, R::n_xdd));

      // C ABI with the parameter array, and with NULL for the defaults.
      double gc[R::n_actuators], xc[R::n_xdd];
      JacobianArray<R> J, Jc;
      REQUIRE(R::jacobian(st, kp, J.data()) == 0);
      REQUIRE(R::idm_wrench_c(st, pa, w, gc) == 0);
      REQUIRE(R::fdm_wrench_c(st, pa, gw, w, xc) == 0);
      REQUIRE(R::jacobian_c(st, pa, Jc.data()) == 0);
      if (!same_bits(gc, gw, R::n_actuators) || !same_bits(xc, xdd, R::n_xdd) ||
          !same_bits(Jc.data(), J.data(), static_cast<int>(J.size())))
        ++abi_differ;
      if (set == 0) {  // the defaults
        REQUIRE(R::idm_wrench_c(st, nullptr, w, gc) == 0);
        REQUIRE(R::fdm_wrench_c(st, nullptr, gw, w, xc) == 0);
        REQUIRE(R::jacobian_c(st, nullptr, Jc.data()) == 0);
        if (!same_bits(gc, gw, R::n_actuators) || !same_bits(xc, xdd, R::n_xdd) ||
            !same_bits(Jc.data(), J.data(), static_cast<int>(J.size())))
          ++null_differ;
      }
      ++n;
    }
  }
  std::printf("[wrench %s] 3 zero wrench: idm %d/%d (max rel dev %.3e), fdm %d/%d (%.3e) states differ in bits; "
              "fdm_wrench round trip max rel dev %.3e; C ABI vs C++: %d (params), %d (NULL) states differ in bits\n",
              R::name, idm_differ, n, worst_zero_idm, fdm_differ, n, worst_zero_fdm, worst_rt, abi_differ,
              null_differ);
  CHECK(worst_zero_idm <= tol_zero_wrench);
  CHECK(worst_zero_fdm <= tol_zero_wrench);
  CHECK(worst_rt <= tol_round_trip);
  CHECK(abi_differ == 0);
  CHECK(null_differ == 0);
}

// ---------------------------------------------------------------------------
// 4. Reference model
// ---------------------------------------------------------------------------
TEMPLATE_TEST_CASE("wrench: idm_wrench against the reference model with the same wrench",
                   "[physics][wrench][reference]", KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  std::mt19937 rng(20265u);
  double worst = 0.0, worst_ref_vw = 0.0;
  int n = 0, ref_ignored_differ = 0;
  for (const auto& p : R::param_sets(rng)) {
    const typename R::KernelParams kp = R::kparams(p);
    for (int k = 0; k < 50; ++k) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, true));
      double w[R::n_wrench];
      random_wrench<R>(rng, p, w);
      double gk[R::n_actuators], gr[R::n_actuators], gr0[R::n_actuators];
      REQUIRE(R::idm_wrench(st, kp, w, gk) == 0);
      REQUIRE(R::reference(st, p, w, gr) == 0);
      worst = std::max(worst, rel_dev(gk, gr, R::n_actuators));
      // The reference's own wrench obeys virtual work (every 5th state: the
      // finite-difference Jacobian is the expensive part).
      REQUIRE(R::reference(st, p, nullptr, gr0) == 0);
      if (k % 5 == 0) {
        JacobianArray<R> Jfd;
        REQUIRE(fd_jacobian<R>(st, p, Jfd.data()));
        double dG[R::n_actuators];
        for (int i = 0; i < R::n_actuators; ++i) dG[i] = gr[i] - gr0[i];
        worst_ref_vw = std::max(worst_ref_vw, virtual_work_residual<R>(Jfd.data(), dG, w));
      }
      if (!R::ignored.empty()) {
        double w2[R::n_wrench], g2[R::n_actuators];
        std::copy(w, w + R::n_wrench, w2);
        for (int e : R::ignored) w2[e] = 0.0;
        REQUIRE(R::reference(st, p, w2, g2) == 0);
        if (!same_bits(g2, gr, R::n_actuators)) ++ref_ignored_differ;
      }
      ++n;
    }
  }
  std::printf("[wrench %s] 4 kernel idm_wrench vs reference: %d moving states, max rel dev %.3e; "
              "reference's virtual work residual %.3e\n",
              R::name, n, worst, worst_ref_vw);
  CHECK(worst <= tol_reference);
  CHECK(worst_ref_vw <= tol_virtual_work);
  CHECK(ref_ignored_differ == 0);
}

// ---------------------------------------------------------------------------
// 5. Mutations
// ---------------------------------------------------------------------------
TEMPLATE_TEST_CASE("wrench: mutants of J and W make the checks fail", "[physics][wrench][mutation]",
                   KEDYN_WRENCH_ROBOTS) {
  using R = TestType;
  std::mt19937 rng(20266u);
  double kernel_j = 0.0;                                         // the unmutated kernel J in check 2
  double min_sign = HUGE_VAL, min_perm = HUGE_VAL, min_rows = HUGE_VAL;  // the mutants, each state
  int n = 0;
  for (const auto& p : R::param_sets(rng)) {
    const typename R::KernelParams kp = R::kparams(p);
    for (int k = 0; k < 20; ++k) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, true));
      double w[R::n_wrench];
      random_wrench<R>(rng, p, w);
      JacobianArray<R> J, Jfd;
      REQUIRE(R::jacobian(st, kp, J.data()) == 0);
      REQUIRE(fd_jacobian<R>(st, p, Jfd.data()));
      double dG[R::n_actuators];
      kernel_delta_gamma<R>(st, kp, w, dG);
      kernel_j = std::max(kernel_j, virtual_work_residual<R>(J.data(), dG, w));

      // The kernel's J with the wrong sign in check 2.
      JacobianArray<R> Jneg;
      for (std::size_t e = 0; e < J.size(); ++e) Jneg[e] = -J[e];
      min_sign = std::min(min_sign, virtual_work_residual<R>(Jneg.data(), dG, w));

      // W's retained components cycled before the kernel sees them.
      double wp[R::n_wrench];
      std::copy(w, w + R::n_wrench, wp);
      for (int c = 0; c < R::n_dof; ++c) wp[R::retained[c]] = w[R::retained[(c + 1) % R::n_dof]];
      double dGp[R::n_actuators];
      kernel_delta_gamma<R>(st, kp, wp, dGp);
      min_perm = std::min(min_perm, virtual_work_residual<R>(Jfd.data(), dGp, w));

      // The kernel's J with two actuators' rows swapped in check 1.
      JacobianArray<R> Jswap = J;
      for (int c = 0; c < R::n_dof; ++c) std::swap(Jswap[c], Jswap[R::n_dof + c]);
      min_rows = std::min(min_rows, rel_dev(Jswap.data(), Jfd.data(), static_cast<int>(J.size())));
      ++n;
    }
  }
  std::printf("[wrench %s] 5 mutants, %d states: kernel J in check 2 %.3e (passes); smallest residual with -J "
              "%.3e, with W permuted %.3e, J rows swapped in check 1 %.3e (all must exceed %.0e)\n",
              R::name, n, kernel_j, min_sign, min_perm, min_rows, caught);
  CHECK(kernel_j <= tol_virtual_work);
  CHECK(min_sign > caught);
  CHECK(min_perm > caught);
  CHECK(min_rows > caught);
}
