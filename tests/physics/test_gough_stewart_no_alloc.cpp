// The generated Gough–Stewart kernel (and the reference) must not touch the heap:
// every global operator new/delete is replaced by a counting version, and
// 10000 calls on varying states must count zero.
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "alloc_counter.hpp"

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;

namespace {

constexpr int n_states = 100;
constexpr int n_calls = 10000;
constexpr int n_ref_calls = 2000;  // the reference (Eigen 6×6 LU) is slow in Debug + ASan builds

std::vector<GoughStewartState> make_states() {
  std::mt19937 rng(8086u);
  std::vector<GoughStewartState> v(n_states);
  for (GoughStewartState& st : v) REQUIRE(random_state(rng, st));
  return v;
}

}  // namespace

TEST_CASE("gough_stewart: the allocation counter sees allocations (control)", "[physics][gough_stewart][alloc]") {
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

TEST_CASE("gough_stewart kernel: no heap allocation in 10000 calls", "[physics][gough_stewart][alloc]") {
  const std::vector<GoughStewartState> states = make_states();
  kk::Params kp{};
  double pa[n_params];
  GoughStewartParams{}.to_array(pa);
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const GoughStewartState& st = states[k % n_states];
    kp.mP = 12.0 + 1e-6 * (k % 7);  // vary parameters as well
    double g[6];
    if (kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) != kk::Status::ok) ++bad;
    sum += g[0] + g[1] + g[2] + g[3] + g[4] + g[5];
    if (kedyn_gough_stewart_idm(st.s.data(), st.sd.data(), st.sdd.data(), (k & 1) ? pa : nullptr, g) != 0) ++bad;
    sum += g[0] - g[1] + g[2] - g[3] + g[4] - g[5];
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;
  std::printf("[gough_stewart alloc] kernel: %d idm + %d C ABI calls, %ld news, %ld deletes (checksum %.6f)\n", n_calls,
              n_calls, news, deletes, sum);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("gough_stewart reference: no heap allocation in 2000 calls", "[physics][gough_stewart][alloc]") {
  const std::vector<GoughStewartState> states = make_states();
  const GoughStewartParams p{};
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_ref_calls; ++k) {
    const GoughStewartState& st = states[k % n_states];
    double g[6];
    if (reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g) != 0) ++bad;
    sum += g[0] + g[1] + g[2] + g[3] + g[4] + g[5];
  }
  g_armed = false;
  const long news = g_news;
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(std::isfinite(sum));
}
