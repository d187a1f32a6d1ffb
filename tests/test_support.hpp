// Shared helpers of the generator tests: the bundled robot files as text.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string robot_text(const std::string& name) {
  return read_text(std::string(KEDYN_SOURCE_DIR) + "/robots/" + name + ".yaml");
}

// text with the first occurrence of `from` replaced by `to` (which must exist).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replaced: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}
