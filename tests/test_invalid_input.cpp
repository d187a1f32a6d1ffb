// No NaN or infinity ever leaves a kernel function with ok, and none in its
// inputs is swallowed: for every bundled robot and every function with a
// status, a NaN, +inf or -inf in any one entry of any input array (state,
// rates, accelerations, efforts, platform acceleration, wrench, parameters)
// gives invalid_input with every output zero, unless the function does not
// read that entry (an out-of-plane component): then the result is the same,
// bit for bit, as without it. Random finite inputs give finite outputs.
// Through the C ABI, the way an external caller sees the kernels.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "delta_idm.hpp"
#include "five_bar_idm.hpp"
#include "gough_stewart_idm.hpp"
#include "orthoglide_idm.hpp"
#include "rrr3_idm.hpp"

namespace {

enum Arg { S, SD, SDD, GAMMA, XDD, WRENCH, PARAMS, n_args };

// One kernel function through the C ABI: args[a] points at the arrays, out is written.
struct Function {
  std::string name;
  std::vector<Arg> reads;
  int n_out;
  int (*call)(const std::vector<double>* in, double* out);
};

struct Robot {
  std::string name;
  int size[n_args];  // entries of each input array
  std::vector<Function> functions;
};

#define KEDYN_ROBOT(R, NAME)                                                                                        \
  Robot{#R,                                                                                                        \
        {KEDYN_##NAME##_N_STATE, KEDYN_##NAME##_N_RATE, KEDYN_##NAME##_N_RATE, KEDYN_##NAME##_N_ACTUATORS,         \
         KEDYN_##NAME##_N_XDD, KEDYN_##NAME##_N_WRENCH, KEDYN_##NAME##_N_PARAMS},                                  \
        {{"idm", {S, SD, SDD, PARAMS}, KEDYN_##NAME##_N_ACTUATORS,                                                 \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_idm(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(), o);                \
          }},                                                                                                      \
         {"fdm", {S, SD, GAMMA, PARAMS}, KEDYN_##NAME##_N_XDD,                                                     \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_fdm(a[S].data(), a[SD].data(), a[GAMMA].data(), a[PARAMS].data(), o);              \
          }},                                                                                                      \
         {"accelerations", {S, SD, XDD, PARAMS}, KEDYN_##NAME##_N_RATE,                                            \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_accelerations(a[S].data(), a[SD].data(), a[XDD].data(), a[PARAMS].data(), o);      \
          }},                                                                                                      \
         {"idm_wrench", {S, SD, SDD, WRENCH, PARAMS}, KEDYN_##NAME##_N_ACTUATORS,                                  \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_idm_wrench(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(),             \
                                          a[WRENCH].data(), o);                                                    \
          }},                                                                                                      \
         {"fdm_wrench", {S, SD, GAMMA, WRENCH, PARAMS}, KEDYN_##NAME##_N_XDD,                                      \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_fdm_wrench(a[S].data(), a[SD].data(), a[GAMMA].data(), a[PARAMS].data(),           \
                                          a[WRENCH].data(), o);                                                    \
          }},                                                                                                      \
         {"jacobian", {S, PARAMS}, KEDYN_##NAME##_N_ACTUATORS * KEDYN_##NAME##_N_DOF,                              \
          [](const std::vector<double>* a, double* o) {                                                           \
            return kedyn_##R##_jacobian(a[S].data(), a[PARAMS].data(), o);                                        \
          }}}}

// The parameters' defaults, as the C ABI's array.
template <class P>
std::vector<double> defaults(int n) {
  static_assert(std::is_standard_layout<P>::value, "Params is a plain struct of doubles");
  const P p{};
  std::vector<double> a(static_cast<size_t>(n));
  if (n > 0) std::memcpy(a.data(), &p, sizeof(double) * a.size());
  return a;
}

const std::vector<Robot>& robots() {
  static const std::vector<Robot> r = {KEDYN_ROBOT(five_bar, FIVE_BAR), KEDYN_ROBOT(rrr3, RRR3),
                                       KEDYN_ROBOT(delta, DELTA), KEDYN_ROBOT(orthoglide, ORTHOGLIDE),
                                       KEDYN_ROBOT(gough_stewart, GOUGH_STEWART)};
  return r;
}

std::vector<double> params_of(const std::string& robot) {
  if (robot == "five_bar") return defaults<kedyn::five_bar::Params>(KEDYN_FIVE_BAR_N_PARAMS);
  if (robot == "rrr3") return defaults<kedyn::rrr3::Params>(KEDYN_RRR3_N_PARAMS);
  if (robot == "delta") return defaults<kedyn::delta::Params>(KEDYN_DELTA_N_PARAMS);
  if (robot == "orthoglide") return defaults<kedyn::orthoglide::Params>(KEDYN_ORTHOGLIDE_N_PARAMS);
  return defaults<kedyn::gough_stewart::Params>(KEDYN_GOUGH_STEWART_N_PARAMS);
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

TEST_CASE("a non-finite input gives invalid_input and zeros, or has no effect when unread", "[invalid_input]") {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  std::mt19937 rng(20261215u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Robot& robot : robots()) {
    int invalid = 0, unread = 0, baselines = 0;
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> in[n_args];
      for (int a = 0; a < PARAMS; ++a) {
        in[a].resize(static_cast<size_t>(robot.size[a]));
        for (double& v : in[a]) v = u(rng);
      }
      in[PARAMS] = params_of(robot.name);
      if (in[PARAMS].empty()) in[PARAMS].push_back(0.0);  // a valid pointer for n_params = 0
      for (const Function& f : robot.functions) {
        std::vector<double> base(static_cast<size_t>(f.n_out)), out(base.size());
        const int base_status = f.call(in, base.data());
        INFO(robot.name << "::" << f.name << " on random finite inputs: status " << base_status);
        CHECK(base_status != 5);
        CHECK(all_finite(base));
        ++baselines;
        for (Arg a : f.reads)
          for (int i = 0; i < robot.size[a]; ++i)
            for (double b : bad) {
              const double keep = in[a][static_cast<size_t>(i)];
              in[a][static_cast<size_t>(i)] = b;
              std::fill(out.begin(), out.end(), 7.0);
              const int status = f.call(in, out.data());
              in[a][static_cast<size_t>(i)] = keep;
              INFO(robot.name << "::" << f.name << ": argument " << a << " entry " << i << " = " << b << ", status "
                              << status);
              if (status == 5) {
                ++invalid;
                CHECK(std::all_of(out.begin(), out.end(), [](double v) { return v == 0.0; }));
              } else {
                ++unread;
                CHECK(status == base_status);
                CHECK(std::memcmp(out.data(), base.data(), sizeof(double) * out.size()) == 0);
              }
            }
      }
    }
    std::printf("[invalid_input] %s: %d non-finite entries gave invalid_input, %d unread ones changed nothing (%d "
                "function calls on finite inputs)\n",
                robot.name.c_str(), invalid, unread, baselines);
    CHECK(invalid > 0);
  }
}
