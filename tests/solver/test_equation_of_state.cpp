#include <gtest/gtest.h>

#include "wecopt/solver/equation_of_state.hpp"

using namespace wecopt;

TEST(TaitEquationOfState, RoundTrip) {
  const TaitEquationOfState eos(1000, 20, 7);
  for (double rho : {950.0, 990.0, 1000.0, 1003.0, 1050.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9);
  EXPECT_DOUBLE_EQ(eos.pressure(1000), 0.0);
  // Linearised: dp/drho at rho0 is c0^2.
  EXPECT_NEAR((eos.pressure(1000.001) - eos.pressure(999.999)) / 0.002, 400.0, 1e-3);
}
