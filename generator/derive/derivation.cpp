#include "derive/derivation.hpp"

namespace kedyn {

std::vector<int> retained_rows(const Model& m) {
  std::vector<int> rows;
  for (int r = 0; r < 3; ++r)
    if (!m.planar() || r != m.plane_axis) rows.push_back(r);
  if (m.platform.kind == PlatformKind::spatial)
    for (int r = 0; r < 3; ++r)
      if (!m.planar() || r == m.plane_axis) rows.push_back(3 + r);
  if (m.turns_about_axis()) rows.push_back(axis_row);
  return rows;
}

std::string twist_name(const Model& m, int r) {
  static const char* axis[] = {"x", "y", "z"};
  if (r == axis_row) return m.has_tool() ? "psi_dot" : "theta_dot";
  const char* what = r >= 3 ? "omega_" : m.platform.kind == PlatformKind::point ? "E_dot_" : "v_";
  return what + std::string(axis[r % 3]);
}

void add_leg_records(Derivation& d) {
  int first = 0;
  for (const auto& leg : d.model.legs) {
    LegState ls;
    ls.first = first;
    ls.last = first + static_cast<int>(leg.elements.size()) - 1;
    first = ls.last + 1;
    d.legs.push_back(ls);
  }
}

std::unique_ptr<Derivation> derive(const Model& m, Direction direction, DeriveOptions options) {
  auto d = std::make_unique<Derivation>(m, direction, options,
                                        options.regressor ? dynamic_parameters(m) : nullptr);
  d->rows = retained_rows(m);
  if (direction == Direction::forward) {
    // The platform acceleration is the unknown: every result is split into
    // its xdd-free part and its xdd coefficients, like Gamma in the idm.
    std::vector<GiNaC::symbol> xdd;
    std::vector<std::string> names;
    for (int r : d->rows) {
      if (r == axis_row) {
        // The nacelle's unknown is theta_ddot, a tool's psi_ddot; x_ddot or
        // t_ddot follows from it (solve.cpp).
        const char* name = m.has_tool() ? "psi_ddot" : "theta_ddot";
        xdd.emplace_back(name);
        names.push_back(name);
        continue;
      }
      xdd.push_back(d->layout.xdd(r));
      names.push_back(d->layout.xdd_name(r));
    }
    d->program.set_efforts(xdd, names);
  }
  if (direction == Direction::dynamic_parameters) {
    for (const auto& prm : d->pi->list) d->solution.push_back(prm.expression);
    return d;
  }
  if (direction == Direction::from_pose || direction == Direction::fj_finish) {
    derive_from_pose(*d);
    return d;
  }
  if (direction >= Direction::fj_joint_points) {
    derive_from_joints_step(*d);
    return d;
  }
  derive_kinematics(*d);
  derive_constraints(*d);
  if (direction == Direction::accelerations) {
    derive_element_accelerations(*d);
    return d;
  }
  if (direction == Direction::jacobian) {
    derive_jacobian(*d);
    return d;
  }
  if (direction == Direction::forward) {
    derive_element_accelerations(*d);
    derive_acceleration_kinematics(*d);
  }
  derive_forces(*d);
  derive_dynamic_coordinates(*d);
  derive_solve(*d);
  if (direction == Direction::inverse && !options.regressor) derive_state_residuals(*d);
  return d;
}

}  // namespace kedyn
