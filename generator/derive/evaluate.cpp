#include "derive/evaluate.hpp"

#include "model/exact.hpp"

namespace kedyn {

GiNaC::exmap evaluate_definitions(const Derivation& d, const NumericInputs& in) {
  GiNaC::exmap values;
  for (const Input& input : d.layout.inputs()) {
    const auto& arr = input.array == InputArray::s    ? in.s
                      : input.array == InputArray::sd ? in.sd
                      : input.array == InputArray::sdd ? in.sdd
                                                       : in.params;
    values[input.symbol] = GiNaC::numeric(arr.at(input.index));
  }
  for (const Definition& def : d.program.definitions()) values[def.symbol] = def.value.subs(values).evalf();
  return values;
}

double evaluate(const ex& e, const GiNaC::exmap& values) { return to_double(e.subs(values).evalf()); }

}  // namespace kedyn
