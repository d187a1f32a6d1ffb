// check_state and noisy measurements (five-bar): residuals vanish on
// consistent states and grow linearly with noise; the torques degrade
// gracefully, their error proportional to the noise.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "five_bar_idm.hpp"
#include "five_bar_model.hpp"

namespace fb = kedyn::five_bar;
namespace fbm = kedyn_physics::five_bar;

namespace {

double norm(const double* v, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

struct Noisy {
  double s[fb::n_state], sd[fb::n_rate], sdd[fb::n_rate];
};

// In-plane noise of size eps on every read entry of s, sd and sdd.
Noisy perturb(const fbm::FiveBarState& st, double eps, std::mt19937& rng) {
  Noisy n;
  for (int i = 0; i < fb::n_state; ++i) {
    const double u = fbm::uniform(rng, -1, 1), v = fbm::uniform(rng, -1, 1), w = fbm::uniform(rng, -1, 1);
    const bool in_plane = i % 3 != 2;
    n.s[i] = st.s[i] + (in_plane ? eps * u : 0);
    n.sd[i] = st.sd[i] + (in_plane ? eps * v : 0);
    n.sdd[i] = st.sdd[i] + (in_plane ? eps * w : 0);
  }
  return n;
}

}  // namespace

TEST_CASE("check_state is zero on consistent states") {
  std::mt19937 rng(7);
  const fbm::FiveBarParams params;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    fbm::FiveBarState st;
    REQUIRE(fbm::random_state(rng, params, st));
    double r[fb::n_residuals];
    fb::check_state(st.s.data(), st.sd.data(), fb::Params{}, r);
    worst = std::max(worst, norm(r, fb::n_residuals));
    double rc[fb::n_residuals];
    kedyn_five_bar_check_state(st.s.data(), st.sd.data(), nullptr, rc);
    for (int i = 0; i < fb::n_residuals; ++i) CHECK(rc[i] == r[i]);
  }
  CHECK(worst < 1e-13);
}

TEST_CASE("residuals and torque errors grow linearly with measurement noise") {
  std::mt19937 rng(11);
  const fbm::FiveBarParams params;
  fb::Params p;
  p.fc = 0;  // Coulomb friction jumps where a rate changes sign: keep the map smooth here
  for (int k = 0; k < 50; ++k) {
    fbm::FiveBarState st;
    REQUIRE(fbm::random_state(rng, params, st, 1.0, 10.0, 0.3));
    double g0[fb::n_actuators];
    REQUIRE(fb::idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g0) == fb::Status::ok);
    double err[2], res[2];
    const double eps[2] = {1e-7, 1e-5};
    for (int e = 0; e < 2; ++e) {
      std::mt19937 same(100 + k);  // the same noise direction at both sizes
      const Noisy n = perturb(st, eps[e], same);
      double g[fb::n_actuators], r[fb::n_residuals];
      REQUIRE(fb::idm(n.s, n.sd, n.sdd, p, g) == fb::Status::ok);
      fb::check_state(n.s, n.sd, p, r);
      const double d[2] = {g[0] - g0[0], g[1] - g0[1]};
      err[e] = norm(d, 2);
      res[e] = norm(r, fb::n_residuals);
      // bounded: torques of order 1 N m move by at most a few hundred times the noise
      CHECK(err[e] < 500 * eps[e] * (1 + norm(g0, 2)));
    }
    // linear: 100 times the noise gives about 100 times the error
    CHECK(err[1] / err[0] == Approx(100).epsilon(0.05));
    CHECK(res[1] / res[0] == Approx(100).epsilon(0.05));
  }
}
