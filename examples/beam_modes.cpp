// Example: free-free beam modes of thesis Tables 3.1 and 3.2 for the data set of its reference
// [29] (L = 20 m, lambda = 600 kg/m, EJ = 2e8 N m^2, supports at 3 m and 17 m).
//   build/examples/beam_modes
#include <cmath>
#include <cstdio>

#include "model/free_free_beam.h"

int main() {
  const double length = 20.0, density = 600.0, stiffness = 2e8;
  std::printf("%-6s %10s %12s %10s %12s %12s %14s\n", "mode", "gamma_L", "omega[rad/s]", "f[Hz]",
              "Phi(3 m)", "Phi(17 m)", "m_M/(lambda L)");
  for (int i = 1; i <= 6; ++i) {
    const double root = railsim::calcFreeFreeRoot(i);
    const double omega = railsim::calcFreeFreeAngularFrequency(root, length, density, stiffness);
    std::printf("%-6d %10.4f %12.3f %10.3f %12.4f %12.4f %14.9f\n", i, root, omega,
                omega / (2 * M_PI), railsim::calcFreeFreeModeShape(root, 3.0 / length),
                railsim::calcFreeFreeModeShape(root, 17.0 / length),
                railsim::calcFreeFreeModalMass(root, length, density) / (density * length));
  }
  return 0;
}
