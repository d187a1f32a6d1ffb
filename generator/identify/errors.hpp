// The two ways `kedyn identify` fails on its input (both exit 1): a mistake in
// a data file, located in it, and data that cannot give a trustworthy fit.
#pragma once

#include <stdexcept>
#include <string>

#include "model/model.hpp"

namespace kedyn {

// A mistake in a CSV file: "FILE:LINE:COL: message", or "FILE: message" when
// it has no place in the file (pos.line == 0: the file cannot be opened, ...).
class DataFileError : public std::runtime_error {
 public:
  DataFileError(std::string file, SourcePos pos, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), pos_(pos) {}
  const std::string& file() const { return file_; }
  SourcePos pos() const { return pos_; }
  std::string formatted() const {
    if (pos_.line <= 0) return file_ + ": " + what();
    return file_ + ":" + std::to_string(pos_.line) + ":" + std::to_string(pos_.col) + ": " + what();
  }

 private:
  std::string file_;
  SourcePos pos_;
};

// Data that cannot determine the base parameters (no usable sample, fewer
// equations than unknowns): no estimate is printed rather than a wrong one.
class IdentifyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kedyn
