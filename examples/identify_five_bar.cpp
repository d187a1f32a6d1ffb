// Identification of the planar five-bar's base parameters, on a simulated
// robot, with kedyn's generated kernel and `kedyn identify`.
//
// The workflow has three steps, two of them this program's:
//
//   identify_five_bar simulate DIR
//       The "real" robot is the five-bar with parameters that differ from the
//       robot file's (payload mE x2, friction fv, fc, fp x1.3, proximal mass
//       mp +10 %, distal mass ma -10 %, rotor inertia Irot +20 %): what
//       identification has to discover. E follows a sum of sines about home
//       (0, 0.25) m with incommensurate frequencies, sampled at 1 kHz;
//       from_pose gives the states (s, sd, sdd), idm with the true parameters
//       the torques, and 1 % Gaussian noise (of each motor's RMS torque, fixed
//       seed) is added: the "measurements". Two different trajectories go to
//       DIR/identify_data.csv (the fit) and DIR/identify_check.csv (the
//       validation), in the CSV format of `kedyn identify` (docs/cli.md).
//
//   kedyn identify robots/five_bar.yaml DIR/identify_data.csv
//       --validate DIR/identify_check.csv -o DIR/result.json   (one line)
//       The least squares fit of the base parameters beta (not this program).
//
//   identify_five_bar predict DIR
//       Reads the estimates beta^ of DIR/result.json (in Yb's column order;
//       it checks their count and names against the kernel), and on a third,
//       fresh trajectory compares three torques: the truth (true parameters,
//       no noise), the identified model Yb(s, sd, sdd) beta^ (regressor_base)
//       and the file's model (idm with the default Params). It prints the RMS
//       errors of both models per motor and beta^ against the true beta
//       (the least squares fit of Yb to the noise-free true torques, exact up
//       to rounding since gamma = Yb beta holds identically), writes
//       DIR/identify_prediction.svg, and fails (exit 1) unless the identified
//       model's RMS error is below a third of the file model's and below 2 %
//       of the RMS torque, on both motors.
//
// The program links only the generated kernel (kedyn_five_bar); it uses no
// linear algebra library (the small QR below only recovers the true beta for
// the comparison). Exit status: 0 success, 1 failure, 2 bad usage.
#include "five_bar_idm.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace kb = kedyn::five_bar;
namespace lay = kedyn::five_bar::layout;

constexpr double kPi = 3.14159265358979323846;
constexpr int kA = kb::n_actuators;
constexpr const char* kActuators[kA] = {"p1.tau", "p2.tau"};  // gamma's order

// The state entries of the CSV header (the report's `state` and `rates`),
// with their offsets into s and sd, sdd.
struct Entry {
  const char* state;
  const char* rate;
  int offset;
};
constexpr Entry kEntries[] = {{"p1.x", "p1.x_dot", lay::p1_x},
                              {"a1.x", "a1.x_dot", lay::a1_x},
                              {"p2.x", "p2.x_dot", lay::p2_x},
                              {"a2.x", "a2.x_dot", lay::a2_x}};

// The base parameters in Yb's column order, as the kernel header lists them
// (generated/five_bar/five_bar_idm.hpp) for robots/five_bar.yaml. Checked
// against result.json when the kernel has as many.
constexpr const char* kBaseNames[] = {"p1.mxR", "p1.my", "p1.JzzR", "p1.fv", "p1.fc", "a1.mxR",
                                      "a1.my",  "a1.JzzR", "a1.fv", "p2.mxR", "p2.my", "p2.JzzR",
                                      "p2.fv",  "p2.fc",  "a2.mxR", "a2.my", "a2.fv", "platform.joint.fv"};
constexpr int kBaseNamesCount = static_cast<int>(sizeof(kBaseNames) / sizeof(kBaseNames[0]));

constexpr double kRate = 1000.0;        // samples per second
constexpr double kNoise = 0.01;         // torque noise, fraction of each motor's RMS torque
constexpr std::uint64_t kSeed = 20261215;
constexpr double kMaxRatioToDefaults = 1.0 / 3.0;  // pass: identified RMS error below this x the file model's
constexpr double kMaxRelative = 0.02;              // and below this x the RMS torque

// The "real" robot: what identification has to find.
kb::Params true_params() {
  kb::Params p;  // the robot file's defaults
  p.mE *= 2.0;
  p.fv *= 1.3;
  p.fc *= 1.3;
  p.fp *= 1.3;
  p.mp *= 1.1;
  p.ma *= 0.9;
  p.Irot *= 1.2;
  return p;
}
constexpr const char* kTrueDescription =
    "payload mE x2, friction fv fc fp x1.3, mp +10 %, ma -10 %, Irot +20 % (geometry and g0 as in the file)";

// ---------------------------------------------------------------------------
// Excitation: E = home + a sum of sines per axis
// ---------------------------------------------------------------------------
constexpr double kHome[2] = {0.0, 0.25};  // m, robots/five_bar.yaml's home

struct Excitation {
  const char* name;
  double duration;        // s
  double freq[2][3];      // Hz, per axis (x, y)
  double amp[2][3];       // m
  double phase[2][3];     // rad
};

// Three different trajectories, frequencies not multiples of each other;
// each axis spans about +-4 cm and accelerates up to about 1.5 m/s^2.
constexpr Excitation kFit = {"fit",
                             6.0,
                             {{0.31, 0.87, 1.93}, {0.43, 1.21, 2.37}},
                             {{0.020, 0.012, 0.006}, {0.017, 0.010, 0.005}},
                             {{0.0, 0.7, 2.1}, {1.3, 0.2, 2.9}}};
constexpr Excitation kCheck = {"check",
                               3.0,
                               {{0.53, 1.07, 2.11}, {0.37, 0.97, 2.63}},
                               {{0.018, 0.012, 0.006}, {0.018, 0.009, 0.005}},
                               {{0.4, 1.9, 0.3}, {2.2, 0.8, 1.6}}};
constexpr Excitation kPredict = {"predict",
                                 3.0,
                                 {{0.47, 1.39, 2.23}, {0.59, 1.13, 1.79}},
                                 {{0.021, 0.010, 0.005}, {0.016, 0.011, 0.006}},
                                 {{1.1, 0.3, 2.5}, {0.6, 2.7, 0.9}}};

struct Sample {
  double t;
  std::array<double, kb::n_state> s;
  std::array<double, kb::n_rate> sd, sdd;
};

const char* status_name(kb::Status st) {
  switch (st) {
    case kb::Status::ok: return "ok";
    case kb::Status::leg_singular: return "leg_singular";
    case kb::Status::platform_singular: return "platform_singular";
    case kb::Status::not_converged: return "not_converged";
    case kb::Status::unreachable: return "unreachable";
    case kb::Status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

// The states of the trajectory's samples (from_pose at the file's geometry,
// which the true robot shares). False, with a message, if a pose fails.
bool sample_trajectory(const Excitation& ex, const kb::Params& p, std::vector<Sample>& out) {
  const long n = std::lround(ex.duration * kRate);
  out.resize(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    Sample& smp = out[static_cast<std::size_t>(k)];
    smp.t = double(k) / kRate;
    double pose[kb::n_pose] = {0, 0, 0}, twist[kb::n_twist] = {0, 0, 0}, accel[kb::n_twist] = {0, 0, 0};
    for (int ax = 0; ax < 2; ++ax) {
      pose[ax] = kHome[ax];
      for (int j = 0; j < 3; ++j) {
        const double w = 2.0 * kPi * ex.freq[ax][j], a = ex.amp[ax][j], arg = w * smp.t + ex.phase[ax][j];
        pose[ax] += a * std::sin(arg);
        twist[ax] += a * w * std::cos(arg);
        accel[ax] -= a * w * w * std::sin(arg);
      }
    }
    const kb::Status st = kb::from_pose(pose, twist, accel, p, smp.s.data(), smp.sd.data(), smp.sdd.data());
    if (st != kb::Status::ok) {
      std::fprintf(stderr, "trajectory '%s': from_pose at t = %.3f s (E = %.4f, %.4f m) returned %s\n", ex.name,
                   smp.t, pose[0], pose[1], status_name(st));
      return false;
    }
  }
  return true;
}

// gamma[k * kA + a] of every sample under the parameters p.
bool torques(const char* what, const std::vector<Sample>& smp, const kb::Params& p, std::vector<double>& gamma) {
  gamma.assign(smp.size() * kA, 0.0);
  for (std::size_t k = 0; k < smp.size(); ++k) {
    const kb::Status st = kb::idm(smp[k].s.data(), smp[k].sd.data(), smp[k].sdd.data(), p, &gamma[k * kA]);
    if (st != kb::Status::ok) {
      std::fprintf(stderr, "%s: idm at t = %.3f s returned %s\n", what, smp[k].t, status_name(st));
      return false;
    }
  }
  return true;
}

std::array<double, kA> rms(const std::vector<double>& v) {
  std::array<double, kA> r{};
  const std::size_t n = v.size() / kA;
  for (std::size_t k = 0; k < n; ++k)
    for (int a = 0; a < kA; ++a) r[a] += v[k * kA + a] * v[k * kA + a];
  for (int a = 0; a < kA; ++a) r[a] = n ? std::sqrt(r[a] / double(n)) : 0.0;
  return r;
}

std::array<double, kA> rms_difference(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  return rms(d);
}

// ---------------------------------------------------------------------------
// simulate: the measurement files
// ---------------------------------------------------------------------------
// A standard normal deviate: Box-Muller on mt19937_64's raw output (whose
// sequence the standard fixes, unlike std::normal_distribution's), so the
// files are the same on every platform.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (double(rng_() >> 11) + 0.5) * 0x1p-53;  // in (0, 1)
    const double u2 = double(rng_() >> 11) * 0x1p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

bool write_csv(const std::string& path, const Excitation& ex, const std::vector<Sample>& smp,
               const std::vector<double>& gamma, const std::array<double, kA>& sigma) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "%s: cannot open for writing: %s\n", path.c_str(), std::strerror(errno));
    return false;
  }
  std::fprintf(f, "# kedyn example identify_five_bar: simulated measurements of the five-bar (trajectory '%s')\n",
               ex.name);
  std::fprintf(f, "# true robot: %s\n", kTrueDescription);
  std::fprintf(f,
               "# E = (0, 0.25) m + sums of 3 sines per axis, %.0f Hz, %zu samples over %.1f s; states from "
               "from_pose, torques from idm\n",
               kRate, smp.size(), ex.duration);
  std::fprintf(f, "# torque noise: Gaussian, sigma %.4g N m (p1.tau), %.4g N m (p2.tau) = %.0f %% of RMS, seed %llu\n",
               sigma[0], sigma[1], kNoise * 100.0, static_cast<unsigned long long>(kSeed));
  bool first = true;
  auto column = [&](const char* prefix, const char* entry, int i) {
    std::fprintf(f, "%s%s:%s.%d", first ? "" : ",", prefix, entry, i);
    first = false;
  };
  for (const Entry& e : kEntries)
    for (int i = 0; i < 3; ++i) column("s", e.state, i);
  for (const char* prefix : {"sd", "sdd"})
    for (const Entry& e : kEntries)
      for (int i = 0; i < 3; ++i) column(prefix, e.rate, i);
  for (const char* a : kActuators) std::fprintf(f, ",gamma:%s", a);
  std::fprintf(f, "\n");
  for (std::size_t k = 0; k < smp.size(); ++k) {
    first = true;
    auto cell = [&](double v) {
      std::fprintf(f, "%s%.17g", first ? "" : ",", v);
      first = false;
    };
    for (const Entry& e : kEntries)
      for (int i = 0; i < 3; ++i) cell(smp[k].s[e.offset + i]);
    for (const auto* v : {&smp[k].sd, &smp[k].sdd})
      for (const Entry& e : kEntries)
        for (int i = 0; i < 3; ++i) cell((*v)[e.offset + i]);
    for (int a = 0; a < kA; ++a) cell(gamma[k * kA + a]);
    std::fprintf(f, "\n");
  }
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) {
    std::fprintf(stderr, "%s: write error\n", path.c_str());
    return false;
  }
  return true;
}

int simulate(const std::string& dir) {
  const kb::Params file{}, real = true_params();
  std::printf("kedyn identification example: five-bar, simulated measurements\n");
  std::printf("true robot: %s\n", kTrueDescription);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create the directory: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  Gaussian noise(kSeed);
  for (const Excitation* ex : {&kFit, &kCheck}) {
    std::vector<Sample> smp;
    std::vector<double> gamma;
    if (!sample_trajectory(*ex, file, smp) || !torques(ex->name, smp, real, gamma)) return 1;
    const std::array<double, kA> r = rms(gamma);
    const std::array<double, kA> sigma = {kNoise * r[0], kNoise * r[1]};
    for (std::size_t k = 0; k < smp.size(); ++k)
      for (int a = 0; a < kA; ++a) gamma[k * kA + a] += sigma[a] * noise();
    const std::string path = dir + (ex == &kFit ? "/identify_data.csv" : "/identify_check.csv");
    if (!write_csv(path, *ex, smp, gamma, sigma)) return 1;
    std::printf("%s: %zu samples, %.1f s at %.0f Hz, RMS torque p1.tau %.4f N m, p2.tau %.4f N m, noise %.0f %%\n",
                path.c_str(), smp.size(), ex->duration, kRate, r[0], r[1], kNoise * 100.0);
  }
  std::printf("next: kedyn identify robots/five_bar.yaml %s/identify_data.csv --validate %s/identify_check.csv -o "
              "%s/result.json\n",
              dir.c_str(), dir.c_str(), dir.c_str());
  return 0;
}

// ---------------------------------------------------------------------------
// predict: read result.json
// ---------------------------------------------------------------------------
// A small JSON reader: it walks the top-level object, skips every value but
// "robot", "samples", "condition" and "base_parameters", and in each entry of
// the latter reads "name", "estimate" and "std" (a number or null), skipping
// the rest ("combination" and whatever a later kedyn adds).
struct Estimate {
  std::string name;
  double value = NAN, std = NAN;
};
struct Result {
  std::string robot;
  double samples = NAN, condition = NAN;
  std::vector<Estimate> beta;
};

class JsonReader {
 public:
  explicit JsonReader(std::string text) : t_(std::move(text)) {}

  bool read(Result& r) {
    ws();
    if (!eat('{')) return fail("expected '{' at the start");
    ws();
    if (eat('}')) return true;
    for (;;) {
      std::string key;
      ws();
      if (!string(key)) return fail("expected a key");
      ws();
      if (!eat(':')) return fail("expected ':'");
      ws();
      bool ok = true;
      if (key == "robot") {
        ok = string(r.robot);
      } else if (key == "samples") {
        ok = number_or_null(r.samples);
      } else if (key == "condition") {
        ok = number_or_null(r.condition);
      } else if (key == "base_parameters") {
        ok = base_parameters(r.beta);
      } else {
        ok = skip();
      }
      if (!ok) return fail(("bad value of \"" + key + "\"").c_str());
      ws();
      if (eat(',')) continue;
      if (eat('}')) return true;
      return fail("expected ',' or '}'");
    }
  }
  const std::string& error() const { return error_; }

 private:
  bool base_parameters(std::vector<Estimate>& out) {
    if (!eat('[')) return false;
    ws();
    if (eat(']')) return true;
    for (;;) {
      ws();
      if (!eat('{')) return false;
      Estimate e;
      ws();
      if (!eat('}')) {
        for (;;) {
          std::string key;
          ws();
          if (!string(key)) return false;
          ws();
          if (!eat(':')) return false;
          ws();
          const bool ok = key == "name" ? string(e.name)
                          : key == "estimate" ? number_or_null(e.value)
                          : key == "std" ? number_or_null(e.std)
                                          : skip();
          if (!ok) return false;
          ws();
          if (eat(',')) continue;
          if (eat('}')) break;
          return false;
        }
      }
      out.push_back(e);
      ws();
      if (eat(',')) continue;
      return eat(']');
    }
  }

  void ws() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  bool eat(char c) {
    if (i_ < t_.size() && t_[i_] == c) return ++i_, true;
    return false;
  }
  bool literal(const char* word) {
    const std::size_t n = std::strlen(word);
    if (t_.compare(i_, n, word) != 0) return false;
    i_ += n;
    return true;
  }
  // A string; \uXXXX escapes outside ASCII become '?' (names are ASCII).
  bool string(std::string& out) {
    out.clear();
    if (!eat('"')) return false;
    while (i_ < t_.size()) {
      const char c = t_[i_++];
      if (c == '"') return true;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= t_.size()) return false;
      const char e = t_[i_++];
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (i_ + 4 > t_.size()) return false;
          const long code = std::strtol(t_.substr(i_, 4).c_str(), nullptr, 16);
          out += code < 128 ? static_cast<char>(code) : '?';
          i_ += 4;
          break;
        }
        default: out += e;  // \" \\ \/
      }
    }
    return false;
  }
  bool number_or_null(double& out) {
    if (literal("null")) return out = NAN, true;
    const char* begin = t_.c_str() + i_;
    char* end = nullptr;
    out = std::strtod(begin, &end);
    if (end == begin) return false;
    i_ += static_cast<std::size_t>(end - begin);
    return true;
  }
  bool skip() {
    if (i_ >= t_.size()) return false;
    const char c = t_[i_];
    if (c == '"') {
      std::string ignored;
      return string(ignored);
    }
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      ws();
      if (eat(close)) return true;
      for (;;) {
        ws();
        if (c == '{') {
          std::string key;
          if (!string(key)) return false;
          ws();
          if (!eat(':')) return false;
          ws();
        }
        if (!skip()) return false;
        ws();
        if (eat(',')) continue;
        return eat(close);
      }
    }
    if (literal("true") || literal("false") || literal("null")) return true;
    double ignored;
    return number_or_null(ignored);
  }
  bool fail(const char* what) {
    if (error_.empty()) error_ = std::string(what) + " at character " + std::to_string(i_ + 1);
    return false;
  }

  std::string t_;
  std::size_t i_ = 0;
  std::string error_;
};

bool read_result(const std::string& path, Result& r) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: cannot open the file (run kedyn identify ... -o %s first)\n", path.c_str(),
                 path.c_str());
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  JsonReader reader(text.str());
  if (!reader.read(r)) {
    std::fprintf(stderr, "%s: not a kedyn identify result: %s\n", path.c_str(), reader.error().c_str());
    return false;
  }
  if (r.robot != "five_bar") {
    std::fprintf(stderr, "%s: robot '%s', expected 'five_bar'\n", path.c_str(), r.robot.c_str());
    return false;
  }
  if (static_cast<int>(r.beta.size()) != kb::n_base) {
    std::fprintf(stderr, "%s: %zu base parameters, the kernel has n_base = %d (another robot file?)\n", path.c_str(),
                 r.beta.size(), kb::n_base);
    return false;
  }
  for (int j = 0; j < kb::n_base; ++j) {
    const Estimate& e = r.beta[static_cast<std::size_t>(j)];
    if (!std::isfinite(e.value)) {
      std::fprintf(stderr, "%s: base parameter %d ('%s') has no finite estimate\n", path.c_str(), j, e.name.c_str());
      return false;
    }
    if (kb::n_base == kBaseNamesCount && e.name != kBaseNames[j]) {
      std::fprintf(stderr, "%s: base parameter %d is '%s', the kernel's is '%s' (another robot file?)\n",
                   path.c_str(), j, e.name.c_str(), kBaseNames[j]);
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------
// predict: the true beta, for the comparison
// ---------------------------------------------------------------------------
// Least squares min |A x - b| by Householder QR, A m x n column-major with its
// columns scaled to unit norm first. Only to recover a beta from noise-free
// torques (the identification itself is kedyn identify's).
std::vector<double> least_squares(std::vector<double> A, std::vector<double> b, int m, int n) {
  std::vector<double> scale(static_cast<std::size_t>(n), 1.0);
  for (int j = 0; j < n; ++j) {
    double* c = &A[static_cast<std::size_t>(j) * m];
    double s = 0.0;
    for (int i = 0; i < m; ++i) s += c[i] * c[i];
    s = std::sqrt(s);
    if (s > 0.0) {
      scale[j] = s;
      for (int i = 0; i < m; ++i) c[i] /= s;
    }
  }
  for (int j = 0; j < n; ++j) {
    double* c = &A[static_cast<std::size_t>(j) * m];
    double norm = 0.0;
    for (int i = j; i < m; ++i) norm += c[i] * c[i];
    norm = std::sqrt(norm);
    if (norm == 0.0) continue;
    const double alpha = c[j] > 0 ? -norm : norm;
    c[j] -= alpha;  // v = x - alpha e_j, H = I - 2 v v^T / v^T v
    const double vv = -2.0 * alpha * c[j];  // v^T v = 2 norm^2 - 2 alpha x_j = -2 alpha v_j
    auto reflect = [&](double* y) {
      double d = 0.0;
      for (int i = j; i < m; ++i) d += c[i] * y[i];
      d = 2.0 * d / vv;
      for (int i = j; i < m; ++i) y[i] -= d * c[i];
    };
    for (int k = j + 1; k < n; ++k) reflect(&A[static_cast<std::size_t>(k) * m]);
    reflect(b.data());
    c[j] = alpha;  // R's diagonal
  }
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int j = n - 1; j >= 0; --j) {
    double r = b[j];
    for (int k = j + 1; k < n; ++k) r -= A[static_cast<std::size_t>(k) * m + j] * x[k];
    const double d = A[static_cast<std::size_t>(j) * m + j];
    x[j] = d != 0.0 ? r / d : 0.0;
  }
  for (int j = 0; j < n; ++j) x[j] /= scale[j];
  return x;
}

// beta with Yb beta = gamma, from the stacked Yb (rows k*kA + a).
std::vector<double> fit_beta(const std::vector<double>& Yb, const std::vector<double>& gamma) {
  const int m = static_cast<int>(gamma.size()), n = kb::n_base;
  std::vector<double> A(static_cast<std::size_t>(m) * n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A[static_cast<std::size_t>(j) * m + i] = Yb[static_cast<std::size_t>(i) * n + j];
  return least_squares(std::move(A), gamma, m, n);
}

// ---------------------------------------------------------------------------
// predict: the figure
// ---------------------------------------------------------------------------
struct Series {
  const std::vector<double>* y;  // y[k * kA + a]
  const char* label;
  const char* colour;
  const char* dash;  // stroke-dasharray, "" for solid
  double width;
};

std::string fmt_num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no "-0.00"
  return s;
}

struct Ticks {
  double step;
  int decimals;
  std::vector<double> values;
};
Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  const double range = std::max(hi - lo, 1e-12);
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw))), f = raw / mag;
  t.step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  const long first = static_cast<long>(std::ceil(lo / t.step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / t.step + 1e-9));
  for (long k = first; k <= last && t.values.size() < 50; ++k) t.values.push_back(double(k) * t.step);
  return t;
}

// One panel: series of actuator a against t, in the box (x0, y0, w, h).
void panel(std::string& svg, double x0, double y0, double w, double h, const std::string& title,
           const std::string& ylabel, const std::vector<Sample>& smp, int a, const std::vector<Series>& series) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : series)
    for (std::size_t k = 0; k < smp.size(); ++k) {
      lo = std::min(lo, (*s.y)[k * kA + a]);
      hi = std::max(hi, (*s.y)[k * kA + a]);
    }
  const double pad = 0.05 * std::max(hi - lo, 1e-9);
  lo -= pad, hi += pad;
  const double t1 = double(smp.size()) / kRate;  // the trajectory's duration
  auto X = [&](double t) { return x0 + w * t / t1; };
  auto Y = [&](double v) { return y0 + h * (hi - v) / (hi - lo); };
  char buf[512];
  const Ticks tt = nice_ticks(0.0, t1, 6), tv = nice_ticks(lo, hi, 5);
  svg += "<g stroke=\"#eeeeee\" stroke-width=\"1\">\n";
  for (double t : tt.values) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", X(t), y0, X(t), y0 + h);
    svg += buf;
  }
  for (double v : tv.values) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", x0, Y(v), x0 + w, Y(v));
    svg += buf;
  }
  svg += "</g>\n<g font-size=\"10\" fill=\"#444444\">\n";
  for (double t : tt.values) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n", X(t), y0 + h + 13,
                  fmt_num(t, tt.decimals).c_str());
    svg += buf;
  }
  for (double v : tv.values) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n", x0 - 4, Y(v) + 3,
                  fmt_num(v, tv.decimals).c_str());
    svg += buf;
  }
  svg += "</g>\n";
  if (lo < 0.0 && hi > 0.0) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#bbbbbb\" stroke-width=\"1\"/>\n", x0,
                  Y(0.0), x0 + w, Y(0.0));
    svg += buf;
  }
  std::snprintf(buf, sizeof buf,
                "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#888888\" "
                "stroke-width=\"1\"/>\n"
                "<text x=\"%.2f\" y=\"%.2f\" font-size=\"13\" text-anchor=\"middle\">%s</text>\n"
                "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\" text-anchor=\"middle\">t (s)</text>\n"
                "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\" text-anchor=\"middle\" "
                "transform=\"rotate(-90 %.2f %.2f)\">%s</text>\n",
                x0, y0, w, h, x0 + w / 2, y0 - 6, title.c_str(), x0 + w / 2, y0 + h + 28, x0 - 44, y0 + h / 2,
                x0 - 44, y0 + h / 2, ylabel.c_str());
  svg += buf;
  for (const Series& s : series) {
    std::snprintf(buf, sizeof buf, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s points=\"",
                  s.colour, s.width, *s.dash ? " stroke-dasharray=\"" : "", s.dash, *s.dash ? "\"" : "");
    svg += buf;
    for (std::size_t k = 0; k < smp.size(); k += 4) {  // every 4 ms: smooth enough at this scale
      std::snprintf(buf, sizeof buf, "%s%.2f,%.2f", k ? " " : "", X(smp[k].t), Y((*s.y)[k * kA + a]));
      svg += buf;
    }
    svg += "\"/>\n";
  }
}

bool write_svg(const std::string& path, const std::vector<Sample>& smp, const std::vector<double>& g_true,
               const std::vector<double>& g_id, const std::vector<double>& g_def,
               const std::array<double, kA>& rms_id, const std::array<double, kA>& rms_def) {
  std::vector<double> e_id(g_true.size()), e_def(g_true.size());
  for (std::size_t i = 0; i < g_true.size(); ++i) e_id[i] = g_id[i] - g_true[i], e_def[i] = g_def[i] - g_true[i];
  const char* blue = "#1f77b4";
  const char* orange = "#ff7f0e";
  const std::vector<Series> torque = {{&g_def, "file defaults", orange, "2 3", 1.5},
                                      {&g_true, "true", "#000000", "", 2.5},
                                      {&g_id, "identified", blue, "6 3", 1.5}};
  const std::vector<Series> error = {{&e_def, "file defaults - true", orange, "2 3", 1.5},
                                     {&e_id, "identified - true", blue, "6 3", 1.5}};
  const double W = 1000, H = 680, pw = 400, ph = 220;
  std::string svg;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                "font-family=\"sans-serif\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                "<text x=\"%.0f\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">five-bar: motor torques on a fresh "
                "trajectory, true robot vs identified model vs the robot file's model</text>\n",
                W, H, W, H, W / 2);
  svg += buf;
  for (int a = 0; a < kA; ++a) {
    const double y0 = 70 + a * (ph + 90);
    std::snprintf(buf, sizeof buf, "%s: torque", kActuators[a]);
    panel(svg, 80, y0, pw, ph, buf, "torque (N m)", smp, a, torque);
    std::snprintf(buf, sizeof buf, "%s: error (RMS identified %.2e, file %.2e N m)", kActuators[a], rms_id[a],
                  rms_def[a]);
    panel(svg, 80 + pw + 100, y0, pw, ph, buf, "error (N m)", smp, a, error);
  }
  // legend
  const std::vector<Series> legend = {torque[1], torque[2], torque[0]};
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const double x = 100 + 300 * double(i), y = H - 22;
    const Series& s = legend[i];
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s/>\n"
                  "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\">%s</text>\n",
                  x, y, x + 40, y, s.colour, s.width, *s.dash ? " stroke-dasharray=\"" : "", s.dash,
                  *s.dash ? "\"" : "", x + 48, y + 4,
                  i == 0   ? "true robot (no noise)"
                  : i == 1 ? "identified: Yb beta^ (regressor_base)"
                           : "file defaults: idm(Params{})");
    svg += buf;
  }
  svg += "</svg>\n";
  std::ofstream out(path, std::ios::binary);
  out << svg;
  out.close();
  if (!out) {
    std::fprintf(stderr, "%s: cannot write the file\n", path.c_str());
    return false;
  }
  return true;
}

int predict(const std::string& dir) {
  const std::string result_path = dir + "/result.json";
  Result res;
  if (!read_result(result_path, res)) return 1;
  std::printf("kedyn identification example: five-bar, prediction with the identified base parameters\n");
  std::printf("%s: %d base parameters (names as in the kernel%s), %.0f samples, condition number %.4g\n",
              result_path.c_str(), kb::n_base, kb::n_base == kBaseNamesCount ? ", checked" : ": not checked",
              res.samples, res.condition);

  const kb::Params file{}, real = true_params();
  std::vector<Sample> smp;
  std::vector<double> g_true, g_def;
  if (!sample_trajectory(kPredict, file, smp) || !torques("true robot", smp, real, g_true) ||
      !torques("file defaults", smp, file, g_def))
    return 1;
  const std::size_t n = smp.size();
  std::vector<double> Yb(n * kA * kb::n_base), g_id(n * kA, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double* y = &Yb[k * kA * kb::n_base];
    const kb::Status st = kb::regressor_base(smp[k].s.data(), smp[k].sd.data(), smp[k].sdd.data(), file, y);
    if (st != kb::Status::ok) {
      std::fprintf(stderr, "regressor_base at t = %.3f s returned %s\n", smp[k].t, status_name(st));
      return 1;
    }
    for (int a = 0; a < kA; ++a)
      for (int j = 0; j < kb::n_base; ++j) g_id[k * kA + a] += y[a * kb::n_base + j] * res.beta[j].value;
  }

  // The true beta and the file's, from noise-free torques: gamma = Yb beta
  // holds identically, so the fit is exact up to rounding (its residual says).
  const std::vector<double> beta_true = fit_beta(Yb, g_true), beta_def = fit_beta(Yb, g_def);
  std::vector<double> g_fit(n * kA, 0.0);
  for (std::size_t i = 0; i < n * kA; ++i)
    for (int j = 0; j < kb::n_base; ++j) g_fit[i] += Yb[i * kb::n_base + j] * beta_true[j];
  const std::array<double, kA> fit_res = rms_difference(g_fit, g_true), g_rms = rms(g_true);

  std::printf("true beta: least squares of Yb on the true noise-free torques, residual %.1e of the RMS torque\n",
              std::max(fit_res[0] / g_rms[0], fit_res[1] / g_rms[1]));
  std::printf("  %-18s %14s %14s %9s %8s %14s %9s\n", "base parameter", "estimate", "true", "error", "err/std",
              "file default", "error");
  for (int j = 0; j < kb::n_base; ++j) {
    const Estimate& e = res.beta[j];
    const double bt = beta_true[j], bd = beta_def[j];
    // A base parameter whose true value is 0 (the first moments across the
    // links): its absolute error instead of a relative one.
    const bool zero = std::fabs(bt) < 1e-12;
    char err_id[32], err_def[32], ratio[32];
    if (zero) {
      std::snprintf(err_id, sizeof err_id, "%+.1e", e.value - bt);
      if (std::fabs(bd) < 1e-12)
        std::snprintf(err_def, sizeof err_def, "0");
      else
        std::snprintf(err_def, sizeof err_def, "%+.1e", bd - bt);
    } else {
      std::snprintf(err_id, sizeof err_id, "%+.2f %%", 100.0 * (e.value - bt) / std::fabs(bt));
      std::snprintf(err_def, sizeof err_def, "%+.1f %%", 100.0 * (bd - bt) / std::fabs(bt));
    }
    if (std::isfinite(e.std) && e.std > 0)
      std::snprintf(ratio, sizeof ratio, "%+.2f", (e.value - bt) / e.std);
    else
      std::snprintf(ratio, sizeof ratio, "n/a");
    std::printf("  %-18s %14.6e %14.6e %9s %8s %14.6e %9s\n", e.name.c_str(), e.value, zero ? 0.0 : bt, err_id, ratio,
                zero && std::fabs(bd) < 1e-12 ? 0.0 : bd, err_def);
  }
  std::printf("  (error: relative to |true|, absolute where the true value is 0; err/std: (estimate - true) / std)\n");

  const std::array<double, kA> rms_id = rms_difference(g_id, g_true), rms_def = rms_difference(g_def, g_true);
  std::printf("prediction on a fresh trajectory (%zu samples, %.1f s at %.0f Hz), RMS error against the true "
              "torques:\n",
              n, kPredict.duration, kRate);
  bool pass = true;
  for (int a = 0; a < kA; ++a) {
    std::printf("  %s: RMS torque %.4e N m; identified model %.3e N m (%.3f %%), file defaults %.3e N m (%.2f %%), "
                "ratio %.3f\n",
                kActuators[a], g_rms[a], rms_id[a], 100.0 * rms_id[a] / g_rms[a], rms_def[a],
                100.0 * rms_def[a] / g_rms[a], rms_id[a] / rms_def[a]);
    pass = pass && rms_id[a] < kMaxRatioToDefaults * rms_def[a] && rms_id[a] < kMaxRelative * g_rms[a];
  }
  const std::string svg_path = dir + "/identify_prediction.svg";
  if (!write_svg(svg_path, smp, g_true, g_id, g_def, rms_id, rms_def)) return 1;
  std::printf("wrote %s\n", svg_path.c_str());
  if (!pass) {
    std::printf("FAIL: the identified model's RMS error is not below %.2f x the file model's and %.0f %% of the RMS "
                "torque on every motor\n",
                kMaxRatioToDefaults, kMaxRelative * 100.0);
    return 1;
  }
  std::printf("PASS: identified model's RMS error below %.2f x the file model's and below %.0f %% of the RMS torque\n",
              kMaxRatioToDefaults, kMaxRelative * 100.0);
  return 0;
}

void usage(std::FILE* out, const char* argv0) {
  std::fprintf(out,
               "usage: %s simulate DIR | predict DIR\n"
               "Identification of the five-bar's base parameters on a simulated robot (kedyn example).\n"
               "  simulate DIR  write DIR/identify_data.csv and DIR/identify_check.csv: two trajectories of the\n"
               "                true robot, torques with 1 %% noise\n"
               "  then          kedyn identify robots/five_bar.yaml DIR/identify_data.csv \\\n"
               "                    --validate DIR/identify_check.csv -o DIR/result.json\n"
               "  predict DIR   read DIR/result.json, compare the identified model and the file's model with the\n"
               "                true robot on a third trajectory, write DIR/identify_prediction.svg\n"
               "Exit status: 0 success, 1 failure (including a prediction that fails its bounds), 2 bad usage.\n",
               argv0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    usage(stdout, argv[0]);
    return 0;
  }
  if (argc != 3 || (std::strcmp(argv[1], "simulate") != 0 && std::strcmp(argv[1], "predict") != 0)) {
    usage(stderr, argv[0]);
    return 2;
  }
  const std::string dir = argv[2];
  return std::strcmp(argv[1], "simulate") == 0 ? simulate(dir) : predict(dir);
}
