#include "model/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

#include "model/error.hpp"
#include "model/exact.hpp"

namespace kedyn {
namespace {

using namespace GiNaC;

// A decimal literal (with '.' or an exponent) is replaced by a placeholder
// symbol before GiNaC parses the text, then by its exact double value.
struct Literals {
  std::string text;                 // rewritten text
  std::vector<numeric> values;      // value of placeholder i
  std::string bad_literal;          // a literal that overflows a double
};

bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

Literals replace_decimal_literals(const std::string& in) {
  Literals out;
  size_t i = 0;
  while (i < in.size()) {
    const char c = in[i];
    const bool starts_number =
        (std::isdigit(static_cast<unsigned char>(c)) ||
         (c == '.' && i + 1 < in.size() && std::isdigit(static_cast<unsigned char>(in[i + 1])))) &&
        (i == 0 || !is_ident_char(in[i - 1]));
    if (!starts_number) {
      out.text += c;
      ++i;
      continue;
    }
    const char* begin = in.c_str() + i;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    size_t len = static_cast<size_t>(end - begin);
    const std::string literal = in.substr(i, len);
    if (!std::isfinite(v)) {
      out.bad_literal = literal;
      return out;
    }
    // Every literal becomes a placeholder: GiNaC evaluates while it parses,
    // and 9^(9^9) must be refused before anything computes it.
    out.text += "kedyn_literal_" + std::to_string(out.values.size()) + "_";
    const bool integer = literal.find_first_of(".eE") == std::string::npos && literal.size() < 16;
    out.values.push_back(integer ? numeric(std::stoll(literal)) : exact_from_double(v));
    i += len;
  }
  return out;
}

// Functions of parameters that may reach the kernel: only sqrt (a power).
void check_functions(const ex& e, const std::string& file, SourcePos pos, const std::string& text) {
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (is_a<function>(*it) && !it->info(info_flags::numeric)) {
      bool has_symbol = false;
      for (const_preorder_iterator j = it->preorder_begin(); j != it->preorder_end(); ++j)
        if (is_a<symbol>(*j)) has_symbol = true;
      if (has_symbol)
        throw RobotFileError(file, pos,
                             "in '" + text + "': function " + ex_to<function>(*it).get_name() +
                                 " of a parameter cannot reach the kernel (only sqrt can); "
                                 "use a literal or --bake");
    }
  }
}

// Powers that can reach a kernel: integer exponents up to 64 in magnitude,
// and +-1/2 (sqrt). Checked bottom-up before any base is evaluated.
void check_powers(const ex& e, const exmap& literals, const std::string& file, SourcePos pos, const std::string& text) {
  for (size_t i = 0; i < e.nops(); ++i) check_powers(e.op(i), literals, file, pos, text);
  if (!is_a<power>(e)) return;
  const ex expo = e.op(1).subs(literals);
  bool ok = is_a<numeric>(expo);
  if (ok) {
    const numeric n = ex_to<numeric>(expo);
    ok = (n.is_integer() && abs(n) <= 64) || n == numeric(1, 2) || n == numeric(-1, 2);
  }
  if (!ok)
    throw RobotFileError(file, pos, "in '" + text + "': only integer powers up to 64 and sqrt are supported");
}

}  // namespace

bool is_reserved_name(const std::string& name) {
  static const std::set<std::string> reserved = {
      // GiNaC constants and common functions of its parser
      "I", "Pi", "Euler", "Catalan", "sqrt", "pow", "sin", "cos", "tan", "asin", "acos", "atan",
      "atan2", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "exp", "log", "abs", "step",
      "csgn", "zeta", "tgamma", "lgamma", "beta", "psi", "factorial", "binomial", "Order", "Li",
      "Li2", "Li3", "H", "G", "S", "eta", "conjugate", "real_part", "imag_part", "sqrtfree",
      "lst", "D", "Ei", "EllipticK", "EllipticE", "zetaderiv", "Digits",
      // C++ keywords
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
      "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
      "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
      "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
      "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
      "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
      "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
      "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
      "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return reserved.count(name) > 0 || name.rfind("kedyn_", 0) == 0;
}

ex parse_expression(const std::string& text, SourcePos pos, const ExpressionContext& ctx) {
  auto at = [&](size_t col) { return SourcePos{pos.line, pos.col + static_cast<int>(col)}; };
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw RobotFileError(ctx.file, pos, "expected a number or an expression");
  // Identifiers must be declared parameters (or the constant Pi, or a function call).
  for (size_t i = 0; i < text.size();) {
    if (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_') {
      if (i > 0 && (std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.')) {
        ++i;  // exponent marker of a literal such as 1e-4
        continue;
      }
      size_t j = i;
      while (j < text.size() && is_ident_char(text[j])) ++j;
      const std::string id = text.substr(i, j - i);
      size_t k = j;
      while (k < text.size() && text[k] == ' ') ++k;
      const bool is_call = k < text.size() && text[k] == '(';
      if (!is_call && id != "Pi" && !ctx.parameters.count(id))
        throw RobotFileError(ctx.file, at(i), "unknown parameter '" + id + "' (declare it under parameters:)");
      i = j;
    } else {
      ++i;
    }
  }
  Literals lit = replace_decimal_literals(text);
  if (!lit.bad_literal.empty())
    throw RobotFileError(ctx.file, pos, "in '" + text + "': " + lit.bad_literal + " is out of the range of a double");
  symtab table(ctx.parameters.begin(), ctx.parameters.end());
  std::vector<symbol> placeholders;
  for (size_t i = 0; i < lit.values.size(); ++i) {
    placeholders.emplace_back("kedyn_literal_" + std::to_string(i) + "_");
    table[placeholders.back().get_name()] = placeholders.back();
  }
  ex e;
  try {
    parser reader(table, true);
    e = reader(lit.text);
  } catch (const parse_error& err) {
    // GiNaC's message: "GiNaC: parse error at line L, column C: <why>\n[<where in GiNaC>]"
    std::string why = err.what();
    why = why.substr(0, why.find('\n'));
    if (const auto colon = why.find(": ", why.find("column")); colon != std::string::npos) why = why.substr(colon + 2);
    throw RobotFileError(ctx.file, pos, "cannot parse expression '" + text + "': " + why);
  } catch (const std::exception& err) {
    throw RobotFileError(ctx.file, pos, "cannot parse expression '" + text + "': " + err.what());
  }
  exmap literal_values;
  for (size_t i = 0; i < placeholders.size(); ++i) literal_values[placeholders[i]] = lit.values[i];
  try {
    check_powers(e, literal_values, ctx.file, pos, text);
    e = e.subs(literal_values);
    check_functions(e, ctx.file, pos, text);
    // Its value at the parameters' defaults must be a finite real number.
    exmap defaults;
    for (const auto& [name, value] : ctx.defaults) defaults[ctx.parameters.at(name)] = value;
    const ex v = e.subs(defaults).evalf();
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
      throw RobotFileError(ctx.file, pos, "expression '" + text + "' is not a real number at the parameters' defaults");
    if (!std::isfinite(ex_to<numeric>(v).to_double()))
      throw RobotFileError(ctx.file, pos, "expression '" + text + "' overflows a double at the parameters' defaults");
  } catch (const RobotFileError&) {
    throw;
  } catch (const std::exception& err) {  // GiNaC's pole_error (division by zero) and the like
    throw RobotFileError(ctx.file, pos, "cannot evaluate expression '" + text + "': " + err.what());
  }
  return e;
}

}  // namespace kedyn
