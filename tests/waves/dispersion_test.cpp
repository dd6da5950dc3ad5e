#include "wecopt/waves/dispersion.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace wecopt::waves;

constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;

TEST(Dispersion, SolvesTheRelationToMachinePrecision) {
  for (double omega : {0.3, 1.0, 4.19, 12.0, 40.0}) {
    for (double depth : {0.02, 0.5, 1.1, 10.0, 500.0}) {
      const double k = wave_number(omega, depth);
      // Residual of w^2 = g k tanh(kd) relative to w^2; tolerance 1e-14.
      EXPECT_NEAR(g * k * std::tanh(k * depth) / (omega * omega), 1.0, 1e-14)
          << "omega " << omega << " depth " << depth;
    }
  }
}

TEST(Dispersion, DeepAndShallowWaterLimits) {
  const double omega = 2 * pi;  // T = 1 s
  // kd = 4000: tanh(kd) = 1 in double precision, so k = w^2/g exactly.
  EXPECT_DOUBLE_EQ(wave_number(omega, 1000.0), omega * omega / g);
  EXPECT_DOUBLE_EQ(wave_number(omega, std::numeric_limits<double>::infinity()), omega * omega / g);
  // Shallow water, T = 20 s, d = 0.05 m (kd = 0.022):
  // c = sqrt(g d)(1 - (kd)^2/6 + 0.053 (kd)^4 ...), tolerance 1e-7.
  const double shallow_omega = 2 * pi / 20;
  const double k = wave_number(shallow_omega, 0.05);
  const double kd = k * 0.05;
  EXPECT_NEAR(shallow_omega / k / std::sqrt(g * 0.05), 1 - kd * kd / 6, 1e-7);
}

TEST(Dispersion, ReproducesTable31TheoreticalFrequencies) {
  // Table 3.1 (../shared/reference/thesis-tables.md), d = lambda: f_theory
  // rounded to 3 decimals, so tolerance 0.0005 Hz.
  EXPECT_NEAR(RegularWave::from_wavelength(0.025, 0.25, 0.25).frequency(), 2.499, 5e-4);
  EXPECT_NEAR(RegularWave::from_wavelength(0.05, 0.50, 0.50).frequency(), 1.767, 5e-4);
  EXPECT_NEAR(RegularWave::from_wavelength(0.07, 0.70, 0.70).frequency(), 1.493, 5e-4);
  EXPECT_NEAR(RegularWave::from_wavelength(0.10, 1.00, 1.00).frequency(), 1.250, 5e-4);
}

TEST(Dispersion, PeriodAndWavelengthFormsAgree) {
  const auto by_period = RegularWave::from_period(0.16, 1.5, 1.1);
  const auto by_length = RegularWave::from_wavelength(0.16, by_period.wavelength(), 1.1);
  EXPECT_NEAR(by_length.period(), 1.5, 1e-12);
  EXPECT_NEAR(angular_frequency(by_period.wave_number, 1.1), by_period.omega, 1e-12);
}

TEST(Dispersion, GroupVelocityIsTheSlopeOfTheDispersionRelation) {
  for (double depth : {0.1, 1.1, 5.0}) {
    for (double k : {0.5, 2.0, 8.0}) {
      const double dk = 1e-5 * k;
      const double slope = (angular_frequency(k + dk, depth) - angular_frequency(k - dk, depth)) / (2 * dk);
      // Central difference error ~ dk^2 w''' ~ 1e-10 relative; tolerance 1e-8.
      EXPECT_NEAR(group_velocity(k, depth) / slope, 1.0, 1e-8);
    }
  }
  // Deep water c_g = c / 2, shallow c_g -> c.
  EXPECT_NEAR(group_velocity(10.0, 100.0) / phase_celerity(10.0, 100.0), 0.5, 1e-12);
  EXPECT_NEAR(group_velocity(0.01, 0.1) / phase_celerity(0.01, 0.1), 1.0, 1e-5);
}

TEST(Dispersion, RejectsNonPhysicalInputWithTheField) {
  try {
    wave_number(1.0, -2.0);
    FAIL() << "negative depth accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos);
  }
  EXPECT_THROW(RegularWave::from_period(0.1, 0.0, 1.0), std::invalid_argument);
}
