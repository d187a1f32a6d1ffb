// Timings of the generated kernels against the numeric reference of the
// same method (tests/physics), all on the same consistent states:
//   (a) kernel with run-time parameters, (b) --bake, (c) Eigen reference,
//   (d) five-bar fed by encoders (forward kinematics + kernel).
// `bench_kernels --calls CASE N` runs one case N times, for callgrind.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "five_bar_baked_idm.hpp"
#include "five_bar_encoders.hpp"
#include "five_bar_idm.hpp"
#include "five_bar_model.hpp"

namespace {

namespace fbm = kedyn_physics::five_bar;

constexpr int n_states = 64;

struct FiveBarSamples {
  std::vector<fbm::FiveBarState> states;
  fbm::FiveBarParams params;
  FiveBarSamples() {
    std::mt19937 rng(2026);
    states.resize(n_states);
    for (auto& st : states) fbm::random_state(rng, params, st);
  }
};
const FiveBarSamples& five_bar() {
  static const FiveBarSamples samples;
  return samples;
}

using Case = std::function<double(int)>;  // runs call i, returns a result to keep

std::map<std::string, Case> cases() {
  std::map<std::string, Case> c;
  c["five_bar/kernel"] = [](int i) {
    static const kedyn::five_bar::Params p{};
    const auto& st = five_bar().states[i % n_states];
    double g[2];
    kedyn::five_bar::idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g);
    return g[0] + g[1];
  };
  c["five_bar/baked"] = [](int i) {
    const auto& st = five_bar().states[i % n_states];
    double g[2];
    kedyn::five_bar_baked::idm(st.s.data(), st.sd.data(), st.sdd.data(), {}, g);
    return g[0] + g[1];
  };
  c["five_bar/reference"] = [](int i) {
    const auto& st = five_bar().states[i % n_states];
    double g[2];
    fbm::reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), five_bar().params, g);
    return g[0] + g[1];
  };
  c["five_bar/encoders"] = [](int i) {
    static const kedyn::five_bar::Params p{};
    const auto& st = five_bar().states[i % n_states];
    double s[12], sd[12], sdd[12], g[2];
    kedyn_bench::five_bar_state_from_encoders(st.q, st.qd, st.qdd, {}, s, sd, sdd);
    kedyn::five_bar::idm(s, sd, sdd, p, g);
    return g[0] + g[1];
  };
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const auto all = cases();
  if (argc == 4 && std::strcmp(argv[1], "--calls") == 0) {
    const auto it = all.find(argv[2]);
    if (it == all.end()) return 2;
    const int n = std::atoi(argv[3]);
    double sink = 0;
    for (int i = 0; i < n; ++i) sink += it->second(i);
    benchmark::DoNotOptimize(sink);
    return 0;
  }
  for (const auto& [name, fn] : all) {
    benchmark::RegisterBenchmark(name.c_str(), [fn = fn](benchmark::State& state) {
      int i = 0;
      for (auto _ : state) benchmark::DoNotOptimize(fn(i++));
    });
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
