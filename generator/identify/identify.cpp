#include "identify/identify.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "identify/errors.hpp"
#include "identify/samples_csv.hpp"

namespace kedyn {

namespace {

constexpr const char* status_names[7] = {"non-finite Yb",  "leg_singular", "platform_singular", "not_converged",
                                         "unreachable",    "invalid_input", "another status"};

size_t status_slot(int status) { return status >= 1 && status <= 5 ? size_t(status) : 6; }

// Above this many rows a file reports its progress every 10 %.
constexpr size_t progress_rows = 20000;

bool all_finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string names_of(const IdentifyProblem& p, const std::vector<size_t>& which) {
  std::vector<std::string> names;
  for (size_t j : which) names.push_back(p.base[j].name);
  return join(names);
}

// printf into a std::string
template <class... A>
std::string format(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// "1.2345678e-03", or "inf"/"n/a" (NaN: not estimable)
std::string number(double v, int digits = 7) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format("%.*e", digits - 1, v);
}

// JSON: the shortest text that reads back as the same double; null when not finite.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += format("\\u%04x", unsigned(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_array(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + json_number(v[i]);
  return out + "]";
}

std::string json_residuals(const Residuals& r) {
  return "{\"rms\": " + json_array(r.rms) + ", \"rms_rel\": " + json_array(r.rms_rel) + "}";
}

std::string result_json(const IdentifyProblem& p, const IdentifyOutcome& o) {
  std::string j = "{\n";
  j += "  \"robot\": " + json_string(p.robot) + ",\n";
  j += "  \"samples\": " + std::to_string(o.data.regression.samples()) + ",\n";
  j += "  \"condition\": " + json_number(o.fit.condition) + ",\n";
  j += "  \"base_parameters\": [";
  for (size_t b = 0; b < p.base.size(); ++b) {
    j += b ? ",\n    " : "\n    ";
    j += "{\"name\": " + json_string(p.base[b].name) + ", \"combination\": {";
    const auto& c = p.base[b].combination;
    for (size_t i = 0; i < c.size(); ++i) j += (i ? ", " : "") + json_string(c[i].first) + ": " + json_number(c[i].second);
    j += "}, \"estimate\": " + json_number(o.fit.estimate[b]) + ", \"std\": " + json_number(o.fit.std[b]) + "}";
  }
  j += "\n  ],\n";
  j += "  \"fit\": " + json_residuals(o.fit.residuals) + ",\n";
  j += "  \"validation\": " + (o.validation ? json_residuals(*o.validation) : std::string("null")) + "\n";
  return j + "}\n";
}

std::string residual_line(const IdentifyProblem& p, const Residuals& r) {
  std::string out;
  for (size_t a = 0; a < p.actuators.size(); ++a)
    out += (a ? ", " : " ") + p.actuators[a] + " " + number(r.rms[a], 4) + " (" +
           (std::isfinite(r.rms_rel[a]) ? format("%.3g %%", 100 * r.rms_rel[a]) : std::string("n/a")) + ")";
  return out;
}

std::string skipped_text(const StackedSamples& s) {
  std::string out;
  auto part = [&](const char* who, const size_t (&counts)[7]) {
    std::string p;
    for (size_t i : {1, 2, 3, 4, 5, 6, 0})
      if (counts[i]) p += (p.empty() ? "" : ", ") + std::to_string(counts[i]) + " " + status_names[i];
    if (!p.empty()) out += (out.empty() ? "" : "; ") + std::string(who) + ": " + p;
  };
  part("from_joints", s.skipped_joints);
  part("regressor", s.skipped_regressor);
  return out;
}

std::string summary_text(const IdentifyProblem& p, const IdentifyOptions& opt, const IdentifyOutcome& o) {
  const Fit& f = o.fit;
  std::string t = p.robot + ": " + std::to_string(o.data.regression.samples()) + " samples of " + opt.data_file;
  if (o.data.skipped()) t += " (" + std::to_string(o.data.skipped()) + " skipped)";
  t += ", " + std::to_string(p.actuators.size()) + " actuators, " + std::to_string(p.base.size()) +
       " base parameters, " +
       (f.weighted ? "weighted least squares (1/sigma^2 per actuator)" : "ordinary least squares") + "\n";
  size_t width = std::string("base parameter").size();
  for (const auto& b : p.base) width = std::max(width, b.name.size());
  t += format("  %-*s  %15s  %10s  %10s  %15s\n", int(width), "base parameter", "estimate", "std", "rel. std",
              "default");
  for (size_t j = 0; j < p.base.size(); ++j) {
    const double rel = f.std[j] / std::abs(f.estimate[j]);
    const std::string rel_text = std::isfinite(rel) ? format("%.3g %%", 100 * rel) : std::isnan(f.std[j]) ? "n/a" : "inf";
    const std::string def = p.beta_default.size() == p.base.size() ? number(p.beta_default[j]) : "-";
    t += format("  %-*s  %15s  %10s  %10s  %15s\n", int(width), p.base[j].name.c_str(), number(f.estimate[j]).c_str(),
                number(f.std[j], 3).c_str(), rel_text.c_str(), def.c_str());
  }
  t += "condition number " + (std::isfinite(f.condition) ? format("%.4g", f.condition) : std::string("inf")) +
       " (stacked Yb, columns scaled to unit norm)\n";
  t += "RMS residual, fit:" + residual_line(p, f.residuals) + "\n";
  if (o.validation)
    t += "RMS residual, validation (" + opt.validate_file + ", " + std::to_string(o.check->regression.samples()) +
         " samples):" + residual_line(p, *o.validation) + "\n";
  return t;
}

std::vector<std::string> prefixed(const char* prefix, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(prefix + n);
  return out;
}

}  // namespace

size_t StackedSamples::skipped() const {
  size_t n = 0;
  for (size_t i = 0; i < 7; ++i) n += skipped_regressor[i] + skipped_joints[i];
  return n;
}

StackedSamples stack_samples(const IdentifyProblem& p, const std::string& file, bool joints, std::ostream& log) {
  const size_t ns = p.state_columns.size(), nr = p.rate_columns.size(), k = p.actuators.size(), nb = p.base.size();
  if (!p.regressor_base) throw std::logic_error("identify: the problem has no regressor_base");
  if (joints && p.home_state.size() != ns)
    throw IdentifyError(file + ": --joints needs the home: pose as from_joints' first guess, and the robot file has none");
  const Samples samples = read_samples_csv(file);

  // The columns each row is read from, in the order of the buffers below.
  std::vector<std::string> required;
  if (joints) {
    for (const char* pre : {"q:", "qd:", "qdd:"})
      for (auto& n : prefixed(pre, p.actuators)) required.push_back(std::move(n));
  } else {
    required = p.state_columns;
    for (const char* pre : {"sd:", "sdd:"})
      for (auto& n : prefixed(pre, p.rate_columns)) required.push_back(std::move(n));
  }
  for (auto& n : prefixed("gamma:", p.actuators)) required.push_back(std::move(n));
  std::vector<std::string> warnings;
  const std::vector<size_t> index = find_columns(samples, required, &warnings);
  for (const auto& w : warnings) log << file << ": warning: " << w << "\n";

  StackedSamples out;
  out.rows = samples.rows();
  Regression& reg = out.regression;
  reg.n_actuators = k;
  reg.n_base = nb;
  reg.phi.resize(out.rows * k * nb);
  reg.gamma.resize(out.rows * k);
  std::vector<double> inputs(index.size());  // the row's required cells, in `required` order
  std::vector<double> s(ns), sd(nr), sdd(nr), guess = p.home_state;
  size_t used = 0;
  for (size_t r = 0; r < out.rows; ++r) {
    if (out.rows > progress_rows && r > 0 && (r * 10) / out.rows != ((r - 1) * 10) / out.rows)
      log << file << ": " << (r * 10) / out.rows * 10 << " % of " << out.rows << " rows evaluated\n";
    const double* row = samples.row(r);
    for (size_t i = 0; i < index.size(); ++i) inputs[i] = row[index[i]];
    const double* measured = inputs.data() + (joints ? 3 * k : ns + 2 * nr);
    if (joints) {
      // warm start: from the last row whose readings from_joints could map
      std::copy(guess.begin(), guess.end(), s.begin());
      const int st = p.from_joints(inputs.data(), inputs.data() + k, inputs.data() + 2 * k, s.data(), sd.data(), sdd.data());
      if (st != 0) {
        ++out.skipped_joints[status_slot(st)];
        continue;
      }
      std::copy(s.begin(), s.end(), guess.begin());
    } else {
      std::copy(inputs.begin(), inputs.begin() + ptrdiff_t(ns), s.begin());
      std::copy(inputs.begin() + ptrdiff_t(ns), inputs.begin() + ptrdiff_t(ns + nr), sd.begin());
      std::copy(inputs.begin() + ptrdiff_t(ns + nr), inputs.begin() + ptrdiff_t(ns + 2 * nr), sdd.begin());
    }
    double* yb = reg.phi.data() + used * k * nb;
    const int st = p.regressor_base(s.data(), sd.data(), sdd.data(), yb);
    if (st != 0) {
      ++out.skipped_regressor[status_slot(st)];
      continue;
    }
    if (!all_finite(yb, k * nb)) {
      ++out.skipped_regressor[0];
      continue;
    }
    std::copy(measured, measured + k, reg.gamma.begin() + ptrdiff_t(used * k));
    ++used;
  }
  reg.phi.resize(used * k * nb);
  reg.gamma.resize(used * k);
  if (out.rows > progress_rows) log << file << ": 100 % of " << out.rows << " rows evaluated\n";
  if (out.skipped())
    log << file << ": " << out.skipped() << " of " << out.rows << " samples skipped (" << skipped_text(out) << ")\n";
  return out;
}

IdentifyOutcome run_identify(const IdentifyProblem& p, const IdentifyOptions& opt, std::ostream& log) {
  if (opt.joints && !p.from_joints)
    throw IdentifyError(p.robot + ": --joints needs from_joints, and this robot's kernel has none");
  IdentifyOutcome o;
  o.data = stack_samples(p, opt.data_file, opt.joints, log);
  if (!opt.validate_file.empty()) o.check = stack_samples(p, opt.validate_file, opt.joints, log);

  const Regression& reg = o.data.regression;
  if (reg.samples() == 0)
    throw IdentifyError(opt.data_file + ": no usable sample (all " + std::to_string(o.data.rows) + " skipped)");
  if (reg.equations() < p.base.size()) {
    std::vector<size_t> all(p.base.size());
    for (size_t j = 0; j < all.size(); ++j) all[j] = j;
    throw IdentifyError(opt.data_file + ": " + std::to_string(reg.samples()) + " usable samples x " +
                        std::to_string(reg.n_actuators) + " actuators = " + std::to_string(reg.equations()) +
                        " equations for " + std::to_string(p.base.size()) +
                        " base parameters: the data cannot separate " + names_of(p, all) + "; record more samples");
  }
  o.fit = fit_base_parameters(reg, opt.weighted);
  if (!o.fit.inseparable.empty())
    log << opt.data_file << ": warning: poor excitation, condition number "
        << (std::isfinite(o.fit.condition) ? format("%.3g", o.fit.condition) : std::string("inf")) << " (above "
        << format("%g", poor_condition) << "): the data cannot separate " << names_of(p, o.fit.inseparable) << "\n";
  if (reg.equations() == p.base.size())
    log << opt.data_file << ": warning: as many equations as base parameters: no residual is left to estimate the "
        << "standard deviations\n";
  if (o.check) {
    if (o.check->regression.samples() == 0)
      throw IdentifyError(opt.validate_file + ": no usable sample (all " + std::to_string(o.check->rows) + " skipped)");
    o.validation = residuals(o.check->regression, o.fit.estimate);
  }
  o.summary = summary_text(p, opt, o);
  o.json = result_json(p, o);
  return o;
}

}  // namespace kedyn
