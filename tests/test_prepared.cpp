// Prepared parameters (docs/kernel-api.md): for every bundled robot, through
// the C ABI, prepare() once and then idm_prepared / fdm_prepared give the
// same statuses and the same results, bit for bit, as idm / fdm with the
// Params: on consistent states along a motion near home (from_pose) with the
// defaults and with perturbed parameters, and on random arbitrary inputs
// (singular statuses, the LU's fallback). A NaN or an infinity in any one
// parameter gives invalid_input and zeros through the prepared path whenever
// the Params function gives it; a Prepared that prepare() did not fill holds
// NaN (invalid_input). prepare and every prepared overload never allocate;
// idm_wrench, fdm_wrench and accelerations with a Prepared equal theirs with Params.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "alloc_counter.hpp"
#include "kernel_table.hpp"
#include "platform_motion.hpp"

using namespace platform_motion;

namespace {

struct Result {
  int status;
  std::vector<double> out;
};

Result idm_params(const KernelAbi& k, const States& x, const std::vector<double>& params) {
  Result r{0, std::vector<double>(static_cast<size_t>(k.n_actuators), 7.0)};
  r.status = k.idm(x.s.data(), x.sd.data(), x.sdd.data(), params.data(), r.out.data());
  return r;
}
Result idm_prepared(const KernelAbi& k, const States& x, const std::vector<double>& prepared) {
  Result r{0, std::vector<double>(static_cast<size_t>(k.n_actuators), 7.0)};
  r.status = k.idm_prepared(x.s.data(), x.sd.data(), x.sdd.data(), prepared.data(), r.out.data());
  return r;
}
Result fdm_params(const KernelAbi& k, const States& x, const std::vector<double>& gamma,
                  const std::vector<double>& params) {
  Result r{0, std::vector<double>(static_cast<size_t>(k.n_xdd), 7.0)};
  r.status = k.fdm(x.s.data(), x.sd.data(), gamma.data(), params.data(), r.out.data());
  return r;
}
Result fdm_prepared(const KernelAbi& k, const States& x, const std::vector<double>& gamma,
                    const std::vector<double>& prepared) {
  Result r{0, std::vector<double>(static_cast<size_t>(k.n_xdd), 7.0)};
  r.status = k.fdm_prepared(x.s.data(), x.sd.data(), gamma.data(), prepared.data(), r.out.data());
  return r;
}

std::vector<double> prepared_of(const KernelAbi& k, const std::vector<double>& params) {
  std::vector<double> pr(static_cast<size_t>(k.n_prepared > 0 ? k.n_prepared : 1), 7.0);
  k.prepare(params.data(), pr.data());
  return pr;
}

// Same status, and every output the same bits (NaN never appears: statuses say so).
bool same(const Result& a, const Result& b) {
  return a.status == b.status && a.out.size() == b.out.size() &&
         std::memcmp(a.out.data(), b.out.data(), sizeof(double) * a.out.size()) == 0;
}

}  // namespace

TEST_CASE("prepared idm and fdm equal the Params ones on consistent states", "[prepared]") {
  std::mt19937 rng(20261215u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    REQUIRE(k.n_prepared > 0);
    const Model m = model_of(k.name);
    int compared = 0;
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<double> params = k.params;
      if (variant == 1)
        for (double& v : params) v *= 1.0 + 0.1 * u(rng);  // the prepared values follow the parameters
      const std::vector<double> prepared = prepared_of(k, params);
      for (double t = 0.1; t < 3.0; t += 0.3) {
        const States x = from_pose(k, motion_at(m, t));
        REQUIRE(x.status == 0);
        const Result a = idm_params(k, x, params), b = idm_prepared(k, x, prepared);
        REQUIRE(a.status == 0);
        CHECK(same(a, b));
        const Result fa = fdm_params(k, x, a.out, params), fb = fdm_prepared(k, x, a.out, prepared);
        REQUIRE(fa.status == 0);
        CHECK(same(fa, fb));
        compared += 2;
      }
    }
    std::printf("[prepared] %s: %d members, %d calls compared bit for bit\n", k.name.c_str(), k.n_prepared, compared);
  }
}

TEST_CASE("prepared idm and fdm equal the Params ones on arbitrary inputs, statuses included", "[prepared]") {
  std::mt19937 rng(777u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const std::vector<double> prepared = prepared_of(k, k.params);
    int statuses[6] = {0, 0, 0, 0, 0, 0};
    for (int trial = 0; trial < 300; ++trial) {
      States x{0, std::vector<double>(static_cast<size_t>(k.n_state)), std::vector<double>(static_cast<size_t>(k.n_rate)),
               std::vector<double>(static_cast<size_t>(k.n_rate))};
      for (auto* v : {&x.s, &x.sd, &x.sdd})
        for (double& e : *v) e = u(rng);
      std::vector<double> gamma(static_cast<size_t>(k.n_actuators));
      for (double& g : gamma) g = 10 * u(rng);
      const Result a = idm_params(k, x, k.params), b = idm_prepared(k, x, prepared);
      CHECK(same(a, b));
      const Result fa = fdm_params(k, x, gamma, k.params), fb = fdm_prepared(k, x, gamma, prepared);
      CHECK(same(fa, fb));
      ++statuses[a.status];
      ++statuses[fa.status];
    }
    std::printf("[prepared] %s: arbitrary inputs, statuses ok %d, leg_singular %d, platform_singular %d\n",
                k.name.c_str(), statuses[0], statuses[1], statuses[2]);
  }
}

TEST_CASE("a non-finite parameter gives invalid_input and zeros through the prepared path", "[prepared]") {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const States x = from_pose(k, motion_at(m, 0.7));
    REQUIRE(x.status == 0);
    const std::vector<double> gamma = idm_params(k, x, k.params).out;
    int invalid = 0;
    for (int i = 0; i < k.n_params; ++i)
      for (double v : bad) {
        INFO("parameter " << i << " = " << v);
        std::vector<double> params = k.params;
        params[static_cast<size_t>(i)] = v;
        const std::vector<double> prepared = prepared_of(k, params);
        const Result a = idm_params(k, x, params), b = idm_prepared(k, x, prepared);
        const Result fa = fdm_params(k, x, gamma, params), fb = fdm_prepared(k, x, gamma, prepared);
        CHECK(same(a, b));
        CHECK(same(fa, fb));
        for (const Result* r : {&b, &fb}) {
          if (r->status != 5) continue;
          ++invalid;
          for (double o : r->out) CHECK(o == 0.0);
        }
      }
    // every parameter is read by idm or fdm
    CHECK(invalid >= 3 * k.n_params);
  }
}

TEST_CASE("a Prepared not filled by prepare() gives invalid_input; NULL prepares the defaults", "[prepared]") {
  const KernelAbi& k = kernels().front();
  const States x = from_pose(k, motion_at(model_of(k.name), 0.3));
  REQUIRE(x.status == 0);
  const kedyn::five_bar::Prepared unfilled;
  std::vector<double> gamma(static_cast<size_t>(k.n_actuators), 7.0);
  CHECK(kedyn::five_bar::idm(x.s.data(), x.sd.data(), x.sdd.data(), unfilled, gamma.data()) ==
        kedyn::five_bar::Status::invalid_input);
  for (double g : gamma) CHECK(g == 0.0);
  std::vector<double> a(gamma.size()), b(gamma.size());
  CHECK(k.idm_prepared(x.s.data(), x.sd.data(), x.sdd.data(), nullptr, a.data()) == 0);
  CHECK(k.idm(x.s.data(), x.sd.data(), x.sdd.data(), nullptr, b.data()) == 0);
  CHECK(a == b);
  // the C++ API: prepare(Params{}) equals the C ABI's defaults
  const kedyn::five_bar::Prepared pr = kedyn::five_bar::prepare(kedyn::five_bar::Params{});
  CHECK(kedyn::five_bar::idm(x.s.data(), x.sd.data(), x.sdd.data(), pr, gamma.data()) == kedyn::five_bar::Status::ok);
  CHECK(gamma == b);
  static_assert(sizeof(kedyn::five_bar::Prepared) == sizeof(double) * kedyn::five_bar::n_prepared,
                "Prepared is n_prepared doubles");
}

TEST_CASE("prepare and the prepared overloads do not allocate", "[prepared][alloc]") {
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    std::vector<States> xs;
    for (double t = 0.2; t < 3.0; t += 0.4) xs.push_back(from_pose(k, motion_at(m, t)));
    std::vector<double> prepared(static_cast<size_t>(k.n_prepared)), gamma(static_cast<size_t>(k.n_actuators));
    std::vector<double> xdd(static_cast<size_t>(k.n_xdd)), wrench(static_cast<size_t>(k.n_wrench), 0.0);
    std::vector<double> sdd(static_cast<size_t>(k.n_rate));
    int not_ok = 0;
    g_news = g_deletes = 0;
    g_armed = true;
    for (int call = 0; call < 200; ++call) {
      const States& x = xs[static_cast<size_t>(call) % xs.size()];
      if (call % 50 == 0) k.prepare(k.params.data(), prepared.data());
      not_ok += k.idm_prepared(x.s.data(), x.sd.data(), x.sdd.data(), prepared.data(), gamma.data()) != 0;
      not_ok += k.fdm_prepared(x.s.data(), x.sd.data(), gamma.data(), prepared.data(), xdd.data()) != 0;
      not_ok += k.idm_wrench_prepared(x.s.data(), x.sd.data(), x.sdd.data(), prepared.data(), wrench.data(),
                                      gamma.data()) != 0;
      not_ok += k.fdm_wrench_prepared(x.s.data(), x.sd.data(), gamma.data(), prepared.data(), wrench.data(),
                                      xdd.data()) != 0;
      not_ok += k.accelerations_prepared(x.s.data(), x.sd.data(), xdd.data(), prepared.data(), sdd.data()) != 0;
    }
    g_armed = false;
    CHECK(not_ok == 0);
    CHECK(g_news == 0);
    CHECK(g_deletes == 0);
  }
}

// The other prepared overloads (idm_wrench, fdm_wrench, accelerations): bit
// for bit the Params ones, on
// consistent states with the defaults and perturbed parameters, and on
// arbitrary inputs (statuses included).
TEST_CASE("every prepared overload equals its Params function, bit for bit", "[prepared]") {
  std::mt19937 rng(20261218u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    int compared = 0;
    for (int variant = 0; variant < 3; ++variant) {
      std::vector<double> params = k.params;
      if (variant == 1)
        for (double& v : params) v *= 1.0 + 0.1 * u(rng);
      const std::vector<double> prepared = prepared_of(k, params);
      for (double t = 0.1; t < 3.0; t += 0.7) {
        States x = from_pose(k, motion_at(m, t));
        REQUIRE(x.status == 0);
        if (variant == 2)  // arbitrary inputs: any status
          for (auto* v : {&x.s, &x.sd, &x.sdd})
            for (double& e : *v) e = u(rng);
        std::vector<double> wrench(static_cast<size_t>(k.n_wrench)), gamma(static_cast<size_t>(k.n_actuators));
        std::vector<double> xdd(static_cast<size_t>(k.n_xdd));
        for (double& w : wrench) w = 3 * u(rng);
        for (double& g : gamma) g = 5 * u(rng);
        for (double& a : xdd) a = 2 * u(rng);
        const size_t na = static_cast<size_t>(k.n_actuators);
        auto run = [&](auto&& f, size_t n) {
          Result r{0, std::vector<double>(n, 7.0)};
          r.status = f(r.out.data());
          return r;
        };
        const double *s = x.s.data(), *sd = x.sd.data(), *sdd = x.sdd.data(), *p = params.data(), *pr = prepared.data();
        CHECK(same(run([&](double* o) { return k.idm_wrench(s, sd, sdd, p, wrench.data(), o); }, na),
                   run([&](double* o) { return k.idm_wrench_prepared(s, sd, sdd, pr, wrench.data(), o); }, na)));
        CHECK(same(run([&](double* o) { return k.fdm_wrench(s, sd, gamma.data(), p, wrench.data(), o); }, xdd.size()),
                   run([&](double* o) { return k.fdm_wrench_prepared(s, sd, gamma.data(), pr, wrench.data(), o); }, xdd.size())));
        CHECK(same(run([&](double* o) { return k.accelerations(s, sd, xdd.data(), p, o); }, static_cast<size_t>(k.n_rate)),
                   run([&](double* o) { return k.accelerations_prepared(s, sd, xdd.data(), pr, o); }, static_cast<size_t>(k.n_rate))));
        compared += 3;
      }
    }
    std::printf("[prepared] %s: %d calls of the other prepared overloads compared bit for bit\n", k.name.c_str(), compared);
  }
}
