#pragma once
// Grid convergence index (Roache 1994, J. Fluids Eng. 116; the procedure of
// Celik et al. 2008, J. Fluids Eng. 130, 078001): from a figure computed at
// three resolutions, the observed order of accuracy, the Richardson
// extrapolation and the GCI of the finest result.

namespace wecopt::opt {

struct GridConvergence {
  double observed_order = 0;  // p
  double extrapolated = 0;    // Richardson estimate of the resolution-free value
  double gci_fine = 0;        // relative uncertainty of the finest value, e.g. 0.012 = 1.2 %
  double gci_medium = 0;      // the same for the medium value
  bool oscillatory = false;   // the differences change sign
  bool converged = false;     // the three values agree to round-off; p undefined, GCI 0
  bool asymptotic() const;    // gci_medium ~ r21^p gci_fine, within 10 %
  double r21 = 0;
};

// Values f at spacings h, finest first: h_fine < h_medium < h_coarse.
// Refinement ratios need not be equal. Throws std::invalid_argument for
// spacings out of order or a zero finest value.
GridConvergence grid_convergence(double f_fine, double f_medium, double f_coarse,
                                 double h_fine, double h_medium, double h_coarse,
                                 double safety_factor = 1.25);

}  // namespace wecopt::opt
