// The derivation's output: a list of named intermediates, one per stage
// result (omega_p1_z, kappa_leg1, F_x_a2_x, ...), each defined by a small
// GiNaC expression over inputs and earlier intermediates. Interning every
// result as a fresh symbol keeps expressions from swelling across stages.
//
// Actuator efforts Gamma_k enter linearly everywhere. intern() splits a
// result e = e0 + sum_k c_k Gamma_k and interns e0 and each c_k on their own,
// so that A and b of A Gamma + b = 0 fall out as plain intermediates.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model.hpp"

namespace kedyn {

enum class Stage { kinematics, constraints, forces, dynamic_coordinates, solve };
inline constexpr int n_stages = 5;
const char* stage_name(Stage s);

struct Definition {
  std::string name;     // C++ identifier in the emitted kernel
  GiNaC::symbol symbol; // stands for the value in later expressions
  ex value;             // over inputs and earlier definitions, Gamma-free
  Stage stage;
  bool coefficient = false;  // an unknown's coefficient in a split result (name_by_GAMMA)
};

// The operations a sum or a product costs over its operands: one fewer
// than its operands, numeric factors +-1 free; 0 for anything else. Every
// operation count of an expression (tree_ops here, recollect's dag_ops) is
// these plus its powers'.
size_t combine_ops(const ex& e);

// A status check placed in the program after the definitions it reads.
struct Guard {
  int status;              // Status code returned when the check fails
  ex lhs, rhs;             // fails unless lhs >= rhs (a NaN input fails too)
  std::string description;
  size_t after_definition; // number of definitions that precede the guard
};

class StageProgram {
 public:
  void set_stage(Stage s) { stage_ = s; }
  Stage stage() const { return stage_; }

  // The unknowns the equations are linear in: the actuator efforts Gamma
  // (idm, in actuator order) or the platform acceleration (fdm).
  void set_efforts(std::vector<GiNaC::symbol> gamma, std::vector<std::string> names);
  void add_effort(const GiNaC::symbol& g, const std::string& name);  // one more, last
  const std::vector<GiNaC::symbol>& efforts() const { return gamma_; }
  const std::vector<std::string>& effort_names() const { return gamma_names_; }

  // Names the value; returns an expression equivalent to e that refers to
  // interned symbols (constants and bare symbols pass through unchanged).
  ex intern(const std::string& name, const ex& e);
  Vec3 intern(const std::string& name, const Vec3& v);  // name_x, name_y, name_z

  void add_guard(int status, const ex& lhs, const ex& rhs, const std::string& description);

  const std::vector<Definition>& definitions() const { return defs_; }
  // The definition a symbol stands for, or nullptr (an input, a parameter).
  const Definition* definition(const GiNaC::symbol& s) const;
  const std::vector<Guard>& guards() const { return guards_; }

 private:
  ex intern_gamma_free(const std::string& name, const ex& e, bool coefficient = false);
  std::string unique(const std::string& name);

  Stage stage_ = Stage::kinematics;
  std::vector<Definition> defs_;
  std::vector<Guard> guards_;
  std::vector<GiNaC::symbol> gamma_;
  std::vector<std::string> gamma_names_;
  std::map<std::string, int> name_uses_;
  std::map<ex, size_t, GiNaC::ex_is_less> index_;  // lookup only, never iterated for output
  std::map<ex, size_t, GiNaC::ex_is_less> by_symbol_;  // likewise
};

}  // namespace kedyn
