#include "wecopt/waves/fft.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

using namespace wecopt::waves;
using Complex = std::complex<double>;

namespace {

std::vector<Complex> naive_dft(const std::vector<Complex>& x) {
  const std::size_t n = x.size();
  std::vector<Complex> X(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      X[k] += x[j] * std::polar(1.0, -2 * std::numbers::pi * double((k * j) % n) / n);
  return X;
}

std::vector<Complex> random_signal(std::size_t n, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Complex> x(n);
  for (auto& v : x) v = {u(engine), u(engine)};
  return x;
}

double max_difference(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

}  // namespace

TEST(Fft, MatchesTheDefinitionForEveryLength) {
  // Powers of two (radix-2), primes and composites (Bluestein). Round-off
  // grows like log(n) eps |x| sqrt(n); tolerance 1e-11 for n <= 1031.
  for (std::size_t n : {1, 2, 3, 4, 5, 7, 8, 12, 16, 17, 30, 64, 97, 100, 128, 255, 1000, 1024, 1031}) {
    const auto x = random_signal(n, static_cast<unsigned>(n));
    EXPECT_LT(max_difference(fft(x), naive_dft(x)), 1e-11) << "n = " << n;
  }
}

TEST(Fft, InverseRestoresTheSignalAndParsevalHolds) {
  for (std::size_t n : {6000, 8192}) {
    const auto x = random_signal(n, 11);
    const auto X = fft(x);
    EXPECT_LT(max_difference(inverse_fft(X), x), 1e-12) << n;
    double time_energy = 0, frequency_energy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      time_energy += std::norm(x[i]);
      frequency_energy += std::norm(X[i]) / n;
    }
    EXPECT_NEAR(frequency_energy / time_energy, 1.0, 1e-12);
  }
}

TEST(Fft, PureToneLandsInItsBin) {
  // cos(2 pi 5 n / 60): X_5 = X_55 = N/2, all else 0.
  std::vector<double> x(60);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::cos(2 * std::numbers::pi * 5 * i / 60.0);
  const auto X = fft(x);
  EXPECT_NEAR(X[5].real(), 30.0, 1e-12);
  EXPECT_NEAR(X[55].real(), 30.0, 1e-12);
  EXPECT_NEAR(std::abs(X[4]) + std::abs(X[6]), 0.0, 1e-12);
}
