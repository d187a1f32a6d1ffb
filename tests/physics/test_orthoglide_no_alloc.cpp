// The generated Orthoglide kernel (and the reference) must not touch the heap: every
// global operator new/delete is replaced by a counting version, and 10000
// calls on varying states must count zero.
#include "orthoglide_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "alloc_counter.hpp"

using namespace kedyn_physics::orthoglide;
namespace kk = kedyn::orthoglide;

namespace {

constexpr int n_states = 100;
constexpr int n_calls = 10000;

std::vector<OrthoglideState> make_states() {
  std::mt19937 rng(8086u);
  std::vector<OrthoglideState> v(n_states);
  for (OrthoglideState& st : v) REQUIRE(random_state(rng, OrthoglideParams{}, st));
  return v;
}

}  // namespace

TEST_CASE("orthoglide: the allocation counter sees allocations (control)", "[physics][orthoglide][alloc]") {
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

TEST_CASE("orthoglide kernel: no heap allocation in 10000 calls", "[physics][orthoglide][alloc]") {
  const std::vector<OrthoglideState> states = make_states();
  kk::Params kp{};
  double pa[n_params];
  OrthoglideParams{}.to_array(pa);
  double sum = 0.0;
  int bad = 0;

  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const OrthoglideState& st = states[k % n_states];
    kp.mP = 0.4 + 1e-6 * (k % 7);  // vary parameters as well
    double g[3];
    if (kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) != kk::Status::ok) ++bad;
    sum += g[0] + g[1] + g[2];
    if (kedyn_orthoglide_idm(st.s.data(), st.sd.data(), st.sdd.data(), (k & 1) ? pa : nullptr, g) != 0) ++bad;
    sum += g[0] - g[1] + g[2];
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;

  std::printf("[orthoglide alloc] kernel: %d idm + %d C ABI calls, %ld news, %ld deletes (checksum %.6f)\n", n_calls,
              n_calls, news, deletes, sum);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("orthoglide reference: no heap allocation in 10000 calls", "[physics][orthoglide][alloc]") {
  const std::vector<OrthoglideState> states = make_states();
  const OrthoglideParams p{};
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const OrthoglideState& st = states[k % n_states];
    double g[3];
    if (reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g) != 0) ++bad;
    sum += g[0] + g[1] + g[2];
  }
  g_armed = false;
  const long news = g_news;
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(std::isfinite(sum));
}
