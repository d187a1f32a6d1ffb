// The regressor and the base parameters of every bundled robot, through the
// C ABI (docs/identification.md):
//  * Y pi = idm on random consistent states with large rates and
//    accelerations, at the defaults and at perturbed parameter sets (pi from
//    the kernel's dynamic_parameters(p));
//  * Yb beta = idm with beta from the report's combinations, and Yb is Y's
//    kept columns;
//  * the number of base parameters is the rank of Y stacked over states far
//    from those the generator sampled, computed here by an SVD;
//  * the base parameters do not depend on the generator's seed;
//  * the five-bar's pi at the defaults by hand, and its columns for the
//    purely dynamic parameters against finite differences of idm in them.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "kernel_table.hpp"
#include "model/read_robot.hpp"
#include "numeric/base_parameters.hpp"
#include "pipeline.hpp"
#include "platform_motion.hpp"
#include "test_support.hpp"

using namespace kedyn;
using namespace platform_motion;

namespace {

std::vector<double> pi_of(const KernelAbi& k, const std::vector<double>& params) {
  std::vector<double> pi(static_cast<size_t>(k.n_dynamic), 7.0);
  REQUIRE(k.dynamic_parameters(params.data(), pi.data()) == 0);
  return pi;
}

// rows x cols row-major times a vector
std::vector<double> times(const std::vector<double>& Y, int rows, int cols, const std::vector<double>& x) {
  std::vector<double> y(static_cast<size_t>(rows), 0.0);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) y[i] += Y[static_cast<size_t>(i * cols + j)] * x[static_cast<size_t>(j)];
  return y;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// The report's names of pi and, per base parameter, its combination {pi index: coefficient}.
struct ReportBase {
  std::vector<std::string> pi;
  std::vector<std::string> names;
  std::vector<std::map<size_t, double>> combinations;
};
ReportBase report_base(const std::string& robot) {
  const std::string json = read_text(std::string(KEDYN_SOURCE_DIR) + "/generated/" + robot + "/" + robot + ".report.json");
  ReportBase r;
  const auto dyn_at = json.find("\"dynamic_parameters\"");
  const auto base_at = json.find("\"base_parameters\"");
  const auto end_at = json.find("\"unidentifiable\"");
  REQUIRE(dyn_at != std::string::npos);
  REQUIRE(base_at != std::string::npos);
  const std::string dyn = json.substr(dyn_at, base_at - dyn_at), base = json.substr(base_at, end_at - base_at);
  const std::regex entry(R"re(\{"name": "([^"]+)", "value": )re");
  for (auto it = std::sregex_iterator(dyn.begin(), dyn.end(), entry); it != std::sregex_iterator(); ++it)
    r.pi.push_back((*it)[1]);
  const std::regex beta(R"re(\{"name": "([^"]+)", "combination": \{([^}]*)\}\})re");
  const std::regex term(R"re("([^"]+)": ([-+0-9.eE]+))re");
  for (auto it = std::sregex_iterator(base.begin(), base.end(), beta); it != std::sregex_iterator(); ++it) {
    r.names.push_back((*it)[1]);
    const std::string c = (*it)[2];
    std::map<size_t, double> comb;
    for (auto t = std::sregex_iterator(c.begin(), c.end(), term); t != std::sregex_iterator(); ++t) {
      const auto at = std::find(r.pi.begin(), r.pi.end(), (*t)[1].str());
      REQUIRE(at != r.pi.end());
      comb[static_cast<size_t>(at - r.pi.begin())] = std::stod((*t)[2]);
    }
    r.combinations.push_back(comb);
  }
  return r;
}

std::vector<double> perturbed(const std::vector<double>& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.7, 1.3);
  std::vector<double> q = p;
  for (double& v : q) v *= u(rng);
  return q;
}

}  // namespace

TEST_CASE("regressor: Y pi = idm on consistent states, at the defaults and at perturbed parameters", "[regressor]") {
  std::mt19937 rng(4242u);
  for (const KernelAbi& k : kernels()) {
    const Model m = model_of(k.name);
    INFO(k.name);
    const int nk = k.n_actuators, nd = k.n_dynamic;
    double worst = 0;
    for (int set = 0; set < 4; ++set) {
      const std::vector<double> params = set == 0 ? k.params : perturbed(k.params, rng);
      const std::vector<double> pi = pi_of(k, params);
      for (const States& st : random_states(k, m, 50, 100u + static_cast<unsigned>(set))) {
        std::vector<double> gamma(static_cast<size_t>(nk)), Y(static_cast<size_t>(nk * nd), 7.0);
        REQUIRE(k.idm(st.s.data(), st.sd.data(), st.sdd.data(), params.data(), gamma.data()) == 0);
        REQUIRE(k.regressor(st.s.data(), st.sd.data(), st.sdd.data(), params.data(), Y.data()) == 0);
        const std::vector<double> y = times(Y, nk, nd, pi);
        for (int a = 0; a < nk; ++a) worst = std::max(worst, std::fabs(y[a] - gamma[a]) / max_abs(gamma));
      }
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("regressor_base: Yb beta = idm with beta from the report, and Yb is Y's kept columns", "[regressor]") {
  for (const KernelAbi& k : kernels()) {
    const Model m = model_of(k.name);
    INFO(k.name);
    const ReportBase rb = report_base(k.name);
    REQUIRE(static_cast<int>(rb.pi.size()) == k.n_dynamic);
    REQUIRE(static_cast<int>(rb.names.size()) == k.n_base);
    const std::vector<double> pi = pi_of(k, k.params);
    std::vector<double> beta;
    for (const auto& c : rb.combinations) {
      double b = 0;
      for (const auto& [j, coef] : c) b += coef * pi[j];
      beta.push_back(b);
    }
    const int nk = k.n_actuators, nd = k.n_dynamic, nb = k.n_base;
    double worst = 0, columns = 0;
    for (const States& st : random_states(k, m, 50, 7u)) {
      std::vector<double> gamma(static_cast<size_t>(nk)), Y(static_cast<size_t>(nk * nd)), Yb(static_cast<size_t>(nk * nb));
      REQUIRE(k.idm(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), gamma.data()) == 0);
      REQUIRE(k.regressor(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), Y.data()) == 0);
      REQUIRE(k.regressor_base(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), Yb.data()) == 0);
      const std::vector<double> y = times(Yb, nk, nb, beta);
      for (int a = 0; a < nk; ++a) worst = std::max(worst, std::fabs(y[a] - gamma[a]) / max_abs(gamma));
      // each base parameter's column is Y's column of its kept parameter: the
      // first of its combination (the others depend on columns before them)
      for (int i = 0; i < nb; ++i) {
        const size_t j = rb.combinations[i].begin()->first;
        CHECK(rb.combinations[i].begin()->second == 1.0);
        for (int a = 0; a < nk; ++a)
          columns = std::max(columns, std::fabs(Yb[static_cast<size_t>(a * nb + i)] - Y[a * nd + j]));
      }
    }
    CHECK(worst < 1e-11);
    CHECK(columns == 0.0);
  }
}

TEST_CASE("regressor: the base parameter count is the rank of Y over other states (SVD here)", "[regressor]") {
  for (const KernelAbi& k : kernels()) {
    const Model m = model_of(k.name);
    INFO(k.name);
    const int nk = k.n_actuators, nd = k.n_dynamic, nb = k.n_base;
    const std::vector<States> states = random_states(k, m, 120, 99u);
    Eigen::MatrixXd stack(static_cast<Eigen::Index>(states.size()) * nk, nd), base(stack.rows(), nb);
    for (size_t t = 0; t < states.size(); ++t) {
      const States& st = states[t];
      std::vector<double> Y(static_cast<size_t>(nk * nd)), Yb(static_cast<size_t>(nk * nb));
      REQUIRE(k.regressor(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), Y.data()) == 0);
      REQUIRE(k.regressor_base(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), Yb.data()) == 0);
      for (int a = 0; a < nk; ++a) {
        for (int j = 0; j < nd; ++j) stack(static_cast<Eigen::Index>(t) * nk + a, j) = Y[a * nd + j];
        for (int j = 0; j < nb; ++j) base(static_cast<Eigen::Index>(t) * nk + a, j) = Yb[a * nb + j];
      }
    }
    // unit columns (a zero column stays zero), then the numerical rank
    auto rank = [](Eigen::MatrixXd A) {
      const double largest = A.colwise().norm().maxCoeff();
      for (Eigen::Index j = 0; j < A.cols(); ++j) {
        const double n = A.col(j).norm();
        A.col(j) = n > 1e-9 * largest ? Eigen::VectorXd(A.col(j) / n) : Eigen::VectorXd::Zero(A.rows());
      }
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
      const auto& s = svd.singularValues();
      int r = 0;
      for (Eigen::Index i = 0; i < s.size(); ++i) r += s(i) > 1e-7 * s(0);
      return r;
    };
    CHECK(rank(stack) == nb);
    CHECK(rank(base) == nb);
  }
}

TEST_CASE("base parameters do not depend on the generator's seed", "[regressor]") {
  for (const std::string robot : {"five_bar", "delta", "gough_stewart", "h4"}) {
    INFO(robot);
    const Model m = model_of(robot);
    const Generated g = generate(m, {}, robot + ".yaml");
    const KernelFunction& reg = g.function("regressor");
    const BaseParameters a = *g.function("regressor_base").base;
    const BaseParameters b = base_parameters(*reg.derivation, reg.program, g.function("from_pose").program, 77u);
    REQUIRE(a.list.size() == b.list.size());
    CHECK(a.unidentifiable == b.unidentifiable);
    for (size_t i = 0; i < a.list.size(); ++i) {
      CHECK(a.list[i].name == b.list[i].name);
      REQUIRE(a.list[i].combination.size() == b.list[i].combination.size());
      for (size_t t = 0; t < a.list[i].combination.size(); ++t) {
        CHECK(a.list[i].combination[t].first == b.list[i].combination[t].first);
        CHECK(a.list[i].combination[t].second == Approx(b.list[i].combination[t].second).epsilon(1e-9));
      }
    }
    // the decisions are clear: kept columns far from dependent, regrouped ones at round-off
    CHECK(a.smallest_kept > 1e-4);
    CHECK(a.largest_regrouped < 1e-11);
  }
}

TEST_CASE("five-bar: pi at the defaults by hand, and Y's columns against finite differences of idm", "[regressor]") {
  const KernelAbi& k = kernels().front();
  REQUIRE(k.name == "five_bar");
  const ReportBase rb = report_base("five_bar");
  const std::vector<double> pi = pi_of(k, k.params);
  auto value = [&](const std::string& name) {
    const auto at = std::find(rb.pi.begin(), rb.pi.end(), name);
    REQUIRE(at != rb.pi.end());
    return pi[static_cast<size_t>(at - rb.pi.begin())];
  };
  auto column = [&](const std::string& name) {
    const auto at = std::find(rb.pi.begin(), rb.pi.end(), name);
    REQUIRE(at != rb.pi.end());
    return static_cast<int>(at - rb.pi.begin());
  };
  // five_bar.yaml: lp 0.15, la 0.20, mp 0.30, ma 0.20, mE 0.05, Irot 1e-4, fv 0.01, fc 0.02, fp 0.001;
  // a bar of mass m and length l, centre at l/2: first moment m l/2, inertia about its joint m l^2/3
  CHECK(value("p1.m") == Approx(0.30));
  CHECK(value("p1.mx") == Approx(0.30 * 0.15 / 2));
  CHECK(value("p1.my") == 0.0);
  CHECK(value("p1.Jzz") == Approx(0.30 * 0.15 * 0.15 / 3));
  CHECK(value("a2.mx") == Approx(0.20 * 0.20 / 2));
  CHECK(value("a2.Jzz") == Approx(0.20 * 0.20 * 0.20 / 3));
  CHECK(value("p1.rotor") == Approx(1e-4));
  CHECK(value("p1.fv") == Approx(0.01));
  CHECK(value("p2.fc") == Approx(0.02));
  CHECK(value("a1.fv") == Approx(0.001));
  CHECK(value("platform.m") == Approx(0.05));
  CHECK(value("platform.joint.fv") == Approx(0.001));

  // The parameters that are dynamic only (no geometry) enter idm linearly:
  // d gamma / d param, by a central difference of the kernel's idm, is the
  // sum of the columns of the pi entries that param sets.
  const std::map<std::string, std::vector<std::string>> sets = {
      {"mE", {"platform.m"}},
      {"Irot", {"p1.rotor", "p2.rotor"}},
      {"fv", {"p1.fv", "p2.fv"}},
      {"fc", {"p1.fc", "p2.fc"}},
      {"fp", {"a1.fv", "a2.fv", "platform.joint.fv"}}};
  const std::vector<std::string> names = {"g0", "lp", "la", "mp", "ma", "mE", "Irot", "fv", "fc", "fp"};
  const Model m = model_of("five_bar");
  const int nd = k.n_dynamic;
  for (const States& st : random_states(k, m, 20, 5u)) {
    std::vector<double> Y(static_cast<size_t>(2 * nd));
    REQUIRE(k.regressor(st.s.data(), st.sd.data(), st.sdd.data(), k.params.data(), Y.data()) == 0);
    for (const auto& [param, entries] : sets) {
      const size_t i = static_cast<size_t>(std::find(names.begin(), names.end(), param) - names.begin());
      const double h = 1e-3 * k.params[i];
      std::vector<double> up = k.params, down = k.params, gu(2), gd(2);
      up[i] += h;
      down[i] -= h;
      REQUIRE(k.idm(st.s.data(), st.sd.data(), st.sdd.data(), up.data(), gu.data()) == 0);
      REQUIRE(k.idm(st.s.data(), st.sd.data(), st.sdd.data(), down.data(), gd.data()) == 0);
      for (int a = 0; a < 2; ++a) {
        double sum = 0;
        for (const auto& e : entries) sum += Y[a * nd + column(e)];
        INFO(param << " actuator " << a);
        CHECK((gu[a] - gd[a]) / (2 * h) == Approx(sum).epsilon(1e-7).margin(1e-9));
      }
    }
  }
}
