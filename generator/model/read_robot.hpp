// Robot file (YAML, docs/robot-file.md) -> Model. Every mistake is reported as a
// RobotFileError located in the file; warnings (a non-unit axis that was
// normalised, ...) are appended to `warnings` as ready-to-print lines.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace kedyn {

Model read_robot_file(const std::string& path, std::vector<std::string>* warnings = nullptr);
Model read_robot_text(const std::string& text, const std::string& file_name,
                      std::vector<std::string>* warnings = nullptr);

}  // namespace kedyn
