#pragma once
// Gaussian-process regression of an objective over the unit box
// (Rasmussen and Williams 2006, Gaussian Processes for Machine Learning,
// ch. 2 and 5): an anisotropic Matern-5/2 or squared-exponential kernel,
// outputs standardised, hyperparameters (length scales, signal and noise
// variance) by maximising the log marginal likelihood in log space with
// NLopt from several seeded starts.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::opt {

struct GpHyperparameters {
  std::vector<double> length_scales;  // unit-box units
  double signal_variance = 1;         // standardised units
  double noise_variance = 1e-6;       // standardised units, >= the nugget
};

class GaussianProcess {
 public:
  GaussianProcess(Kernel kernel, double nugget);

  // Standardises y, fits the hyperparameters, conditions on the data.
  // Needs at least two points. `seed` fixes the extra starts.
  void fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y, std::uint64_t seed);
  // Conditions on new data keeping hyperparameters and standardisation
  // (used for the fantasies of the batch heuristics).
  void condition(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

  struct Prediction {
    double mean = 0;
    double sd = 0;  // of the latent function, without the noise
  };
  Prediction predict(const std::vector<double>& x) const;

  double log_marginal_likelihood() const { return lml_; }
  const GpHyperparameters& hyperparameters() const { return theta_; }
  double output_scale() const { return y_scale_; }

 private:
  double kernel(const double* a, const double* b, const GpHyperparameters& t) const;
  // Log marginal likelihood of the standardised data under t; -inf if K is not positive definite.
  double log_likelihood(const GpHyperparameters& t) const;
  void factorise();

  Kernel kernel_;
  double nugget_;
  GpHyperparameters theta_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x_;  // n x d, a row per point
  Eigen::VectorXd z_;  // standardised outputs
  double y_mean_ = 0, y_scale_ = 1;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;
  double lml_ = 0;
};

// Expected improvement below `best` (minimisation) of a normal prediction,
// with exploration margin xi (Jones, Schonlau and Welch 1998, J. Global
// Optim. 13, eq. 15).
double expected_improvement(double mean, double sd, double best, double xi);

}  // namespace wecopt::opt
