#pragma once
// Two-gauge separation of incident and reflected waves, Goda & Suzuki
// (1976), "Estimation of incident and reflected waves in random wave
// experiments", Proc. 15th ICCE, 828-845.
//
// Gauge 1 at x1, gauge 2 at x1 + spacing, incident waves travel towards +x.
// Per frequency, the gauges' complex amplitudes Z1, Z2 are
//   Z1 = aI + aR,  Z2 = aI exp(-ik dl) + aR exp(ik dl)  (x1 taken as origin)
// and solve to aI = (Z1 e^{ik dl} - Z2) / (2i sin k dl),
//             aR = (Z2 - Z1 e^{-ik dl}) / (2i sin k dl).
// It fails where sin(k dl) = 0; Goda & Suzuki keep 0.05 < dl/L < 0.45.
#include <complex>

#include "wecopt/waves/amplitude_spectrum.hpp"
#include "wecopt/waves/irregular_sea.hpp"
#include "wecopt/waves/physical_constants.hpp"
#include "wecopt/waves/uniform_record.hpp"

namespace wecopt::waves {

struct IncidentReflected {
  std::complex<double> incident;   // at gauge 1
  std::complex<double> reflected;  // at gauge 1
};

IncidentReflected separate_incident_reflected(std::complex<double> gauge1,
                                              std::complex<double> gauge2, double wave_number,
                                              double spacing);

struct ReflectionAnalysis {
  double incident_height = 0;   // regular: 2 |aI|; irregular: Hm0 of the incident part
  double reflected_height = 0;  // the same for the reflected part
  double reflection_coefficient = 0;  // Kr = reflected / incident
  FrequencyBand band;           // frequencies the estimate used
  int frequencies_used = 0;
};

// Regular waves: at one frequency (the dominant one when `frequency` is 0),
// from the windowed transform there.
ReflectionAnalysis goda_suzuki_reflection_regular(const UniformRecord& gauge1,
                                                  const UniformRecord& gauge2, double spacing,
                                                  double depth, double frequency = 0,
                                                  double g = standard_gravity);

// Irregular waves: bin by bin over `band`, keeping the bins with
// 0.05 < spacing/L < 0.45; Kr = sqrt(E_R / E_I) summed over them.
ReflectionAnalysis goda_suzuki_reflection(const UniformRecord& gauge1, const UniformRecord& gauge2,
                                          double spacing, double depth, FrequencyBand band,
                                          double g = standard_gravity);

}  // namespace wecopt::waves
