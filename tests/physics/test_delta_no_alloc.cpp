// The generated Delta kernel (and the reference) must not touch the heap:
// every global operator new/delete is replaced by a counting version, and
// 10000 calls on varying states must count zero.
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "alloc_counter.hpp"

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;

namespace {

constexpr int n_states = 100;
constexpr int n_calls = 10000;

std::vector<DeltaState> make_states() {
  std::mt19937 rng(8086u);
  std::vector<DeltaState> v(n_states);
  for (DeltaState& st : v) REQUIRE(random_state(rng, DeltaParams{}, st));
  return v;
}

}  // namespace

TEST_CASE("delta: the allocation counter sees allocations (control)", "[physics][delta][alloc]") {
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

TEST_CASE("delta kernel: no heap allocation in 10000 calls", "[physics][delta][alloc]") {
  const std::vector<DeltaState> states = make_states();
  kk::Params kp{};
  double pa[n_params];
  DeltaParams{}.to_array(pa);
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const DeltaState& st = states[k % n_states];
    kp.mP = 0.30 + 1e-6 * (k % 7);  // vary parameters as well
    double g[3];
    if (kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) != kk::Status::ok) ++bad;
    sum += g[0] + g[1] + g[2];
    if (kedyn_delta_idm(st.s.data(), st.sd.data(), st.sdd.data(), (k & 1) ? pa : nullptr, g) != 0) ++bad;
    sum += g[0] - g[1] + g[2];
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;
  std::printf("[delta alloc] kernel: %d idm + %d C ABI calls, %ld news, %ld deletes (checksum %.6f)\n", n_calls,
              n_calls, news, deletes, sum);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("delta reference: no heap allocation in 10000 calls", "[physics][delta][alloc]") {
  const std::vector<DeltaState> states = make_states();
  const DeltaParams p{};
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const DeltaState& st = states[k % n_states];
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
