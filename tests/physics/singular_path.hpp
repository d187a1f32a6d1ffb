// Machinery of the singular-path tests (test_<robot>_singular_path.cpp):
// trajectories driven THROUGH a leg (serial) or a platform (parallel)
// singularity, sampled densely, with the status of docs/kernel-api.md checked against
// the test's OWN dimensionless measures. Oracle side only: no generator code.
//
//   * J2: a truncated Taylor number (value, first, second derivative in the
//     path parameter t). Building a state from joint-space or Cartesian
//     functions of t with J2 gives rates and accelerations that are exact
//     derivatives of the positions (consistent states), also exactly at a
//     leg singularity, where the velocity closure cannot be solved.
//   * V3: a 3-vector of J2.
//   * check_path(): samples a path (uniform grid, the singular parameter t*,
//     t* ± 10^-k, points where the measure is exactly 1e-8 and 1e-10), and
//     checks (a) finite outputs through both entry points, (b) status ok and
//     agreement with the Eigen reference away from t*, (c) the expected
//     status and exact zeros near t*, (d) the status flips where the test's
//     measure crosses 1e-9 (located by bisection on the kernel's status), and
//     (e) |Γ|·measure stays bounded as the path approaches t*.
// Include after <catch2/catch.hpp>.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace kedyn_physics {
namespace singular_path {

// Documented threshold of both measures (docs/kernel-api.md, generated *_idm.hpp).
inline constexpr double threshold = 1e-9;

// ---------------------------------------------------------------------------
// Second-order jets
// ---------------------------------------------------------------------------
struct J2 {
  double v = 0.0, d = 0.0, dd = 0.0;
  J2() = default;
  J2(double value) : v(value) {}  // NOLINT: constants convert implicitly
  J2(double value, double d1, double d2) : v(value), d(d1), dd(d2) {}
};
inline J2 operator+(const J2& a, const J2& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline J2 operator-(const J2& a, const J2& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline J2 operator-(const J2& a) { return {-a.v, -a.d, -a.dd}; }
inline J2 operator*(const J2& a, const J2& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
// f(a) from f, f', f'' at a.v.
inline J2 chain(const J2& a, double f0, double f1, double f2) {
  return {f0, f1 * a.d, f2 * a.d * a.d + f1 * a.dd};
}
inline J2 inv(const J2& a) { return chain(a, 1.0 / a.v, -1.0 / (a.v * a.v), 2.0 / (a.v * a.v * a.v)); }
inline J2 operator/(const J2& a, const J2& b) { return a * inv(b); }
inline J2 sqrt(const J2& a) {
  const double r = std::sqrt(a.v);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}
inline J2 sin(const J2& a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
inline J2 cos(const J2& a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }
// The path parameter itself.
inline J2 param(double t) { return {t, 1.0, 0.0}; }
// c0 + c1 t + c2 t² + c3 t³ (smooth test paths).
inline J2 poly(const J2& t, double c0, double c1, double c2 = 0.0, double c3 = 0.0) {
  return c0 + t * (c1 + t * (c2 + t * c3));
}

struct V3 {
  J2 x, y, z;
  J2& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }
  const J2& operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
};
inline V3 vec(double a, double b, double c) { return {J2(a), J2(b), J2(c)}; }
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const J2& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline J2 dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline J2 norm(const V3& a) { return sqrt(dot(a, a)); }
inline V3 normalized(const V3& a) { return inv(norm(a)) * a; }

// Value, rate and acceleration of a jet vector into the kernel's arrays at offset o.
template <class State>
void put3(State& st, int o, const V3& a) {
  for (int c = 0; c < 3; ++c) {
    st.s[o + c] = a[c].v;
    st.sd[o + c] = a[c].d;
    st.sdd[o + c] = a[c].dd;
  }
}
template <class State>
void put1(State& st, int o, const J2& a) {
  st.s[o] = a.v;
  st.sd[o] = a.d;
  st.sdd[o] = a.dd;
}

// ---------------------------------------------------------------------------
// One evaluated path point
// ---------------------------------------------------------------------------
template <int K>
struct Eval {
  bool built = false;            // the test's inverse kinematics closed
  double m_leg = HUGE_VAL;       // min over legs of |κ|/‖g‖ (test's own)
  double m_plat = HUGE_VAL;      // |det| of A with unit-norm columns (test's own)
  int st_cpp = -1, st_c = -1, st_ref = -1;
  double g[K], gc[K], gr[K];     // C++ entry point, C ABI, Eigen reference
  Eval() {
    for (int k = 0; k < K; ++k) g[k] = gc[k] = gr[k] = std::numeric_limits<double>::quiet_NaN();
  }
};

template <int K>
double inf_norm(const double* a) {
  double n = 0.0;
  for (int k = 0; k < K; ++k) n = std::max(n, std::abs(a[k]));
  return n;
}
template <int K>
bool all_finite(const double* a) {
  for (int k = 0; k < K; ++k)
    if (!std::isfinite(a[k])) return false;
  return true;
}
template <int K>
bool all_zero(const double* a) {
  for (int k = 0; k < K; ++k)
    if (!(a[k] == 0.0)) return false;
  return true;
}
// ‖a − b‖∞ / ‖b‖∞, NaN-safe.
template <int K>
double rel_err(const double* a, const double* b) {
  double d = 0.0;
  for (int k = 0; k < K; ++k) {
    const double e = std::abs(a[k] - b[k]);
    if (!(e == e)) return HUGE_VAL;
    d = std::max(d, e);
  }
  const double n = inf_norm<K>(b);
  return d / (n > 0.0 ? n : 1.0);
}

// Status the documented rule gives for the test's measures; -1 when a measure
// is within 5 % of the threshold (too close to call in floating point).
inline int expected_status(double m_leg, double m_plat) {
  auto close = [](double m) { return std::abs(m / threshold - 1.0) < 0.05; };
  if (close(m_leg)) return -1;
  if (m_leg < threshold) return 1;
  if (close(m_plat)) return -1;
  return m_plat < threshold ? 2 : 0;
}

// ---------------------------------------------------------------------------
// The path check
// ---------------------------------------------------------------------------
struct PathSpec {
  const char* label = "";
  double t_lo = -1.0, t_hi = 1.0;   // sampled interval (contains t*)
  double t_star = 0.0;              // singular parameter
  int kind = 1;                     // expected status at t*: 1 leg, 2 platform
  int n_uniform = 400;              // uniform samples
  // Relative agreement with the reference on ok samples:
  //   rel ≤ tol_far + tol_cond / m,  m = min(m_leg, m_plat).
  double tol_far = 1e-11;
  double tol_cond = 1e-12;
  // (e): max over ok samples with m < 1e-3 of |Γ|∞·m must stay below
  // growth_factor × max over ok samples with 1e-3 ≤ m ≤ 1e-1.
  double growth_factor = 2.0;
};

struct PathSummary {
  int samples = 0, ok = 0, singular = 0, skipped_band = 0;
  double max_rel_far = 0.0;        // ok samples with m ≥ 1e-3
  double max_rel_times_m = 0.0;    // all ok samples: rel · m
  double prod_near = 0.0;          // max |Γ|·m, ok samples with m < 1e-3
  double prod_mid = 0.0;           // max |Γ|·m, ok samples with 1e-3 ≤ m ≤ 1e-1
  double gamma_near_max = 0.0;     // max |Γ|, ok samples with m < 1e-3
  // Closest ok sample to t* on each side (outside the 5 % band): offset, measure, |Γ|.
  double last_ok_dt[2] = {0, 0}, last_ok_m[2] = {0, 0}, last_ok_gamma[2] = {0, 0};
  // Where the kernel's status flips (bisection on the status), each side of t*:
  // offset from t* and the test's measure just on the ok and singular side.
  double flip_dt[2] = {0, 0}, flip_m_ok[2] = {0, 0}, flip_m_sing[2] = {0, 0};
};

// eval(t, Eval<K>&): builds the state at t with the test's inverse kinematics,
// fills the test's measures, calls both kernel entry points and the reference.
template <int K, class F>
PathSummary check_path(const PathSpec& spec, const F& eval) {
  PathSummary sum;
  const double ts = spec.t_star;
  auto kind_measure = [&](const Eval<K>& e) { return spec.kind == 1 ? e.m_leg : e.m_plat; };
  auto measure_at = [&](double t) {
    Eval<K> e;
    eval(t, e);
    return kind_measure(e);
  };

  // --- sample parameters ---
  std::vector<double> ts_list;
  for (int k = 0; k < spec.n_uniform; ++k)
    ts_list.push_back(spec.t_lo + (spec.t_hi - spec.t_lo) * (k + 0.5) / spec.n_uniform);
  ts_list.push_back(ts);
  ts_list.push_back(std::nextafter(ts, HUGE_VAL));
  ts_list.push_back(std::nextafter(ts, -HUGE_VAL));
  for (int k = 1; k <= 14; ++k)
    for (double mant : {1.0, 2.0, 5.0})
      for (double sgn : {+1.0, -1.0}) {
        const double t = ts + sgn * mant * std::pow(10.0, -k);
        if (t > spec.t_lo && t < spec.t_hi) ts_list.push_back(t);
      }
  // Points where the test's measure is exactly 1e-8 (must be ok) and 1e-10
  // (must be singular), each side, by bisection on the measure.
  std::vector<double> t_1e8, t_1e10;
  for (int side = 0; side < 2; ++side) {
    const double far = side == 0 ? spec.t_hi : spec.t_lo;
    for (double target : {1e-8, 1e-10}) {
      double a = ts, b = far;  // m(a) < target < m(b)
      REQUIRE(measure_at(a) < target);
      REQUIRE(measure_at(b) > target);
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (a + b);
        if (mid == a || mid == b) break;
        (measure_at(mid) < target ? a : b) = mid;
      }
      // the point on the far side of the target (m ≥ 1e-8 resp. the near side m ≤ 1e-10)
      const double t = target > threshold ? b : a;
      (target > threshold ? t_1e8 : t_1e10).push_back(t);
      ts_list.push_back(t);
    }
  }
  std::sort(ts_list.begin(), ts_list.end());

  // --- evaluate ---
  for (double t : ts_list) {
    Eval<K> e;
    eval(t, e);
    INFO(spec.label << ": t = " << t << " (t - t* = " << t - ts << "), m_leg = " << e.m_leg
                    << ", m_plat = " << e.m_plat << ", status C++/C/ref = " << e.st_cpp << "/" << e.st_c
                    << "/" << e.st_ref);
    REQUIRE(e.built);
    ++sum.samples;
    // (a) finite outputs, both entry points; same status and torques.
    CHECK(all_finite<K>(e.g));
    CHECK(all_finite<K>(e.gc));
    CHECK(e.st_cpp == e.st_c);
    CHECK(rel_err<K>(e.gc, e.g) <= 1e-15);
    const int expect = expected_status(e.m_leg, e.m_plat);
    const double m = std::min(e.m_leg, e.m_plat);
    if (expect < 0) {
      ++sum.skipped_band;
    } else {
      CHECK(e.st_cpp == expect);
      CHECK(e.st_ref == expect);
    }
    if (e.st_cpp != 0) {
      // (c) non-ok: every gamma exactly 0, through both entry points.
      ++sum.singular;
      CHECK(all_zero<K>(e.g));
      CHECK(all_zero<K>(e.gc));
    } else {
      // (b) ok: agreement with the reference, within a conditioning-scaled bound.
      ++sum.ok;
      if (e.st_ref == 0) {
        const double rel = rel_err<K>(e.g, e.gr);
        CHECK(rel <= spec.tol_far + spec.tol_cond / m);
        if (m >= 1e-3) sum.max_rel_far = std::max(sum.max_rel_far, rel);
        sum.max_rel_times_m = std::max(sum.max_rel_times_m, rel * std::min(m, 1.0));
      }
      // (e) growth of |Γ| as the path approaches t*.
      const double km = kind_measure(e);
      const double prod = inf_norm<K>(e.g) * km;
      if (km < 1e-3) {
        sum.prod_near = std::max(sum.prod_near, prod);
        sum.gamma_near_max = std::max(sum.gamma_near_max, inf_norm<K>(e.g));
      } else if (km <= 1e-1) {
        sum.prod_mid = std::max(sum.prod_mid, prod);
      }
      const int side = t > ts ? 0 : 1;
      const double dt = std::abs(t - ts);
      if (expect == 0 && (sum.last_ok_dt[side] == 0.0 || dt < sum.last_ok_dt[side])) {
        sum.last_ok_dt[side] = dt;
        sum.last_ok_m[side] = km;
        sum.last_ok_gamma[side] = inf_norm<K>(e.g);
      }
    }
  }

  // (c) at t* itself the state is singular of the expected kind.
  {
    Eval<K> e;
    eval(ts, e);
    INFO(spec.label << ": at t* = " << ts << ", m_leg = " << e.m_leg << ", m_plat = " << e.m_plat);
    CHECK(kind_measure(e) < 1e-12);
    CHECK(e.st_cpp == spec.kind);
    CHECK(e.st_c == spec.kind);
  }
  // (d) measure 1e-8 → ok, 1e-10 → the expected kind.
  for (double t : t_1e8) {
    Eval<K> e;
    eval(t, e);
    INFO(spec.label << ": measure " << kind_measure(e) << " at t - t* = " << t - ts);
    CHECK(kind_measure(e) >= 1e-8);
    CHECK(kind_measure(e) < 1.01e-8);
    CHECK(e.st_cpp == 0);
    CHECK(e.st_c == 0);
  }
  for (double t : t_1e10) {
    Eval<K> e;
    eval(t, e);
    INFO(spec.label << ": measure " << kind_measure(e) << " at t - t* = " << t - ts);
    CHECK(kind_measure(e) <= 1e-10);
    CHECK(kind_measure(e) > 0.99e-10);
    CHECK(e.st_cpp == spec.kind);
    CHECK(e.st_c == spec.kind);
  }
  // (d) the kernel's own flip point, found by bisection on its status between
  // the 1e-10 and 1e-8 points: the test's measure there is 1e-9.
  for (int side = 0; side < 2; ++side) {
    double a = t_1e10[side], b = t_1e8[side];  // status(a) = kind, status(b) = ok
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (a + b);
      if (mid == a || mid == b) break;
      Eval<K> e;
      eval(mid, e);
      (e.st_cpp == 0 ? b : a) = mid;
    }
    Eval<K> ea, eb;
    eval(a, ea);
    eval(b, eb);
    sum.flip_dt[side] = b - ts;
    sum.flip_m_ok[side] = kind_measure(eb);
    sum.flip_m_sing[side] = kind_measure(ea);
    INFO(spec.label << ": status flips at t - t* = " << b - ts << ", measure " << kind_measure(ea) << " .. "
                    << kind_measure(eb));
    CHECK(ea.st_cpp == spec.kind);
    CHECK(eb.st_cpp == 0);
    CHECK(std::abs(kind_measure(eb) / threshold - 1.0) < 1e-4);
    CHECK(std::abs(kind_measure(ea) / threshold - 1.0) < 1e-4);
  }
  // (e) |Γ| grows at most like 1/measure.
  {
    INFO(spec.label << ": max |G| m near t* = " << sum.prod_near << ", at 1e-3 <= m <= 1e-1: " << sum.prod_mid);
    CHECK(sum.prod_mid > 0.0);
    CHECK(sum.prod_near <= spec.growth_factor * sum.prod_mid);
  }
  CHECK(sum.ok > 0);
  CHECK(sum.singular > 0);

  std::printf(
      "[singular path] %s\n"
      "  samples %d: ok %d, singular %d, within 5%% of the threshold %d\n"
      "  max rel. error vs reference: %.2e (m >= 1e-3), max rel*m %.2e (all ok)\n"
      "  |G|*m: near (m < 1e-3) %.3e, mid (1e-3..1e-1) %.3e; max |G| near %.3e\n"
      "  last ok sample: t-t* = +%.1e m = %.3e |G| = %.3e ; t-t* = -%.1e m = %.3e |G| = %.3e\n"
      "  status flips at t-t* = %+.6e (m %.6e / %.6e) and %+.6e (m %.6e / %.6e)\n",
      spec.label, sum.samples, sum.ok, sum.singular, sum.skipped_band, sum.max_rel_far, sum.max_rel_times_m,
      sum.prod_near, sum.prod_mid, sum.gamma_near_max, sum.last_ok_dt[0], sum.last_ok_m[0], sum.last_ok_gamma[0],
      sum.last_ok_dt[1], sum.last_ok_m[1], sum.last_ok_gamma[1], sum.flip_dt[0], sum.flip_m_ok[0],
      sum.flip_m_sing[0], sum.flip_dt[1], sum.flip_m_ok[1], sum.flip_m_sing[1]);
  return sum;
}

// Root of a signed function f on [a, b] (f(a) f(b) < 0) to the last bit.
template <class F>
double bisect_root(const F& f, double a, double b) {
  double fa = f(a);
  const double fb = f(b);
  REQUIRE(fa * fb < 0.0);
  for (int it = 0; it < 300; ++it) {
    const double mid = 0.5 * (a + b);
    if (mid == a || mid == b) break;
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if ((fm < 0.0) == (fa < 0.0)) { a = mid; fa = fm; } else { b = mid; }
  }
  return std::abs(f(a)) < std::abs(f(b)) ? a : b;
}

}  // namespace singular_path
}  // namespace kedyn_physics
