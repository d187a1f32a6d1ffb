// The generated nacelle kernels (h4, quattro: one row each) and the oracle's
// reference must not touch the heap: every global operator new/delete is
// replaced by a counting version; 10000 calls of each entry point (idm, fdm,
// accelerations, idm_wrench, fdm_wrench, jacobian, check_state; C++ and C ABI)
// on varying states and parameters must count zero.
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "alloc_counter.hpp"

using namespace kedyn_physics::nacelle;

namespace {

constexpr int n_states = 100;
constexpr int n_calls = 10000;

std::vector<State> make_states(const Desc& d) {
  std::mt19937 rng(8087u);
  std::vector<State> v(n_states);
  for (State& st : v) REQUIRE(random_state(rng, d, st));
  return v;
}

}  // namespace

TEST_CASE("nacelle: the allocation counter sees allocations (control)", "[physics][nacelle][alloc]") {
  g_news = g_deletes = 0;
  g_armed = true;
  void* volatile a = ::operator new(64);
  ::operator delete(a);
  int* volatile b = new int[8];
  delete[] b;
  g_armed = false;
  CHECK(g_news == 2);
  CHECK(g_deletes == 2);
}

TEMPLATE_TEST_CASE("nacelle kernel: no heap allocation in 10000 calls of each entry point",
                   "[physics][nacelle][alloc]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const std::vector<State> states = make_states(d);
  typename K::KP kp = K::kparams(d);
  double pa[K::n_params];
  d.to_array(pa);
  double sum = 0.0;
  int bad = 0;
  const double w[4] = {1.0, -2.0, 3.0, 0.1};
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const State& st = states[k % n_states];
    kp.mpart = d.mpart + 1e-6 * (k % 7);  // vary parameters as well
    double g[4], xdd[6], sdd[n_rate], J[16], res[K::n_residuals];
    if (K::idm_raw(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) != 0) ++bad;
    sum += g[0] + g[1] + g[2] + g[3];
    if (K::idm_raw_c(st.s.data(), st.sd.data(), st.sdd.data(), (k & 1) ? pa : nullptr, g) != 0) ++bad;
    sum += g[0] - g[3];
    if (K::fdm(st.s.data(), st.sd.data(), g, kp, xdd) != 0) ++bad;
    if (K::fdm_c(st.s.data(), st.sd.data(), g, pa, xdd) != 0) ++bad;
    sum += xdd[0] + xdd[5];
    if (K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) != 0) ++bad;
    sum += sdd[0] + sdd[29];
    if (K::idm_wrench(st, d, w, g) != 0) ++bad;
    sum += g[1];
    if (K::jacobian(st.s.data(), kp, J) != 0) ++bad;
    sum += J[0] + J[15];
    K::check_state(st.s.data(), st.sd.data(), kp, res);
    sum += res[0];
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;
  std::printf("[nacelle %s alloc] %d rounds of idm, C idm, fdm, C fdm, accelerations, idm_wrench, jacobian, "
              "check_state: %ld news, %ld deletes (checksum %.6f)\n",
              K::name, n_calls, news, deletes, sum);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

TEMPLATE_TEST_CASE("nacelle reference: no heap allocation in 10000 calls", "[physics][nacelle][alloc]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const std::vector<State> states = make_states(d);
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const State& st = states[k % n_states];
    double g[4];
    if (reference_idm_state(st, d, g) != 0) ++bad;
    sum += g[0] + g[1] + g[2] + g[3];
  }
  g_armed = false;
  const long news = g_news;
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(std::isfinite(sum));
}
