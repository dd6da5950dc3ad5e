#pragma once
// Discrete Fourier transform of any length: iterative radix-2 Cooley-Tukey
// for powers of two, Bluestein's chirp-z algorithm (1970) for the others.
// Forward: X_k = sum_n x_n exp(-2 pi i k n / N); inverse with 1/N.
#include <complex>
#include <vector>

namespace wecopt::waves {

std::vector<std::complex<double>> fft(std::vector<std::complex<double>> x);
std::vector<std::complex<double>> inverse_fft(std::vector<std::complex<double>> x);
std::vector<std::complex<double>> fft(const std::vector<double>& x);

}  // namespace wecopt::waves
