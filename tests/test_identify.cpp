// `kedyn identify`'s numeric side on hand-built problems: a synthetic linear
// regressor (2 actuators, 3 base parameters, Yb a fixed nonlinear function of
// s, sd, sdd), CSV files in a temporary directory. Exact data recovers β and
// predicts a check set; 1 % noise stays within 5 std; column order, unknown
// columns, every CSV error and a missing column; skipped samples; too few
// equations; two identical columns; the JSON result; --joints' warm start.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

#include "identify/errors.hpp"
#include "identify/identify.hpp"
#include "identify/samples_csv.hpp"

using namespace kedyn;
namespace fs = std::filesystem;

namespace {

const std::vector<double> beta_true = {1.5, -0.25, 0.8};

// Yb of the synthetic robot; `identical` makes column 2 equal to column 0.
void synthetic_yb(const double* s, const double* sd, const double* sdd, double* yb, bool identical) {
  yb[0] = sdd[0] + std::sin(s[0]);
  yb[1] = sd[0] * sd[1];
  yb[2] = identical ? yb[0] : std::cos(s[1]) * sdd[1];
  yb[3] = s[1] * sd[0];
  yb[4] = sdd[1] + std::cos(s[0]);
  yb[5] = identical ? yb[3] : std::sin(s[0] + s[1]);
}

// s[0] beyond this is "singular": the regressor returns status 2
constexpr double singular_s0 = 4.0;

IdentifyProblem synthetic_problem(bool identical = false) {
  IdentifyProblem p;
  p.robot = "synthetic";
  p.state_columns = {"s:p1.x.0", "s:p1.x.1"};
  p.rate_columns = {"p1.x_dot.0", "p1.x_dot.1"};
  p.actuators = {"p1.tau", "p2.tau"};
  p.base = {{"m1", {{"m1", 1.0}}}, {"fv1", {{"fv1", 1.0}}}, {"zz2R", {{"zz2", 1.0}, {"m2", 0.0225}}}};
  p.beta_default = {1.4, -0.2, 0.75};
  p.regressor_base = [identical](const double* s, const double* sd, const double* sdd, double* yb) {
    if (s[0] > singular_s0) {
      std::fill(yb, yb + 6, 0.0);
      return 2;
    }
    synthetic_yb(s, sd, sdd, yb, identical);
    return 0;
  };
  p.home_state = {0.1, -0.2};
  return p;
}

std::vector<std::string> canonical_columns(const IdentifyProblem& p) {
  std::vector<std::string> c = p.state_columns;
  for (const char* pre : {"sd:", "sdd:"})
    for (const auto& r : p.rate_columns) c.push_back(pre + r);
  for (const auto& a : p.actuators) c.push_back("gamma:" + a);
  return c;
}

using Rows = std::vector<std::vector<double>>;

// n samples in canonical column order; Gaussian noise of `noise` times each
// actuator's RMS torque (per actuator: noise[a]).
Rows make_rows(size_t n, unsigned seed, std::vector<double> noise = {0, 0}, bool identical = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Rows rows;
  double yb[6];
  std::vector<double> sum2(2, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double s[2] = {u(rng), u(rng)}, sd[2] = {2 * u(rng), 2 * u(rng)}, sdd[2] = {5 * u(rng), 5 * u(rng)};
    synthetic_yb(s, sd, sdd, yb, identical);
    std::vector<double> r = {s[0], s[1], sd[0], sd[1], sdd[0], sdd[1]};
    for (int a = 0; a < 2; ++a) {
      const double g = yb[3 * a] * beta_true[0] + yb[3 * a + 1] * beta_true[1] + yb[3 * a + 2] * beta_true[2];
      r.push_back(g);
      sum2[a] += g * g;
    }
    rows.push_back(r);
  }
  std::normal_distribution<double> gauss(0, 1);
  for (int a = 0; a < 2; ++a) {
    const double sigma = noise[a] * std::sqrt(sum2[a] / double(n));
    for (auto& r : rows) r[6 + a] += sigma * gauss(rng);
  }
  return rows;
}

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("kedyn_test_identify_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

const TempDir& tmp() {
  static TempDir dir;
  return dir;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string f = tmp().file(name);
  std::ofstream(f, std::ios::binary) << text;
  return f;
}

// Writes rows under `columns`; `order` picks and orders the columns written.
std::string write_csv(const std::string& name, const std::vector<std::string>& columns, const Rows& rows,
                      std::vector<size_t> order = {}) {
  if (order.empty())
    for (size_t c = 0; c < columns.size(); ++c) order.push_back(c);
  std::ostringstream out;
  out.precision(17);
  out << "# synthetic samples\n";
  for (size_t i = 0; i < order.size(); ++i) out << (i ? "," : "") << columns[order[i]];
  out << "\n";
  for (const auto& r : rows) {
    for (size_t i = 0; i < order.size(); ++i) out << (i ? "," : "") << r[order[i]];
    out << "\n";
  }
  return write_text(name, out.str());
}

double rel_err(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The formatted error of parsing `text` as CSV file "f.csv" ("" if none).
std::string csv_error(const std::string& text) {
  try {
    parse_samples_csv(text, "f.csv");
  } catch (const DataFileError& e) {
    return e.formatted();
  }
  return "";
}

// A small JSON checker: the text is one valid JSON value; collects every
// key as its path ("fit.rms"; arrays add nothing: "base_parameters.name").
struct Json {
  explicit Json(const std::string& text) : t(text) {}
  const std::string& t;
  size_t i = 0;
  std::set<std::string> keys;
  void ws() {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
  }
  bool lit(const char* w) {
    const size_t n = std::strlen(w);
    if (t.compare(i, n, w) != 0) return false;
    i += n;
    return true;
  }
  bool str(std::string* out) {
    if (i >= t.size() || t[i] != '"') return false;
    ++i;
    std::string s;
    while (i < t.size() && t[i] != '"') {
      if (t[i] == '\\') ++i;
      s += t[i++];
    }
    if (i >= t.size()) return false;
    ++i;
    if (out) *out = s;
    return true;
  }
  bool num() {
    const char* b = t.c_str() + i;
    char* e = nullptr;
    std::strtod(b, &e);
    if (e == b || *b == '+' || *b == '.' || std::isalpha(static_cast<unsigned char>(*b))) return false;
    i += size_t(e - b);
    return true;
  }
  bool value(const std::string& path) {
    ws();
    if (i >= t.size()) return false;
    if (t[i] == '{') {
      ++i;
      ws();
      if (i < t.size() && t[i] == '}') return ++i, true;
      while (true) {
        ws();
        std::string k;
        if (!str(&k)) return false;
        const std::string kp = path.empty() ? k : path + "." + k;
        keys.insert(kp);
        ws();
        if (i >= t.size() || t[i++] != ':') return false;
        if (!value(kp)) return false;
        ws();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        return i < t.size() && t[i++] == '}';
      }
    }
    if (t[i] == '[') {
      ++i;
      ws();
      if (i < t.size() && t[i] == ']') return ++i, true;
      while (true) {
        if (!value(path)) return false;
        ws();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        return i < t.size() && t[i++] == ']';
      }
    }
    if (t[i] == '"') return str(nullptr);
    if (lit("null") || lit("true") || lit("false")) return true;
    return num();
  }
  bool parse() {
    if (!value("")) return false;
    ws();
    return i == t.size();
  }
};

}  // namespace

TEST_CASE("exact data recovers beta to 1e-10 and predicts a check set") {
  const IdentifyProblem p = synthetic_problem();
  const auto cols = canonical_columns(p);
  IdentifyOptions o;
  o.data_file = write_csv("exact.csv", cols, make_rows(200, 1));
  o.validate_file = write_csv("exact_check.csv", cols, make_rows(100, 2));
  for (bool weighted : {true, false}) {
    o.weighted = weighted;
    std::ostringstream log;
    const IdentifyOutcome r = run_identify(p, o, log);
    CHECK(log.str().empty());
    CHECK(r.fit.weighted == weighted);
    REQUIRE(r.fit.estimate.size() == 3);
    for (size_t j = 0; j < 3; ++j) CHECK(rel_err(r.fit.estimate[j], beta_true[j]) < 1e-10);
    CHECK(r.data.regression.samples() == 200);
    CHECK(r.fit.condition > 1);
    CHECK(r.fit.condition < 1e3);
    REQUIRE(r.validation);
    for (size_t a = 0; a < 2; ++a) {
      CHECK(r.fit.residuals.rms_rel[a] < 1e-10);
      CHECK(r.validation->rms_rel[a] < 1e-10);
    }
    CHECK(r.summary.find("m1") != std::string::npos);
    CHECK(r.summary.find("condition number") != std::string::npos);
    CHECK(r.summary.find("validation") != std::string::npos);
  }
}

TEST_CASE("1 % Gaussian noise: every estimate within 5 std, validation rms_rel about 1 %") {
  const IdentifyProblem p = synthetic_problem();
  const auto cols = canonical_columns(p);
  IdentifyOptions o;
  o.data_file = write_csv("noisy.csv", cols, make_rows(2000, 3, {0.01, 0.01}));
  o.validate_file = write_csv("noisy_check.csv", cols, make_rows(2000, 4, {0.01, 0.01}));
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  for (size_t j = 0; j < 3; ++j) {
    INFO("parameter " << j << " estimate " << r.fit.estimate[j] << " std " << r.fit.std[j]);
    CHECK(r.fit.std[j] > 0);
    CHECK(r.fit.std[j] < 0.01 * std::abs(beta_true[j]));
    CHECK(std::abs(r.fit.estimate[j] - beta_true[j]) < 5 * r.fit.std[j]);
  }
  for (size_t a = 0; a < 2; ++a) {
    CHECK(r.validation->rms_rel[a] > 0.009);
    CHECK(r.validation->rms_rel[a] < 0.0115);
    CHECK(r.fit.residuals.rms_rel[a] > 0.009);
    CHECK(r.fit.residuals.rms_rel[a] < 0.0115);
  }
}

TEST_CASE("weights follow each actuator's residual: 1 % and 10 % noise") {
  const IdentifyProblem p = synthetic_problem();
  IdentifyOptions o;
  o.data_file = write_csv("unequal.csv", canonical_columns(p), make_rows(3000, 5, {0.01, 0.1}));
  std::ostringstream log;
  const IdentifyOutcome w = run_identify(p, o, log);
  o.weighted = false;
  const IdentifyOutcome u = run_identify(p, o, log);
  REQUIRE(w.fit.sigma.size() == 2);
  // σ_k, the weight's, is the actuator's residual: its noise level
  for (size_t a = 0; a < 2; ++a) {
    const double measured = w.fit.residuals.rms[a] / w.fit.residuals.rms_rel[a];
    CHECK(w.fit.sigma[a] / measured == Approx(a == 0 ? 0.01 : 0.1).epsilon(0.1));
  }
  for (size_t j = 0; j < 3; ++j) {
    CHECK(std::abs(w.fit.estimate[j] - beta_true[j]) < 5 * w.fit.std[j]);
    CHECK(std::abs(u.fit.estimate[j] - beta_true[j]) < 5 * u.fit.std[j]);
  }
  // weighting helps the parameter that both actuators see (m1's column 0 and 3)
  CHECK(w.fit.std[0] < u.fit.std[0]);
}

TEST_CASE("any column order, an unknown column is a warning") {
  const IdentifyProblem p = synthetic_problem();
  auto cols = canonical_columns(p);
  cols.push_back("temperature");
  Rows rows = make_rows(50, 6);
  for (auto& r : rows) r.push_back(21.5);
  IdentifyOptions o;
  o.data_file = write_csv("shuffled.csv", cols, rows, {7, 8, 3, 0, 6, 2, 5, 1, 4});
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  for (size_t j = 0; j < 3; ++j) CHECK(rel_err(r.fit.estimate[j], beta_true[j]) < 1e-10);
  CHECK(log.str() == o.data_file + ": warning: unknown column 'temperature' ignored\n");
}

TEST_CASE("CSV: comments, blank lines, spaces, CRLF, a leading +") {
  const Samples s = parse_samples_csv("# header next\r\n\r\n a , b # trailing\r\n  \r\n 1 , 2 # x\r\n+3,-4e-1\r\n# end", "f.csv");
  CHECK(s.columns == std::vector<std::string>{"a", "b"});
  CHECK(s.header_line == 3);
  REQUIRE(s.rows() == 2);
  CHECK(s.lines == std::vector<int>{5, 6});
  CHECK(s.values == std::vector<double>{1, 2, 3, -0.4});
  // no newline at the end, LF only
  CHECK(parse_samples_csv("x\n7", "f.csv").values == std::vector<double>{7});
}

TEST_CASE("CSV errors: FILE:LINE:COL and the message") {
  CHECK(csv_error("a,b\n1,abc\n") == "f.csv:2:3: 'abc' is not a number");
  CHECK(csv_error("a,b\n1,  abc  # c\n") == "f.csv:2:5: 'abc' is not a number");
  CHECK(csv_error("# c\na,b\n\n1,2\n1.5e,2\n") == "f.csv:5:1: '1.5e' is not a number");
  CHECK(csv_error("a,b\n1,2x\n") == "f.csv:2:3: '2x' is not a number");
  CHECK(csv_error("a,b\n1,nan\n") == "f.csv:2:3: 'nan' is not a finite number");
  CHECK(csv_error("a,b\n1,-inf\n") == "f.csv:2:3: '-inf' is not a finite number");
  CHECK(csv_error("a,b\n1e999,1\n") == "f.csv:2:1: '1e999' is not a finite number");
  CHECK(csv_error("a,b\n1,\n") == "f.csv:2:3: empty cell (expected a number)");
  CHECK(csv_error("a,b\n1,2,3\n") == "f.csv:2:1: expected 2 cells (one per column of the header), got 3");
  CHECK(csv_error("a,b\n1,2\n\n  4\n") == "f.csv:4:1: expected 2 cells (one per column of the header), got 1");
  CHECK(csv_error("a,b\r\n1,2\r\n1;2\r\n") == "f.csv:3:1: expected 2 cells (one per column of the header), got 1");
  CHECK(csv_error("") == "f.csv: no header row (the file has no line but blanks and comments)");
  CHECK(csv_error("# only\n\n  \n") == "f.csv: no header row (the file has no line but blanks and comments)");
  CHECK(csv_error("\na,b\n# none\n") == "f.csv:2:1: a header but no sample row");
  CHECK(csv_error("a,b, a\n1,2,3\n") == "f.csv:1:6: duplicated column 'a' (also column 1 of the header)");
  CHECK(csv_error("a,,b\n1,2,3\n") == "f.csv:1:3: empty column name in the header");
  // columns count characters, not bytes
  CHECK(csv_error("\u00fc,\u00fc\n1,2\n") == "f.csv:1:3: duplicated column '\u00fc' (also column 1 of the header)");
  const std::string missing = tmp().file("no_such_dir/none.csv");
  try {
    read_samples_csv(missing);
    FAIL("no error");
  } catch (const DataFileError& e) {
    CHECK(e.formatted().rfind(missing + ": cannot open the file", 0) == 0);
  }
}

TEST_CASE("a missing column is named, with how many others are missing") {
  const IdentifyProblem p = synthetic_problem();
  const auto cols = canonical_columns(p);
  IdentifyOptions o;
  o.data_file = write_csv("missing.csv", cols, make_rows(10, 7), {0, 1, 2, 3, 4, 6});  // no sdd:…1, gamma:p2.tau
  std::ostringstream log;
  try {
    run_identify(p, o, log);
    FAIL("no error");
  } catch (const DataFileError& e) {
    CHECK(e.formatted() == o.data_file + ":2:1: missing column 'sdd:p1.x_dot.1' (and 1 other of the 8 required columns)");
  }
  o.data_file = write_csv("missing1.csv", cols, make_rows(10, 7), {0, 1, 2, 3, 4, 5, 6});
  try {
    run_identify(p, o, log);
    FAIL("no error");
  } catch (const DataFileError& e) {
    CHECK(e.formatted() == o.data_file + ":2:1: missing column 'gamma:p2.tau'");
  }
}

TEST_CASE("samples where the regressor is not ok are skipped, counted, excluded") {
  const IdentifyProblem p = synthetic_problem();
  Rows rows = make_rows(100, 8);
  for (size_t i : {3, 50, 99}) {
    rows[i][0] = singular_s0 + 1;  // status 2
    rows[i][6] = 1e6;              // and torques that would spoil the fit
  }
  IdentifyOptions o;
  o.data_file = write_csv("skipped.csv", canonical_columns(p), rows);
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  CHECK(r.data.rows == 100);
  CHECK(r.data.skipped() == 3);
  CHECK(r.data.skipped_regressor[2] == 3);
  CHECK(r.data.regression.samples() == 97);
  for (size_t j = 0; j < 3; ++j) CHECK(rel_err(r.fit.estimate[j], beta_true[j]) < 1e-10);
  CHECK(log.str() == o.data_file + ": 3 of 100 samples skipped (regressor: 3 platform_singular)\n");
  CHECK(r.summary.find("97 samples of " + o.data_file + " (3 skipped)") != std::string::npos);
  CHECK(r.json.find("\"samples\": 97,") != std::string::npos);

  // none usable: an error, no estimate
  for (auto& row : rows) row[0] = singular_s0 + 1;
  o.data_file = write_csv("all_skipped.csv", canonical_columns(p), rows);
  try {
    run_identify(p, o, log);
    FAIL("no error");
  } catch (const IdentifyError& e) {
    CHECK(std::string(e.what()) == o.data_file + ": no usable sample (all 100 skipped)");
  }
}

TEST_CASE("fewer equations than base parameters fails and names them") {
  const IdentifyProblem p = synthetic_problem();
  IdentifyOptions o;
  o.data_file = write_csv("one.csv", canonical_columns(p), make_rows(1, 9));
  std::ostringstream log;
  try {
    run_identify(p, o, log);
    FAIL("no error");
  } catch (const IdentifyError& e) {
    CHECK(std::string(e.what()) == o.data_file +
                                       ": 1 usable samples x 2 actuators = 2 equations for 3 base parameters: the "
                                       "data cannot separate m1, fv1, zz2R; record more samples");
  }
  Regression tiny;
  tiny.n_actuators = 2;
  tiny.n_base = 3;
  tiny.phi.assign(6, 1.0);
  tiny.gamma.assign(2, 1.0);
  CHECK_THROWS_AS(fit_base_parameters(tiny, true), IdentifyError);
}

TEST_CASE("two identical columns: a warning that names both") {
  const IdentifyProblem p = synthetic_problem(true);
  IdentifyOptions o;
  o.data_file = write_csv("identical.csv", canonical_columns(p), make_rows(100, 10, {0, 0}, true));
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  CHECK(r.fit.condition > poor_condition);
  CHECK(r.fit.inseparable == std::vector<size_t>{0, 2});
  const std::string l = log.str();
  INFO(l);
  CHECK(l.rfind(o.data_file + ": warning: poor excitation, condition number ", 0) == 0);
  CHECK(l.find("the data cannot separate m1, zz2R\n") != std::string::npos);
  // only the sum of the two is determined, and the fit still reproduces Γ
  CHECK(rel_err(r.fit.estimate[0] + r.fit.estimate[2], beta_true[0] + beta_true[2]) < 1e-10);
  CHECK(rel_err(r.fit.estimate[1], beta_true[1]) < 1e-10);
  CHECK(r.fit.residuals.rms_rel[0] < 1e-10);
  CHECK(r.fit.std[0] > 1e3 * std::abs(r.fit.estimate[0]));  // not a trustworthy estimate, and it says so
}

TEST_CASE("the JSON result parses and has the SPEC keys") {
  const IdentifyProblem p = synthetic_problem();
  const auto cols = canonical_columns(p);
  IdentifyOptions o;
  o.data_file = write_csv("json.csv", cols, make_rows(40, 11, {0.01, 0.01}));
  std::ostringstream log;
  const IdentifyOutcome without = run_identify(p, o, log);
  o.validate_file = write_csv("json_check.csv", cols, make_rows(40, 12, {0.01, 0.01}));
  const IdentifyOutcome with = run_identify(p, o, log);
  for (const auto* r : {&without, &with}) {
    INFO(r->json);
    Json j(r->json);
    REQUIRE(j.parse());
    for (const char* k : {"robot", "samples", "condition", "base_parameters", "fit", "fit.rms", "fit.rms_rel",
                          "validation", "base_parameters.name", "base_parameters.combination",
                          "base_parameters.estimate", "base_parameters.std"})
      CHECK(j.keys.count(k) == 1);
    CHECK(r->json.find("\"robot\": \"synthetic\"") != std::string::npos);
    CHECK(r->json.find("\"combination\": {\"zz2\": 1, \"m2\": 0.0225}") != std::string::npos);
    // numbers read back as the same doubles
    const std::string key = "\"estimate\": ";
    const size_t at = r->json.find(key);
    REQUIRE(at != std::string::npos);
    CHECK(std::strtod(r->json.c_str() + at + key.size(), nullptr) == r->fit.estimate[0]);
  }
  CHECK(without.json.find("\"validation\": null") != std::string::npos);
  CHECK(with.json.find("\"validation\": {\"rms\": [") != std::string::npos);
  Json j(with.json);
  REQUIRE(j.parse());
  CHECK(j.keys.count("validation.rms") == 1);
  CHECK(j.keys.count("validation.rms_rel") == 1);
}

TEST_CASE("joint readings (--joints) through from_joints, warm-started from the previous good row") {
  IdentifyProblem p = synthetic_problem();
  std::vector<std::vector<double>> guesses;  // s on entry of every from_joints call
  p.from_joints = [&guesses](const double* q, const double* qd, const double* qdd, double* s, double* sd, double* sdd) {
    guesses.push_back({s[0], s[1]});
    if (q[0] > 100) {  // a reading it cannot map
      s[0] = s[1] = sd[0] = sd[1] = sdd[0] = sdd[1] = 0;
      return 3;
    }
    for (int i = 0; i < 2; ++i) s[i] = q[i], sd[i] = qd[i], sdd[i] = qdd[i];
    return 0;
  };
  Rows rows = make_rows(30, 13);
  rows[5][0] = 200;  // row 5 fails in from_joints
  std::vector<std::string> cols = {"q:p1.tau", "q:p2.tau", "qd:p1.tau", "qd:p2.tau", "qdd:p1.tau", "qdd:p2.tau",
                                   "gamma:p1.tau", "gamma:p2.tau"};
  IdentifyOptions o;
  o.joints = true;
  o.data_file = write_csv("joints.csv", cols, rows, {4, 0, 6, 2, 7, 5, 1, 3});
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  for (size_t j = 0; j < 3; ++j) CHECK(rel_err(r.fit.estimate[j], beta_true[j]) < 1e-10);
  CHECK(r.data.skipped_joints[3] == 1);
  CHECK(r.data.regression.samples() == 29);
  CHECK(log.str() == o.data_file + ": 1 of 30 samples skipped (from_joints: 1 not_converged)\n");
  REQUIRE(guesses.size() == 30);
  CHECK(guesses[0] == p.home_state);
  for (size_t i = 1; i < 30; ++i) {
    const size_t from = i == 6 ? 4 : i - 1;  // after the failed row 5: row 4's state
    CHECK(guesses[i] == std::vector<double>{rows[from][0], rows[from][1]});
  }

  // without from_joints, or without a home state: an error
  IdentifyProblem none = synthetic_problem();
  CHECK_THROWS_AS(run_identify(none, o, log), IdentifyError);
  p.home_state.clear();
  CHECK_THROWS_AS(run_identify(p, o, log), IdentifyError);
}

TEST_CASE("a long file reports its progress every 10 %") {
  const IdentifyProblem p = synthetic_problem();
  IdentifyOptions o;
  o.data_file = write_csv("long.csv", canonical_columns(p), make_rows(20001, 14));
  std::ostringstream log;
  const IdentifyOutcome r = run_identify(p, o, log);
  const std::string l = log.str();
  CHECK(std::count(l.begin(), l.end(), '\n') == 10);
  CHECK(l.find(o.data_file + ": 10 % of 20001 rows evaluated\n") != std::string::npos);
  CHECK(l.find(o.data_file + ": 100 % of 20001 rows evaluated\n") != std::string::npos);
  CHECK(l.find('\r') == std::string::npos);
  CHECK(r.data.regression.samples() == 20001);
}

TEST_CASE("least squares on small systems: scaling, condition, exactly determined") {
  Regression r;
  r.n_actuators = 1;
  r.n_base = 2;
  // columns of very different size but orthogonal: scaled, they are perfectly conditioned
  r.phi = {1, 0, 0, 1e-3, 1, 0, 0, 2e-3};
  r.gamma = {2, 3e-3, 2, 6e-3};
  Fit f = fit_base_parameters(r, true);
  CHECK(f.condition == Approx(1.0).epsilon(1e-12));
  CHECK(f.estimate[0] == Approx(2.0).epsilon(1e-12));
  CHECK(f.estimate[1] == Approx(3.0).epsilon(1e-12));
  CHECK(f.inseparable.empty());

  // two nearly parallel columns: condition far above 1e6, both named
  r.phi = {1, 1, 1, 1 + 1e-9, 2, 2, 1, 1 - 1e-9};
  f = fit_base_parameters(r, false);
  CHECK(f.condition > 1e8);
  CHECK(f.inseparable == std::vector<size_t>{0, 1});

  // as many equations as unknowns: an exact solution, no σ² to give a std
  r.phi = {1, 2, 3, 4};
  r.gamma = {5, 6};
  f = fit_base_parameters(r, true);
  CHECK(f.estimate[0] == Approx(-4.0).epsilon(1e-12));
  CHECK(f.estimate[1] == Approx(4.5).epsilon(1e-12));
  CHECK(std::isnan(f.std[0]));
  CHECK(std::isnan(f.std[1]));

  // a column that is zero everywhere: infinitely ill-conditioned, and named
  r.phi = {1, 0, 2, 0, 3, 0};
  r.gamma = {1, 2, 3};
  f = fit_base_parameters(r, true);
  CHECK(std::isinf(f.condition));
  CHECK(f.inseparable == std::vector<size_t>{1});
  CHECK(f.estimate[0] == Approx(1.0).epsilon(1e-12));
  CHECK(std::isinf(f.std[1]));
}
