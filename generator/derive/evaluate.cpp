#include "derive/evaluate.hpp"

#include "model/exact.hpp"

namespace kedyn {

GiNaC::exmap evaluate_definitions(const Derivation& d, const NumericInputs& in) {
  GiNaC::exmap values;
  for (const Input& input : d.layout.inputs()) {
    const auto& arr = in.array(input.array);
    if (static_cast<size_t>(input.index) < arr.size()) values[input.symbol] = GiNaC::numeric(arr[input.index]);
  }
  for (const Definition& def : d.program.definitions()) values[def.symbol] = def.value.subs(values).evalf();
  return values;
}

double evaluate(const ex& e, const GiNaC::exmap& values) { return to_double(e.subs(values).evalf()); }

}  // namespace kedyn
