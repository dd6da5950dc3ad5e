#pragma once
// Steepness limits beyond which a regular wave breaks: what a case must
// refuse before it is run.
#include <optional>
#include <string>

namespace wecopt::waves {

// Deep-water limit H / lambda <= 1/7 (Michell 1893).
inline constexpr double deep_water_breaking_steepness = 1.0 / 7.0;
// Miche (1944) limit H / lambda <= 0.142 tanh(kd); tends to 0.142 in deep
// water, so it is the stricter of the two everywhere.
double miche_breaking_steepness(double kd);

// Empty when a wave of this height, wavelength and depth is below both
// limits; otherwise the reason, naming the values and the largest allowed H.
std::optional<std::string> breaking_violation(double height, double wavelength, double depth);

}  // namespace wecopt::waves
