// The robot's dynamic parameters pi (docs/identification.md): Gamma is linear
// in them, Gamma = Y(s, sd, sdd) pi, with the geometry held at its parameter
// values. Per rigid part of an element, about the point O where the part
// attaches (the element's input point A, or B = A + d x for an output part),
// in the element frame (x, y = z x x, z):
//   m, first moments (mx, my, mz) = m (centre of mass - O), inertia about O
//   (Jxx, Jxy, Jxz, Jyy, Jyz, Jzz);
// an element that does not turn about a joint axis (universal or spherical
// joint: its roll is not tracked) is axisymmetric, with m, mx and the
// perpendicular inertia about O, J; a fixed element has m only. Per joint:
// viscous and Coulomb coefficients (an actuated joint's include its
// actuator's) and an actuator's rotor inertia, where the file gives them or
// the joint is actuated. The platform: its mass; a spatial platform also its
// inertia about p (platform frame; its centre of mass is p); a nacelle its
// parts' masses, each link's mass and inertia about z, the tool's inertia and
// the links' joint friction.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace kedyn {

struct DynamicParameter {
  std::string name;    // "p1.Jzz", "p1.out.m", "p1.fv", "platform.m", ...
  ex expression;       // in the file's parameters (the kernel's dynamic_parameters())
  double value = 0;    // at the robot file's defaults
  GiNaC::symbol symbol;
};

struct DynamicParameters {
  std::vector<DynamicParameter> list;
  // The robot with every dynamic quantity replaced by its pi symbol: parts
  // at their attachment point (com 0, no eccentricity, inertia about O), so
  // that the derivation is linear in pi. Geometry is the original's.
  Model model;
  // A part's first moments (element frame) in `model`, by the part's address there.
  std::map<const Part*, Vec3> first_moment;
  Vec3 part_first_moment(const Part& p) const {
    const auto it = first_moment.find(&p);
    return it == first_moment.end() ? Vec3{0, 0, 0} : it->second;
  }
};

// Deterministic: the same robot gives the same names, order and symbols'
// creation order. Shared, since the derivations that use it refer to its model.
std::shared_ptr<const DynamicParameters> dynamic_parameters(const Model& m);

// A C++ identifier for a parameter's name: "p1.out.Jzz" -> "p1_out_Jzz".
std::string dynamic_ident(const std::string& name);

// Whether an element turns about its joint axis z (a revolute, or any moving
// element of a planar robot): its frame (x, z x x, z) is known, so its parts
// carry all ten inertial parameters.
bool turns_about_axis(const Model& m, const Element& e);

}  // namespace kedyn
