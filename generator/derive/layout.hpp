// State, rate and parameter layout of the kernel (docs/kernel-api.md) and the
// GiNaC symbols that stand for its inputs.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model.hpp"

namespace kedyn {

struct LayoutEntry {
  std::string name;  // "p1.x", "platform.R", ...
  int offset = 0;
  int size = 0;
};

// s, sd, sdd and param feed the idm; gamma (actuator efforts) feeds the fdm,
// xdd (platform acceleration) feeds accelerations(), wrench (the
// environment's wrench on the platform) idm_wrench and fdm_wrench.
// from_joints: the joint coordinates q, qd, qdd and, between its internal
// steps, each leg's joint point and its rates (joint_points), the Newton step
// (delta) and the platform rates X_dot, X_ddot (n_dof each).
enum class InputArray { s, sd, sdd, param, gamma, xdd, wrench, pose, twist, accel,
                        q, qd, qdd, joint_points, delta, xdot, xddot };

struct Input {
  GiNaC::symbol symbol;
  InputArray array;
  int index;          // offset in the array, or parameter index
  std::string local;  // C++ name of the local that holds it (x_p1_x, ...)
};

struct ActuatorInfo {
  std::string name;      // p1.tau, s1.force
  std::string element;
  std::string mobility;  // joint, d
  std::string ident;     // p1_tau: a C++ identifier
};

class Layout {
 public:
  explicit Layout(const Model& m);

  const std::vector<LayoutEntry>& state() const { return state_; }
  const std::vector<LayoutEntry>& rates() const { return rates_; }
  const std::vector<ActuatorInfo>& actuators() const { return actuators_; }
  int n_state() const { return n_state_; }
  int n_rate() const { return n_rate_; }
  // Platform acceleration xdd: a (3), then alpha (3) for a spatial platform,
  // x_ddot (3) for a nacelle or t_ddot (3) for a tool; for a point platform
  // the acceleration of E.
  // World frame.
  int n_xdd() const { return static_cast<int>(xdd_.size()); }
  const std::vector<Input>& inputs() const { return inputs_; }

  // Symbols of s[offset + k], sd[...], sdd[...] for a layout entry; created once.
  GiNaC::symbol s(int index) const { return s_[index]; }
  GiNaC::symbol sd(int index) const { return sd_[index]; }
  GiNaC::symbol sdd(int index) const { return sdd_[index]; }
  GiNaC::symbol gamma(int index) const { return gamma_[index]; }
  GiNaC::symbol xdd(int index) const { return xdd_[index]; }
  const std::string& xdd_name(int index) const { return xdd_names_[index]; }  // a_x, ..., alpha_z
  // External wrench on the platform: force (3), then for a translating or
  // spatial platform the moment about p (3), for a nacelle or a tool the
  // moment about its axis (1). World frame.
  int n_wrench() const { return static_cast<int>(wrench_.size()); }
  GiNaC::symbol wrench(int index) const { return wrench_[index]; }
  const std::string& wrench_name(int index) const { return wrench_names_[index]; }  // f_ext_x, ..., m_ext_z
  // from_pose's inputs: the platform's pose (its entries of s; a point
  // platform's E), twist (its entries of sd; E_dot) and accel (like xdd).
  int n_pose() const { return static_cast<int>(pose_.size()); }
  int n_twist() const { return static_cast<int>(twist_.size()); }
  GiNaC::symbol pose(int index) const { return pose_[index]; }
  GiNaC::symbol twist(int index) const { return twist_[index]; }
  GiNaC::symbol accel(int index) const { return accel_[index]; }
  // from_joints' arrays (docs/kernel-api.md, "Front ends").
  GiNaC::symbol q(int k) const { return q_[k]; }
  GiNaC::symbol qd(int k) const { return qd_[k]; }
  GiNaC::symbol qdd(int k) const { return qdd_[k]; }
  // Leg l's joint point P (the start of its last element), P_dot, P_ddot: entries 9 l + 3 order + c.
  GiNaC::symbol joint_point(int leg, int order, int c) const { return joint_points_[9 * leg + 3 * order + c]; }
  int n_joint_points() const { return static_cast<int>(joint_points_.size()); }
  GiNaC::symbol delta(int c) const { return delta_[c]; }
  GiNaC::symbol xdot(int c) const { return xdot_[c]; }
  GiNaC::symbol xddot(int c) const { return xddot_[c]; }
  int state_offset(const std::string& name) const;
  int rate_offset(const std::string& name) const;

 private:
  void add(std::vector<LayoutEntry>& table, int& n, const std::string& name, int size);
  void add_pose_inputs(const Model& m);
  void add_joint_inputs(const Model& m);
  std::vector<LayoutEntry> state_, rates_;
  std::vector<ActuatorInfo> actuators_;
  int n_state_ = 0, n_rate_ = 0;
  std::vector<GiNaC::symbol> s_, sd_, sdd_, gamma_, xdd_, wrench_, pose_, twist_, accel_;
  std::vector<GiNaC::symbol> q_, qd_, qdd_, joint_points_, delta_, xdot_, xddot_;
  std::vector<std::string> xdd_names_, wrench_names_;
  std::vector<Input> inputs_;
};

}  // namespace kedyn
