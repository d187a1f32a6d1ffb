// `kedyn identify` end to end on every bundled robot: samples simulated with
// the compiled kernel (from_pose, idm), written as SPEC CSV files, read back
// through the problem the generator builds (identify_problem: its
// regressor_base through the interpreter, from_joints' twin for --joints):
//  * noise-free: beta recovered to 1e-8 relative, held-out torques to 1e-8;
//  * 1 % noise: every estimate within 5 standard deviations of the truth,
//    the held-out RMS residual at the noise level;
//  * --joints: the encoder columns through from_joints give the same beta.
// The truth is beta of the file's defaults (the report's combinations of pi).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "identify/identify.hpp"
#include "kernel_table.hpp"
#include "pipeline.hpp"
#include "platform_motion.hpp"

using namespace kedyn;
using namespace platform_motion;
namespace fs = std::filesystem;

namespace {

struct Sample {
  States st;
  std::vector<double> gamma;
  Joints q;
};

std::string header(const IdentifyProblem& pb, bool joints) {
  std::string h;
  auto add = [&](const std::string& c) { h += (h.empty() ? "" : ",") + c; };
  if (joints) {
    for (const char* what : {"q:", "qd:", "qdd:"})
      for (const auto& a : pb.actuators) add(what + a);
  } else {
    for (const auto& c : pb.state_columns) add(c);
    for (const char* what : {"sd:", "sdd:"})
      for (const auto& c : pb.rate_columns) add(what + c);
  }
  for (const auto& a : pb.actuators) add("gamma:" + a);
  return h + "\n";
}

// The samples as a CSV file, torques with additive noise of `noise` times each actuator's RMS torque.
std::string write_csv(const fs::path& file, const IdentifyProblem& pb, const std::vector<Sample>& samples,
                      bool joints, double noise, unsigned seed) {
  const size_t k = pb.actuators.size();
  std::vector<double> rms(k, 0.0);
  for (const auto& x : samples)
    for (size_t a = 0; a < k; ++a) rms[a] += x.gamma[a] * x.gamma[a] / static_cast<double>(samples.size());
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::ofstream out(file);
  out << "# simulated by tests/test_identify_robots.cpp\n" << header(pb, joints);
  char buf[32];
  auto put = [&](double v, bool last) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << buf << (last ? "\n" : ",");
  };
  for (const auto& x : samples) {
    if (joints) {
      for (const auto* v : {&x.q.q, &x.q.qd, &x.q.qdd})
        for (double c : *v) put(c, false);
    } else {
      for (const auto* v : {&x.st.s, &x.st.sd, &x.st.sdd})
        for (double c : *v) put(c, false);
    }
    for (size_t a = 0; a < k; ++a) put(x.gamma[a] + noise * std::sqrt(rms[a]) * n(rng), a + 1 == k);
  }
  return file.string();
}

std::vector<Sample> simulate(const KernelAbi& k, const std::vector<States>& states, const Model& m) {
  std::vector<Sample> out;
  const auto readings = joint_readings(m);
  for (const States& st : states) {
    Sample x{st, std::vector<double>(static_cast<size_t>(k.n_actuators)), {}};
    REQUIRE(k.idm(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), x.gamma.data()) == 0);
    x.q = joints_of(readings, st);
    out.push_back(x);
  }
  return out;
}

// A smooth motion, run 8 times faster than motion_at's (accelerations of
// about 1 m/s^2), sampled every 5 ms: from_joints starts each row from the last.
std::vector<States> trajectory(const KernelAbi& k, const Model& m, int count) {
  std::vector<States> out;
  for (int i = 0; i < count; ++i) {
    States st = from_pose(k, motion_at(m, 0.005 * i, 8.0));
    REQUIRE(st.status == 0);
    out.push_back(st);
  }
  return out;
}

IdentifyOutcome identify(const IdentifyProblem& pb, const std::string& data, const std::string& check, bool joints) {
  IdentifyOptions o;
  o.data_file = data;
  o.validate_file = check;
  o.joints = joints;
  std::ostringstream log;
  return run_identify(pb, o, log);
}

}  // namespace

TEST_CASE("identify recovers the base parameters of every robot from its own torques", "[identify]") {
  const fs::path dir = fs::temp_directory_path() / "kedyn_test_identify_robots";
  fs::create_directories(dir);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const Generated g = generate(m, {}, k.name + ".yaml");
    const IdentifyProblem pb = identify_problem(g);
    REQUIRE(static_cast<int>(pb.base.size()) == k.n_base);
    const std::vector<double>& beta = pb.beta_default;
    const std::vector<Sample> fit = simulate(k, random_states(k, m, 200, 11u), m);
    const std::vector<Sample> check = simulate(k, random_states(k, m, 100, 12u), m);

    // noise-free
    const IdentifyOutcome exact = identify(pb, write_csv(dir / "fit.csv", pb, fit, false, 0.0, 1u),
                                           write_csv(dir / "check.csv", pb, check, false, 0.0, 2u), false);
    REQUIRE(exact.fit.estimate.size() == beta.size());
    double worst = 0;
    size_t worst_i = 0;
    for (size_t i = 0; i < beta.size(); ++i) {
      // a parameter that is 0 at the defaults (a first moment across an arm) is judged
      // against 1e-5 (10 g mm, or kg m^2): its estimate's error is rounding, ~1e-14
      const double e = std::fabs(exact.fit.estimate[i] - beta[i]) / std::max(std::fabs(beta[i]), 1e-5);
      if (e > worst) worst = e, worst_i = i;
    }
    INFO("worst: " << pb.base[worst_i].name << " = " << beta[worst_i]);
    CHECK(worst < 1e-8);
    REQUIRE(exact.validation);
    for (double r : exact.validation->rms_rel) CHECK(r < 1e-8);
    CHECK(exact.fit.condition < 1e6);

    // 1 % noise on the fit and on the check set
    const IdentifyOutcome noisy = identify(pb, write_csv(dir / "fit_noisy.csv", pb, fit, false, 0.01, 3u),
                                           write_csv(dir / "check_noisy.csv", pb, check, false, 0.01, 4u), false);
    double worst_sigmas = 0;
    for (size_t i = 0; i < beta.size(); ++i)
      worst_sigmas = std::max(worst_sigmas, std::fabs(noisy.fit.estimate[i] - beta[i]) / noisy.fit.std[i]);
    CHECK(worst_sigmas < 5);
    for (double r : noisy.validation->rms_rel) {
      CHECK(r > 0.008);
      CHECK(r < 0.013);
    }
    std::printf("[identify] %s: %zu base parameters, condition %.3g, noise-free worst %.2g, 1%% noise: worst %.2f std, "
                "held-out rms_rel %.4f\n",
                k.name.c_str(), beta.size(), exact.fit.condition, worst, worst_sigmas,
                noisy.validation->rms_rel.front());
  }
}

TEST_CASE("identify --joints reads encoder columns through from_joints", "[identify]") {
  const fs::path dir = fs::temp_directory_path() / "kedyn_test_identify_robots";
  fs::create_directories(dir);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const Generated g = generate(m, {}, k.name + ".yaml");
    const IdentifyProblem pb = identify_problem(g);
    REQUIRE(pb.from_joints);
    // the same smooth motion as s columns and as joint columns: the same fit
    const std::vector<Sample> samples = simulate(k, trajectory(k, m, 600), m);
    const IdentifyOutcome by_state = identify(pb, write_csv(dir / "traj_s.csv", pb, samples, false, 0.0, 1u), "", false);
    const IdentifyOutcome by_joints = identify(pb, write_csv(dir / "traj_q.csv", pb, samples, true, 0.0, 1u), "", true);
    CHECK(by_joints.data.skipped() == 0);
    REQUIRE(by_joints.fit.estimate.size() == by_state.fit.estimate.size());
    // the same estimates where one trajectory determines them (condition
    // below 1e8): relative to the true value, or absolute for a true zero;
    // a wrong column mapping or warm start would differ by far more
    double worst = 0;
    for (size_t i = 0; i < pb.base.size(); ++i) {
      const double diff = std::fabs(by_joints.fit.estimate[i] - by_state.fit.estimate[i]);
      worst = std::max(worst, pb.beta_default[i] != 0 ? diff / std::fabs(pb.beta_default[i]) : diff);
    }
    if (by_state.fit.condition < 1e8) CHECK(worst < 1e-6);  // from_joints closes the legs to 1e-12
    for (size_t a = 0; a < pb.actuators.size(); ++a) CHECK(by_joints.fit.residuals.rms_rel[a] < 1e-8);
    std::printf("[identify --joints] %s: 600 rows, condition %.3g, worst relative difference to the s columns' fit %.2g\n",
                k.name.c_str(), by_state.fit.condition, worst);
  }
}
