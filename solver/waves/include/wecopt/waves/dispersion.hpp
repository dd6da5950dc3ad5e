#pragma once
// Linear dispersion relation w^2 = g k tanh(k d) and the speeds that follow.
// Depth may be +infinity for deep water.
#include "wecopt/waves/physical_constants.hpp"

namespace wecopt::waves {

// Solves w^2 = g k tanh(k d) for k (rad/m) to machine precision.
double wave_number(double omega, double depth, double g = standard_gravity);
// w^2 = g k tanh(k d) read the other way: the angular frequency of a wave number.
double angular_frequency(double wave_number, double depth, double g = standard_gravity);
// The deep-water limit k = w^2 / g.
double deep_water_wave_number(double omega, double g = standard_gravity);

double phase_celerity(double wave_number, double depth, double g = standard_gravity);
// c_g = c/2 (1 + 2kd / sinh 2kd), which is dw/dk of the dispersion relation.
double group_velocity(double wave_number, double depth, double g = standard_gravity);

// One linear regular wave: height and either its period or its wavelength,
// the other found from the dispersion relation.
struct RegularWave {
  double height = 0;      // H, m
  double depth = 0;       // d, m (still water)
  double omega = 0;       // rad/s
  double wave_number = 0; // k, rad/m
  double g = standard_gravity;

  static RegularWave from_period(double height, double period, double depth,
                                 double g = standard_gravity);
  static RegularWave from_wavelength(double height, double wavelength, double depth,
                                     double g = standard_gravity);

  double period() const;
  double frequency() const;  // Hz
  double wavelength() const;
  double amplitude() const { return height / 2; }
  double kd() const { return wave_number * depth; }
};

}  // namespace wecopt::waves
