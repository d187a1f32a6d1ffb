// The model's expressions at the parameters' default values.
#pragma once

#include <array>

#include "model/model.hpp"

namespace kedyn {

struct AtDefaults {
  explicit AtDefaults(const Model& m);
  GiNaC::exmap defaults;
  double operator()(const ex& e) const;
  std::array<double, 3> operator()(const Vec3& v) const { return {(*this)(v[0]), (*this)(v[1]), (*this)(v[2])}; }
};

}  // namespace kedyn
