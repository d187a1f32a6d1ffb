// Links a run-time-parameter kernel and a baked one side by side and checks
// they agree at a static configuration of the five-bar.
#include <cmath>
#include <cstdio>

#include "five_bar_baked_idm.hpp"
#include "five_bar_idm.hpp"

int main() {
  // a consistent static state: elbow-out pose with E = (0, 0.25) (from the oracle's inverse kinematics)
  const double c1 = -0.0906179096, s1 = 0.9958857187, c2 = 0.0906179096, s2 = 0.9958857187;
  double s[12] = {c1, s1, 0, 0, 0, 0, c2, s2, 0, 0, 0, 0};
  for (int i = 0; i < 2; ++i) {
    const double base = i == 0 ? -0.10 : 0.10;
    const double* xp = s + 6 * i;
    const double ex = 0 - (base + 0.15 * xp[0]), ey = 0.25 - 0.15 * xp[1];
    const double n = std::sqrt(ex * ex + ey * ey);
    s[6 * i + 3] = ex / n;
    s[6 * i + 4] = ey / n;
  }
  const double zero[12] = {};
  double g[2], gb[2];
  const int a = kedyn_five_bar_idm(s, zero, zero, nullptr, g);
  const int b = kedyn_five_bar_baked_idm(s, zero, zero, nullptr, gb);
  std::printf("status %d %d gamma %.12g %.12g baked %.12g %.12g\n", a, b, g[0], g[1], gb[0], gb[1]);
  return a == 0 && b == 0 && std::fabs(g[0] - gb[0]) < 1e-9 && std::fabs(g[1] - gb[1]) < 1e-9 ? 0 : 1;
}
