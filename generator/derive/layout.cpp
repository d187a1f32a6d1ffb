#include "derive/layout.hpp"

#include "derive/derivation.hpp"

#include <stdexcept>

namespace kedyn {

void Layout::add(std::vector<LayoutEntry>& table, int& n, const std::string& name, int size) {
  table.push_back({name, n, size});
  n += size;
}

Layout::Layout(const Model& m) {
  for (const auto& ref : elements_in_order(m)) {
    const Element& e = *ref.element;
    if (e.joint.kind != JointKind::fixed) {
      add(state_, n_state_, e.name + ".x", 3);
      add(rates_, n_rate_, e.name + ".x_dot", 3);
    }
    if (e.type == ElementType::telescopic) {
      add(state_, n_state_, e.name + ".d", 1);
      add(rates_, n_rate_, e.name + ".d_dot", 1);
    }
    if (e.actuator) {
      const bool force = e.actuator->mobility == Mobility::d;
      actuators_.push_back({e.name + (force ? ".force" : ".tau"), e.name, force ? "d" : "joint",
                            e.name + (force ? "_force" : "_tau")});
    }
  }
  if (m.platform.kind != PlatformKind::point) {
    add(state_, n_state_, "platform.p", 3);
    add(rates_, n_rate_, "platform.v", 3);
  }
  if (m.platform.kind == PlatformKind::spatial) {
    add(state_, n_state_, "platform.R", 9);
    add(rates_, n_rate_, "platform.omega", 3);
  }
  if (m.platform.kind == PlatformKind::nacelle) {
    add(state_, n_state_, "platform.x", 3);
    add(rates_, n_rate_, "platform.x_dot", 3);
  }
  if (m.has_tool()) {
    add(state_, n_state_, "platform.t", 3);
    add(rates_, n_rate_, "platform.t_dot", 3);
  }
  // Local names of the inputs: x_p1_x, xd_p1_x, xdd_p1_x, d_s1, R_01, ...
  auto locals = [](const LayoutEntry& e, const char* prefix_s, int k) {
    static const char* axes[] = {"x", "y", "z"};
    const std::string owner = e.name.substr(0, e.name.find('.'));
    const std::string what = e.name.substr(e.name.find('.') + 1);
    if (owner == "platform") {
      std::string base = what == "R" ? "R" : what == "x" ? "x_nacelle" : what == "t" ? "t_tool" : what;
      if (what == "R") return std::string(prefix_s) + "R_" + std::to_string(k / 3) + std::to_string(k % 3);
      return std::string(prefix_s) + base + "_" + axes[k];
    }
    if (e.size == 3) return std::string(prefix_s) + "x_" + owner + "_" + axes[k];
    return std::string(prefix_s) + "d_" + owner;
  };
  for (const auto& e : state_)
    for (int k = 0; k < e.size; ++k) {
      s_.emplace_back("s[" + std::to_string(e.offset + k) + "]");
      inputs_.push_back({s_.back(), InputArray::s, e.offset + k, locals(e, "", k)});
    }
  // rates use the state's names with a derivative prefix (platform: v, omega, a, alpha)
  for (const auto& e : rates_)
    for (int k = 0; k < e.size; ++k) {
      const std::string owner = e.name.substr(0, e.name.find('.'));
      static const char* axes[] = {"x", "y", "z"};
      std::string rate_local, acc_local;
      if (e.name == "platform.x_dot") {
        rate_local = std::string("xd_nacelle_") + axes[k];
        acc_local = std::string("xdd_nacelle_") + axes[k];
      } else if (e.name == "platform.t_dot") {
        rate_local = std::string("td_tool_") + axes[k];
        acc_local = std::string("tdd_tool_") + axes[k];
      } else if (owner == "platform") {
        const bool lin = e.name == "platform.v";
        rate_local = std::string(lin ? "v_" : "omega_") + axes[k];
        acc_local = std::string(lin ? "a_" : "alpha_") + axes[k];
      } else if (e.size == 3) {
        rate_local = "xd_" + owner + "_" + axes[k];
        acc_local = "xdd_" + owner + "_" + axes[k];
      } else {
        rate_local = "dd_" + owner;
        acc_local = "ddd_" + owner;
      }
      sd_.emplace_back("sd[" + std::to_string(e.offset + k) + "]");
      inputs_.push_back({sd_.back(), InputArray::sd, e.offset + k, rate_local});
      sdd_.emplace_back("sdd[" + std::to_string(e.offset + k) + "]");
      inputs_.push_back({sdd_.back(), InputArray::sdd, e.offset + k, acc_local});
    }
  for (size_t i = 0; i < m.parameters.size(); ++i)
    inputs_.push_back({m.parameters[i].symbol, InputArray::param, static_cast<int>(i), m.parameters[i].name});
  for (size_t k = 0; k < actuators_.size(); ++k) {
    gamma_.emplace_back("gamma[" + std::to_string(k) + "]");
    inputs_.push_back({gamma_.back(), InputArray::gamma, static_cast<int>(k), "Gamma_" + actuators_[k].ident});
  }
  static const char* axes[] = {"x", "y", "z"};
  // xdd: a (E's for a point platform), then alpha (spatial), x_ddot (nacelle) or t_ddot (tool)
  const PlatformKind kind = m.platform.kind;
  const int n_xdd = kind == PlatformKind::spatial || m.turns_about_axis() ? 6 : 3;
  for (int k = 0; k < n_xdd; ++k) {
    const char* what = k < 3 ? (kind == PlatformKind::point ? "a_E_" : "a_")
                             : kind == PlatformKind::nacelle ? "x_ddot_" : m.has_tool() ? "t_ddot_" : "alpha_";
    xdd_names_.push_back(what + std::string(axes[k % 3]));
    xdd_.emplace_back("xdd[" + std::to_string(k) + "]");
    inputs_.push_back({xdd_.back(), InputArray::xdd, k, xdd_names_.back()});
  }
  // wrench: force (at E or p), then the moment about p (3) or about the nacelle's or the tool's axis (1)
  const int n_wrench = kind == PlatformKind::point ? 3 : m.turns_about_axis() ? 4 : 6;
  for (int k = 0; k < n_wrench; ++k) {
    wrench_names_.push_back(k == 3 && m.turns_about_axis() ? std::string("m_ext_axis")
                                                                   : std::string(k < 3 ? "f_ext_" : "m_ext_") + axes[k % 3]);
    wrench_.emplace_back("wrench[" + std::to_string(k) + "]");
    inputs_.push_back({wrench_.back(), InputArray::wrench, k, wrench_names_.back()});
  }
  add_pose_inputs(m);
  add_joint_inputs(m);
}

void Layout::add_joint_inputs(const Model& m) {
  static const char* axes[] = {"x", "y", "z"};
  auto add_array = [&](std::vector<GiNaC::symbol>& to, InputArray array, const char* c_name, const std::string& local) {
    to.emplace_back(std::string(c_name) + "[" + std::to_string(to.size()) + "]");
    inputs_.push_back({to.back(), array, static_cast<int>(to.size()) - 1, local});
  };
  for (const auto& a : actuators_) add_array(q_, InputArray::q, "q", "q_" + a.element);
  for (const auto& a : actuators_) add_array(qd_, InputArray::qd, "qd", "qd_" + a.element);
  for (const auto& a : actuators_) add_array(qdd_, InputArray::qdd, "qdd", "qdd_" + a.element);
  static const char* orders[] = {"P_", "Pd_", "Pdd_"};
  for (const auto& leg : m.legs)
    for (const char* o : orders)
      for (const char* c : axes) add_array(joint_points_, InputArray::joint_points, "joint_points", o + leg.name + "_" + c);
  for (int r : retained_rows(m)) {
    const std::string dof = twist_name(m, r);
    add_array(delta_, InputArray::delta, "delta", "delta_" + dof);
    add_array(xdot_, InputArray::xdot, "xdot", "X_dot_" + dof);
    add_array(xddot_, InputArray::xddot, "xddot", "X_ddot_" + dof);
  }
}

// from_pose's arrays: the platform's own entries of s and sd (a point
// platform: E, E_dot), and accel laid out like the twist.
void Layout::add_pose_inputs(const Model& m) {
  static const char* axes[] = {"x", "y", "z"};
  std::vector<std::string> pose_names, twist_names, accel_names;
  auto vec = [&](std::vector<std::string>& to, const std::string& prefix) {
    for (const char* a : axes) to.push_back(prefix + a);
  };
  switch (m.platform.kind) {
    case PlatformKind::point:
      vec(pose_names, "E_"), vec(twist_names, "E_dot_"), vec(accel_names, "E_ddot_");
      break;
    case PlatformKind::translating:
      vec(pose_names, "p_"), vec(twist_names, "v_"), vec(accel_names, "a_");
      if (m.has_tool()) vec(pose_names, "t_tool_"), vec(twist_names, "td_tool_"), vec(accel_names, "tdd_tool_");
      break;
    case PlatformKind::spatial:
      vec(pose_names, "p_"), vec(twist_names, "v_"), vec(accel_names, "a_");
      for (int k = 0; k < 9; ++k) pose_names.push_back("R_" + std::to_string(k / 3) + std::to_string(k % 3));
      vec(twist_names, "omega_"), vec(accel_names, "alpha_");
      break;
    case PlatformKind::nacelle:
      vec(pose_names, "p_"), vec(twist_names, "v_"), vec(accel_names, "a_");
      vec(pose_names, "x_nacelle_"), vec(twist_names, "xd_nacelle_"), vec(accel_names, "xdd_nacelle_");
      break;
  }
  for (size_t k = 0; k < pose_names.size(); ++k) {
    pose_.emplace_back("pose[" + std::to_string(k) + "]");
    inputs_.push_back({pose_.back(), InputArray::pose, static_cast<int>(k), pose_names[k]});
  }
  for (size_t k = 0; k < twist_names.size(); ++k) {
    twist_.emplace_back("twist[" + std::to_string(k) + "]");
    inputs_.push_back({twist_.back(), InputArray::twist, static_cast<int>(k), twist_names[k]});
    accel_.emplace_back("accel[" + std::to_string(k) + "]");
    inputs_.push_back({accel_.back(), InputArray::accel, static_cast<int>(k), accel_names[k]});
  }
}

int Layout::state_offset(const std::string& name) const {
  for (const auto& e : state_)
    if (e.name == name) return e.offset;
  throw std::logic_error("no state entry " + name);
}

int Layout::rate_offset(const std::string& name) const {
  for (const auto& e : rates_)
    if (e.name == name) return e.offset;
  throw std::logic_error("no rate entry " + name);
}

}  // namespace kedyn
