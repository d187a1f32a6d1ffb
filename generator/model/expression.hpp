// Numeric fields of a robot file: a literal or an expression (GiNaC syntax)
// in the declared parameters.
#pragma once

#include <map>
#include <string>

#include <ginac/ginac.h>

#include "model/model.hpp"

namespace kedyn {

struct ExpressionContext {
  std::string file;
  std::map<std::string, GiNaC::ex> parameters;  // name -> symbol
  std::map<std::string, GiNaC::ex> defaults;    // name -> exact default value
};

// Parses `text` found at `pos` (the position of its first character).
// Throws RobotFileError pointing at the offending character.
GiNaC::ex parse_expression(const std::string& text, SourcePos pos, const ExpressionContext& ctx);

// True for names the expression language or the emitted C++ reserve.
bool is_reserved_name(const std::string& name);

}  // namespace kedyn
