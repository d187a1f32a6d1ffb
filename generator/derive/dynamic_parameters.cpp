#include "derive/dynamic_parameters.hpp"

#include "model/at_defaults.hpp"

namespace kedyn {

std::string dynamic_ident(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

bool turns_about_axis(const Model& m, const Element& e) {
  return e.joint.kind == JointKind::revolute || (m.planar() && e.joint.kind != JointKind::fixed);
}

namespace {

class Builder {
 public:
  Builder(const Model& original, DynamicParameters& out) : at_(original), out_(out) {}

  // A new parameter, its value in the file's parameters; its symbol stands for it in the derivation.
  ex add(const std::string& name, const ex& value) {
    out_.list.push_back({name, value, at_(value), GiNaC::symbol("pi_" + std::to_string(out_.list.size()))});
    return out_.list.back().symbol;
  }

  // A part of element e, replaced in place by its parameters about O.
  void part(const Model& m, const Element& e, Part& p) {
    const std::string base = e.name + (p.at_output ? ".out" : "");
    const ex mass = p.mass;
    const ex c = p.com;
    if (e.joint.kind == JointKind::fixed) {
      p = reset(p, add(base + ".m", mass));
      return;
    }
    // r = centre of mass - O in the element frame (x, y, z).
    const ex r[3] = {p.at_output ? -c : c, p.ecc1, p.ecc2};
    Mat3 Ic = p.tensor;
    if (!p.full_inertia) {
      Ic = Mat3{Vec3{p.axial, 0, 0}, Vec3{0, p.perp, 0}, Vec3{0, 0, p.perp}};
    }
    const ex r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    auto J = [&](int i, int j) { return Ic[i][j] + mass * ((i == j ? r2 : ex(0)) - r[i] * r[j]); };
    Part q = reset(p, add(base + ".m", mass));
    if (turns_about_axis(m, e)) {
      static const char* axis[] = {"x", "y", "z"};
      Vec3 h;
      for (int k = 0; k < 3; ++k) h[k] = add(base + ".m" + axis[k], mass * r[k]);
      q.full_inertia = true;
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j)
          q.tensor[i][j] = q.tensor[j][i] = add(base + ".J" + axis[i] + axis[j], J(i, j));
      p = q;
      out_.first_moment[&p] = h;
      return;
    }
    const ex hx = add(base + ".mx", mass * r[0]);
    q.perp = add(base + ".J", J(1, 1));
    if (e.cardan) q.axial = add(base + ".Ja", p.axial);  // a spinning shaft's axial inertia
    p = q;
    out_.first_moment[&p] = Vec3{hx, 0, 0};
  }

  // Friction on one rate: parameters where the file gives it or the joint is actuated.
  Friction friction(const std::string& base, const Friction& f, bool always) {
    Friction out;
    if (always || at_(f.viscous) != 0) out.viscous = add(base + ".fv", f.viscous);
    if (always || at_(f.coulomb) != 0) out.coulomb = add(base + ".fc", f.coulomb);
    return out;
  }

 private:
  static Part reset(const Part& p, const ex& mass) {
    Part q;
    q.at_output = p.at_output;
    q.mass = mass;
    q.pos = p.pos;
    return q;
  }
  AtDefaults at_;
  DynamicParameters& out_;
};

}  // namespace

std::shared_ptr<const DynamicParameters> dynamic_parameters(const Model& original) {
  auto out = std::make_shared<DynamicParameters>();
  out->model = original;
  Model& m = out->model;
  Builder b(original, *out);
  for (auto& leg : m.legs) {
    for (auto& e : leg.elements) {
      for (auto& p : e.parts) b.part(m, e, p);
      const bool joint_actuated = e.actuator && e.actuator->mobility == Mobility::joint;
      if (e.joint.kind != JointKind::fixed) {
        Friction f = e.joint.friction;
        if (joint_actuated) f = {f.viscous + e.actuator->friction.viscous, f.coulomb + e.actuator->friction.coulomb};
        e.joint.friction = b.friction(e.name, f, joint_actuated);
      }
      if (e.actuator) {
        Actuator& a = *e.actuator;
        if (joint_actuated) {
          a.friction = {};
        } else {
          const Friction f = b.friction(e.name + ".d", a.friction, true);
          a.friction = f;
        }
        a.rotor_inertia = b.add(e.name + ".rotor", a.rotor_inertia);
      }
      e.slide = b.friction(e.name + ".slide", e.slide, false);
    }
    leg.tip.friction = b.friction(leg.name + ".tip", leg.tip.friction, false);
  }
  Platform& pf = m.platform;
  if (pf.kind == PlatformKind::nacelle) {
    Nacelle& nc = pf.nacelle;
    nc.left.mass = b.add("nacelle.left.m", nc.left.mass);
    nc.right.mass = b.add("nacelle.right.m", nc.right.mass);
    for (size_t i = 0; i < nc.links.size(); ++i) {
      const std::string base = "nacelle.link" + std::to_string(i + 1);
      nc.links[i].mass = b.add(base + ".m", nc.links[i].mass);
      nc.links[i].inertia = b.add(base + ".Jzz", nc.links[i].inertia);
    }
    nc.tool_inertia = b.add("nacelle.tool.Jzz", nc.tool_inertia);
    pf.joint = b.friction("nacelle.joint", pf.joint, false);
  } else {
    pf.mass = b.add("platform.m", pf.mass);
    if (m.has_tool()) {
      pf.tool.inertia = b.add("tool.Jzz", pf.tool.inertia);
      pf.tool.bearing = b.friction("tool", pf.tool.bearing, false);
    }
    if (pf.kind == PlatformKind::point) pf.joint = b.friction("platform.joint", pf.joint, false);
    if (pf.kind == PlatformKind::spatial) {
      static const char* axis[] = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j)
          pf.inertia[i][j] = pf.inertia[j][i] =
              b.add(std::string("platform.J") + axis[i] + axis[j], pf.inertia[i][j]);
    }
  }
  return out;
}

}  // namespace kedyn
