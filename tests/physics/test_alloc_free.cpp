// Neither a kernel's C++ entry points nor a robot's reference touch the heap,
// one row per robot (robot_table.hpp): every global operator new/delete is
// replaced by a counting version (alloc_counter.hpp), and many calls on
// varying states (and parameters) must count zero. The kernels' C ABI
// functions are checked the same way for every robot by tests/test_no_alloc.cpp;
// here the C++ API (idm, idm_wrench, fdm, fdm_wrench, jacobian), the C ABI's
// idm (parameter array and NULL), and the oracle's reference idm. A control
// shows the counter sees allocations.
#include "robot_table.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>
#include <vector>

#include "alloc_counter.hpp"

namespace {

constexpr int n_states = 100;
constexpr int n_calls = 10000;

// Rows with more C++ entry points to call (R::extra_calls).
template <class R, class = void>
struct has_extra_calls : std::false_type {};
template <class R>
struct has_extra_calls<R, std::void_t<decltype(&R::extra_calls)>> : std::true_type {};

template <class R>
std::vector<typename R::State> make_states(const typename R::Params& p) {
  std::mt19937 rng(8086u);
  std::vector<typename R::State> v(n_states);
  for (auto& st : v) REQUIRE(R::draw(rng, p, st, true));
  return v;
}

void control() {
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

template <class R>
void kernel_row() {
  using Params = typename R::Params;
  const Params p{};
  const auto states = make_states<R>(p);
  typename R::KernelParams kp = R::kparams(p);
  double pa[R::n_params];
  p.to_array(pa);
  const double w[R::n_wrench > 0 ? R::n_wrench : 1] = {};
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < n_calls; ++k) {
    const auto& st = states[k % n_states];
    kp.g0 = p.g0 + 1e-6 * (k % 7);  // vary parameters as well
    double g[R::n_actuators], xdd[R::n_xdd], J[R::n_actuators * R::n_xdd + 64];
    if (R::idm(st, kp, g) != 0) ++bad;
    sum += g[0];
    if (((k & 1) ? R::idm_c(st, p, g) : R::idm_c_null(st, g)) != 0) ++bad;
    sum += g[R::n_actuators - 1];
    if (k % 4 != 0) continue;  // the other entry points every fourth round
    if (R::idm_wrench(st, kp, w, g) != 0) ++bad;
    sum -= g[0];
    if (R::fdm(st, kp, g, xdd) != 0) ++bad;
    sum += xdd[0];
    if (R::fdm_wrench(st, kp, g, w, xdd) != 0) ++bad;
    sum -= xdd[0];
    if (R::jacobian(st, kp, J) != 0) ++bad;
    sum += J[0];
    if constexpr (has_extra_calls<R>::value) bad += R::extra_calls(st, kp, xdd, sum);
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;
  std::printf("[alloc] %s kernel: %d calls of idm and of the C ABI idm (array, NULL alternately), %d of idm_wrench, "
              "fdm, fdm_wrench, jacobian%s: %ld news, %ld deletes (checksum %.6f)\n",
              R::name, n_calls, n_calls / 4, has_extra_calls<R>::value ? ", accelerations, check_state" : "", news,
              deletes, sum);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

template <class R>
void reference_row() {
  using Params = typename R::Params;
  const Params p{};
  const auto states = make_states<R>(p);
  double sum = 0.0;
  int bad = 0;
  g_news = g_deletes = 0;
  g_armed = true;
  for (int k = 0; k < R::ref_alloc_calls; ++k) {
    const auto& st = states[k % n_states];
    double g[R::n_actuators];
    if (R::reference(st, p, nullptr, g) != 0) ++bad;
    sum += g[0];
  }
  g_armed = false;
  const long news = g_news, deletes = g_deletes;
  std::printf("[alloc] %s reference: %d calls, %ld news, %ld deletes\n", R::name, R::ref_alloc_calls, news, deletes);
  CHECK(bad == 0);
  CHECK(news == 0);
  CHECK(deletes == 0);
  CHECK(std::isfinite(sum));
}

}  // namespace

#define KEDYN_ALLOC_ROW(R, NAME)                                                                           \
  TEST_CASE("the allocation counter sees allocations (control): " NAME, "[physics][alloc][" NAME "]") {   \
    control();                                                                                             \
  }                                                                                                        \
  TEST_CASE("kernel: no heap allocation: " NAME, "[physics][alloc][" NAME "]") { kernel_row<R>(); }        \
  TEST_CASE("reference: no heap allocation: " NAME, "[physics][alloc][" NAME "]") { reference_row<R>(); }

KEDYN_TABLE_ROWS(KEDYN_ALLOC_ROW)
