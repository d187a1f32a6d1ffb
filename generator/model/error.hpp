// A mistake in a robot file, located in it: printed as FILE:LINE:COL: message.
#pragma once

#include <stdexcept>
#include <string>

#include "model/model.hpp"

namespace kedyn {

class RobotFileError : public std::runtime_error {
 public:
  RobotFileError(std::string file, SourcePos pos, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), pos_(pos) {}
  const std::string& file() const { return file_; }
  SourcePos pos() const { return pos_; }
  // "FILE:LINE:COL: message"
  std::string formatted() const;

 private:
  std::string file_;
  SourcePos pos_;
};

}  // namespace kedyn
