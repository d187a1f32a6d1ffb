// Parallel singularity of the Gough–Stewart platform on a real pose: at home
// height, rotating the platform about the vertical by about ±90° makes the
// 6×6 A (columns (x_i, r_i × x_i), the transposed inverse Jacobian)
// singular (Fichter's singularity). The yaw is found by bisection on det A;
// there the kernel must report platform_singular with zero forces through
// both entry points, and around it the status must follow the documented
// dimensionless threshold (|det| of A with unit-norm columns < 1e-9), as the
// reference computes it. The struts have κ = x·x = 1: never leg singular.
#include "gough_stewart_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;

namespace {

PoseMotion yawed_pose(double yaw) {
  PoseMotion m;
  const double ang[3] = {0.0, 0.0, yaw}, angd[3] = {0.03, -0.02, 0.05}, angdd[3] = {0.4, 0.3, -0.2};
  m.p = Vec3(home_p[0], home_p[1], home_p[2]);
  m.v = Vec3(0.02, -0.03, 0.01);
  m.a = Vec3(0.5, 0.2, -0.4);
  euler_zyx(ang, angd, angdd, m);
  return m;
}

// det A (unscaled) and |det A| / Π ‖col‖ for a pose.
void det_A(const PoseMotion& m, double& det, double& scaled) {
  Mat6 A;
  double scale = 1.0;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 r = m.R * attach(i);
    const Vec3 x = (m.p + r - base_point(i)).normalized();
    A.col(i).head<3>() = x;
    A.col(i).tail<3>() = r.cross(x);
    scale *= A.col(i).norm();
  }
  det = A.partialPivLu().determinant();
  scaled = std::abs(det) / scale;
}

double singular_yaw(double lo, double hi) {
  double dlo, dhi, s;
  det_A(yawed_pose(lo), dlo, s);
  det_A(yawed_pose(hi), dhi, s);
  REQUIRE(dlo * dhi < 0.0);
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    double dm;
    det_A(yawed_pose(mid), dm, s);
    if ((dm < 0.0) == (dlo < 0.0)) { lo = mid; dlo = dm; } else { hi = mid; }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("gough_stewart kernel: Fichter's singular pose gives platform_singular and zero forces",
          "[physics][gough_stewart][status]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double sgn : {+1.0, -1.0}) {
    const double yaw = sgn > 0 ? singular_yaw(1.5, 1.65) : -singular_yaw(1.5, 1.65);
    double det, scaled;
    det_A(yawed_pose(yaw), det, scaled);
    std::printf("[gough_stewart singular] yaw %.15f rad: |det A|/prod|col| = %.3e\n", yaw, scaled);
    REQUIRE(scaled < 1e-12);
    GoughStewartState st;
    REQUIRE(inverse_kinematics(yawed_pose(yaw), st));
    double g[6], gc[6], gr[6];
    for (int k = 0; k < 6; ++k) g[k] = gc[k] = nan;
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kk::Params{}, g) == kk::Status::platform_singular);
    CHECK(kedyn_gough_stewart_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 2);
    CHECK(reference_idm_state(st, GoughStewartParams{}, gr) == 2);
    for (int k = 0; k < 6; ++k) {
      CHECK(g[k] == 0.0);
      CHECK(gc[k] == 0.0);
      CHECK(gr[k] == 0.0);
    }
  }
}

TEST_CASE("gough_stewart kernel: status around the singular pose follows the 1e-9 threshold",
          "[physics][gough_stewart][status]") {
  const double yaw0 = singular_yaw(1.5, 1.65);
  int checked = 0, singular = 0, regular = 0;
  for (int k = 1; k <= 14; ++k) {
    for (double sgn : {+1.0, -1.0}) {
      const double yaw = yaw0 + sgn * std::pow(10.0, -k);
      double det, scaled;
      det_A(yawed_pose(yaw), det, scaled);
      if (std::abs(scaled / 1e-9 - 1.0) < 0.05) continue;  // too close to the threshold to call
      GoughStewartState st;
      REQUIRE(inverse_kinematics(yawed_pose(yaw), st));
      double g[6];
      const kk::Status status = kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kk::Params{}, g);
      const kk::Status expected = scaled < 1e-9 ? kk::Status::platform_singular : kk::Status::ok;
      INFO("yaw offset " << sgn * std::pow(10.0, -k) << ", scaled det " << scaled);
      CHECK(status == expected);
      if (status != kk::Status::ok) {
        for (double v : g) CHECK(v == 0.0);
        ++singular;
      } else {
        for (double v : g) CHECK(std::isfinite(v));
        ++regular;
      }
      ++checked;
    }
  }
  std::printf("[gough_stewart singular] threshold sweep: %d poses, %d singular, %d regular\n", checked, singular, regular);
  CHECK(singular > 0);
  CHECK(regular > 0);
}
