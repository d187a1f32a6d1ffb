// `kedyn identify` (SPEC §11): the base parameters of a robot estimated from
// measured samples. The problem comes from the generated kernel; everything
// numeric after it (CSV, stacking, least squares, results) is here.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "identify/least_squares.hpp"

namespace kedyn {

// What identification needs from a generated kernel (built by identify_problem() from the generator's output).
struct IdentifyProblem {
  std::string robot;
  std::vector<std::string> state_columns;  // CSV names of s's entries in s order: "s:p1.x.0", "s:p1.x.1", ... (SPEC §11)
  std::vector<std::string> rate_columns;   // names of sd's entries: "p1.x_dot.0" ... WITHOUT prefix; CSV columns are "sd:"+name and "sdd:"+name
  std::vector<std::string> actuators;      // "p1.tau", ...: CSV columns "gamma:p1.tau"; with --joints also "q:p1.tau", "qd:p1.tau", "qdd:p1.tau"
  struct Base {
    std::string name;
    std::vector<std::pair<std::string, double>> combination;
  };
  std::vector<Base> base;            // the base parameters beta, in Yb's column order
  std::vector<double> beta_default;  // beta at the robot file's defaults (for the report's comparison column)
  // Yb (n_actuators x n_base, row-major) at one sample; returns 0 when ok (else a kernel status code 1..5; the sample is skipped and counted)
  std::function<int(const double* s, const double* sd, const double* sdd, double* Yb)> regressor_base;
  // --joints: (s, sd, sdd) from joint readings; s holds the guess on entry (the previous row's state); returns 0 when ok. Empty when the robot has no from_joints.
  std::function<int(const double* q, const double* qd, const double* qdd, double* s, double* sd, double* sdd)> from_joints;
  std::vector<double> home_state;  // s at home: from_joints' first guess
};

// Builds the problem from a generated kernel (identify/problem_from_kernel.cpp).
struct Generated;
IdentifyProblem identify_problem(const Generated& g);

struct IdentifyOptions {
  std::string data_file;
  std::string validate_file;  // empty: no validation
  bool joints = false;        // columns q:, qd:, qdd: mapped through from_joints
  bool weighted = true;       // false: --unweighted, ordinary least squares only
};

// The rows of one file that went into a Regression, and why the others did not.
struct StackedSamples {
  Regression regression;
  size_t rows = 0;                   // sample rows in the file
  size_t skipped_regressor[7] = {};  // by status: [1..5] kernel codes, [6] another code, [0] a non-finite Yb
  size_t skipped_joints[7] = {};     // the same for from_joints
  size_t skipped() const;
};

struct IdentifyOutcome {
  Fit fit;
  StackedSamples data;
  std::optional<StackedSamples> check;
  std::optional<Residuals> validation;  // with validate_file
  std::string summary;                  // the text for stdout
  std::string json;                     // RESULT.json
};

// Reads DATA (and the check file), evaluates the regressor on every row,
// fits, validates. Writes warnings, skip counts and progress to `log` (one
// line each). Throws DataFileError for a bad file and IdentifyError when
// the data cannot give an estimate; writes no file.
IdentifyOutcome run_identify(const IdentifyProblem& problem, const IdentifyOptions& options, std::ostream& log);

// One file's samples stacked through the problem's regressor (and, with
// `joints`, from_joints). Unknown columns add warnings "FILE: warning: ...".
StackedSamples stack_samples(const IdentifyProblem& problem, const std::string& file, bool joints,
                             std::ostream& log);

}  // namespace kedyn
