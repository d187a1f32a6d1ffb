// No kernel function of any bundled robot touches the heap: every global
// operator new/delete is replaced by a counting version (alloc_counter.hpp),
// and every function of every kernel, through the C ABI, is called on states
// along a motion near home (built by the kernel's own from_pose beforehand,
// from the pose the robot file's home: gives; from_joints from the next
// sample's state) and must count zero.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "alloc_counter.hpp"
#include "kernel_table.hpp"
#include "model/read_robot.hpp"
#include "platform_motion.hpp"
#include "test_support.hpp"

namespace {

struct Sample {
  std::vector<double> pose, twist, accel, s, sd, sdd;
  platform_motion::Joints q;  // the joint coordinates of (s, sd, sdd)
};

// Poses on a small circle about home, with rates; states from from_pose.
std::vector<Sample> samples(const KernelAbi& k) {
  const kedyn::Model m = kedyn::read_robot_text(robot_text(k.name), k.name + ".yaml");
  const auto readings = platform_motion::joint_readings(m);
  std::vector<Sample> out;
  for (int i = 0; i < 16; ++i) {
    Sample smp;
    const double phase = 0.4 * i;
    for (int c = 0; c < 3; ++c)
      smp.pose.push_back(m.home.p[c] + ((m.planar() && c == m.plane_axis) ? 0.0 : 0.005 * std::sin(phase + c)));
    if (m.platform.kind == kedyn::PlatformKind::spatial)
      for (const auto& row : m.home.R) smp.pose.insert(smp.pose.end(), row.begin(), row.end());
    if (m.turns_about_axis())  // the nacelle's x, or a tool's t
      smp.pose.insert(smp.pose.end(), m.turning_home().begin(), m.turning_home().end());
    REQUIRE(static_cast<int>(smp.pose.size()) == k.n_pose);
    smp.twist.assign(static_cast<size_t>(k.n_twist), 0.0);
    smp.accel.assign(static_cast<size_t>(k.n_twist), 0.0);
    for (int c = 0; c < 3; ++c) {
      if (m.planar() && c == m.plane_axis) continue;
      smp.twist[static_cast<size_t>(c)] = 0.1 * std::cos(phase + c);
      smp.accel[static_cast<size_t>(c)] = -0.1 * std::sin(phase + c);
    }
    smp.s.resize(static_cast<size_t>(k.n_state));
    smp.sd.resize(static_cast<size_t>(k.n_rate));
    smp.sdd.resize(static_cast<size_t>(k.n_rate));
    REQUIRE(k.from_pose(smp.pose.data(), smp.twist.data(), smp.accel.data(), k.params.data(), smp.s.data(),
                        smp.sd.data(), smp.sdd.data()) == 0);
    smp.q = platform_motion::joints_of(readings, {0, smp.s, smp.sd, smp.sdd});
    out.push_back(smp);
  }
  return out;
}

}  // namespace

TEST_CASE("the allocation counter sees allocations (control)", "[alloc]") {
  g_news = g_deletes = 0;
  g_armed = true;
  void* volatile a = ::operator new(64);
  ::operator delete(a);
  g_armed = false;
  CHECK(g_news == 1);
  CHECK(g_deletes == 1);
}

TEST_CASE("no kernel function allocates", "[alloc]") {
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const std::vector<Sample> smp = samples(k);
    std::vector<double> out(static_cast<size_t>(k.n_state + 2 * k.n_rate + k.n_actuators * k.n_dof + k.n_residuals));
    std::vector<double> gamma(static_cast<size_t>(k.n_actuators)), xdd(static_cast<size_t>(k.n_xdd), 0.0);
    std::vector<double> wrench(static_cast<size_t>(k.n_wrench), 0.5);
    std::vector<double> Y(static_cast<size_t>(k.n_actuators * k.n_dynamic)), pi(static_cast<size_t>(k.n_dynamic));
    int not_ok = 0;
    double sum = 0.0;
    g_news = g_deletes = 0;
    g_armed = true;
    for (int call = 0; call < 500; ++call) {
      const Sample& x = smp[static_cast<size_t>(call) % smp.size()];
      double* o = out.data();
      not_ok += k.idm(x.s.data(), x.sd.data(), x.sdd.data(), k.params.data(), gamma.data()) != 0;
      not_ok += k.fdm(x.s.data(), x.sd.data(), gamma.data(), k.params.data(), xdd.data()) != 0;
      not_ok += k.accelerations(x.s.data(), x.sd.data(), xdd.data(), k.params.data(), o) != 0;
      not_ok += k.idm_wrench(x.s.data(), x.sd.data(), x.sdd.data(), k.params.data(), wrench.data(), gamma.data()) != 0;
      not_ok += k.fdm_wrench(x.s.data(), x.sd.data(), gamma.data(), k.params.data(), wrench.data(), xdd.data()) != 0;
      not_ok += k.jacobian(x.s.data(), k.params.data(), o) != 0;
      k.check_state(x.s.data(), x.sd.data(), k.params.data(), o);
      not_ok += k.from_pose(x.pose.data(), x.twist.data(), x.accel.data(), k.params.data(), o, o + k.n_state,
                            o + k.n_state + k.n_rate) != 0;
      const Sample& next = smp[static_cast<size_t>(call + 1) % smp.size()];
      std::copy(next.s.begin(), next.s.end(), o);  // the guess: a state some mm away
      not_ok += k.from_joints(x.q.q.data(), x.q.qd.data(), x.q.qdd.data(), k.params.data(), o, o + k.n_state,
                              o + k.n_state + k.n_rate) != 0;
      not_ok += k.dynamic_parameters(k.params.data(), pi.data()) != 0;
      not_ok += k.regressor(x.s.data(), x.sd.data(), x.sdd.data(), k.params.data(), Y.data()) != 0;
      not_ok += k.regressor_base(x.s.data(), x.sd.data(), x.sdd.data(), k.params.data(), Y.data()) != 0;
      sum += gamma[0] + xdd[0] + o[0] + Y[0] + pi[0];
    }
    g_armed = false;
    const long news = g_news, deletes = g_deletes;
    std::printf("[no_alloc] %s: 500 rounds of 12 functions, %ld news, %ld deletes\n", k.name.c_str(), news, deletes);
    CHECK(not_ok == 0);
    CHECK(news == 0);
    CHECK(deletes == 0);
    CHECK(std::isfinite(sum));
  }
}
