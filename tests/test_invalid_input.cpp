// No NaN or infinity ever leaves a kernel function with ok, and none in its
// inputs is swallowed: for every bundled robot and every function with a
// status, a NaN, +inf or -inf in any one entry of any input array (state,
// rates, accelerations, efforts, platform acceleration, wrench, parameters,
// joint coordinates and from_joints' guess)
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
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "kernel_table.hpp"

namespace {

enum Arg { S, SD, SDD, GAMMA, XDD, WRENCH, PARAMS, POSE, TWIST, ACCEL, Q, QD, QDD, n_args };

// One kernel function through the C ABI: args[a] points at the arrays, out is written.
struct Function {
  std::string name;
  std::vector<Arg> reads;
  int n_out;
  std::function<int(const std::vector<double>* in, double* out)> call;
};

struct Robot {
  std::string name;
  int size[n_args];  // entries of each input array
  std::vector<Function> functions;
};

Robot robot_of(const KernelAbi& k) {
  Robot r{k.name, {k.n_state, k.n_rate, k.n_rate, k.n_actuators, k.n_xdd, k.n_wrench, k.n_params, k.n_pose,
                   k.n_twist, k.n_twist, k.n_actuators, k.n_actuators, k.n_actuators}, {}};
  using V = const std::vector<double>*;
  r.functions = {
      {"idm", {S, SD, SDD, PARAMS}, k.n_actuators,
       [k](V a, double* o) { return k.idm(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(), o); }},
      {"fdm", {S, SD, GAMMA, PARAMS}, k.n_xdd,
       [k](V a, double* o) { return k.fdm(a[S].data(), a[SD].data(), a[GAMMA].data(), a[PARAMS].data(), o); }},
      {"accelerations", {S, SD, XDD, PARAMS}, k.n_rate,
       [k](V a, double* o) { return k.accelerations(a[S].data(), a[SD].data(), a[XDD].data(), a[PARAMS].data(), o); }},
      {"idm_wrench", {S, SD, SDD, WRENCH, PARAMS}, k.n_actuators,
       [k](V a, double* o) {
         return k.idm_wrench(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(), a[WRENCH].data(), o);
       }},
      {"fdm_wrench", {S, SD, GAMMA, WRENCH, PARAMS}, k.n_xdd,
       [k](V a, double* o) {
         return k.fdm_wrench(a[S].data(), a[SD].data(), a[GAMMA].data(), a[PARAMS].data(), a[WRENCH].data(), o);
       }},
      {"jacobian", {S, PARAMS}, k.n_actuators * k.n_dof,
       [k](V a, double* o) { return k.jacobian(a[S].data(), a[PARAMS].data(), o); }},
      // from_pose's three outputs s, sd, sdd, contiguous in o
      {"from_pose", {POSE, TWIST, ACCEL, PARAMS}, k.n_state + 2 * k.n_rate,
       [k](V a, double* o) {
         return k.from_pose(a[POSE].data(), a[TWIST].data(), a[ACCEL].data(), a[PARAMS].data(), o, o + k.n_state,
                            o + k.n_state + k.n_rate);
       }},
      {"dynamic_parameters", {PARAMS}, k.n_dynamic,
       [k](V a, double* o) { return k.dynamic_parameters(a[PARAMS].data(), o); }},
      {"regressor", {S, SD, SDD, PARAMS}, k.n_actuators * k.n_dynamic,
       [k](V a, double* o) { return k.regressor(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(), o); }},
      {"regressor_base", {S, SD, SDD, PARAMS}, k.n_actuators * k.n_base,
       [k](V a, double* o) {
         return k.regressor_base(a[S].data(), a[SD].data(), a[SDD].data(), a[PARAMS].data(), o);
       }},
      // from_joints: s in (the guess) and out, then sd, sdd, contiguous in o
      {"from_joints", {Q, QD, QDD, PARAMS, S}, k.n_state + 2 * k.n_rate,
       [k](V a, double* o) {
         std::copy(a[S].begin(), a[S].end(), o);
         return k.from_joints(a[Q].data(), a[QD].data(), a[QDD].data(), a[PARAMS].data(), o, o + k.n_state,
                              o + k.n_state + k.n_rate);
       }}};
  return r;
}

const std::vector<Robot>& robots() {
  static const std::vector<Robot> r = [] {
    std::vector<Robot> out;
    for (const KernelAbi& k : kernels()) out.push_back(robot_of(k));
    return out;
  }();
  return r;
}

std::vector<double> params_of(const std::string& robot) {
  for (const KernelAbi& k : kernels())
    if (k.name == robot) return k.params;
  return {};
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
      for (int a = 0; a < n_args; ++a) {
        if (a == PARAMS) continue;
        in[a].resize(static_cast<size_t>(robot.size[a]));
        for (double& v : in[a]) v = u(rng);
      }
      in[PARAMS] = params_of(robot.name);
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
