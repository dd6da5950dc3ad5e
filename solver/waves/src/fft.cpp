#include "wecopt/waves/fft.hpp"

#include <cmath>
#include <numbers>

namespace wecopt::waves {

namespace {

using Complex = std::complex<double>;

bool is_power_of_two(std::size_t n) { return n && !(n & (n - 1)); }

// In place, length a power of two; sign -1 forward, +1 backward (unscaled).
void radix2(std::vector<Complex>& a, int sign) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = sign * 2 * std::numbers::pi / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t m = 0; m < len / 2; ++m) {
        // Twiddles computed directly, not by recurrence, to keep round-off at
        // machine precision for long records.
        const Complex w = std::polar(1.0, angle * m);
        const Complex u = a[start + m], v = a[start + m + len / 2] * w;
        a[start + m] = u + v;
        a[start + m + len / 2] = u - v;
      }
    }
  }
}

// Bluestein: with 2kn = k^2 + n^2 - (k-n)^2 and c_n = exp(sign i pi n^2 / N),
// X_k = c_k sum_n (x_n c_n) conj(c_{k-n}),
// a convolution done with power-of-two transforms.
void bluestein(std::vector<Complex>& a, int sign) {
  const std::size_t n = a.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  std::vector<Complex> chirp(n);
  for (std::size_t k = 0; k < n; ++k) {
    // k^2 mod 2N keeps the angle small, and so accurate, for large k.
    const std::size_t k2 = (k * k) % (2 * n);
    chirp[k] = std::polar(1.0, sign * std::numbers::pi * static_cast<double>(k2) / n);
  }
  std::vector<Complex> u(m), v(m);
  for (std::size_t k = 0; k < n; ++k) u[k] = a[k] * chirp[k];
  v[0] = std::conj(chirp[0]);
  for (std::size_t k = 1; k < n; ++k) v[k] = v[m - k] = std::conj(chirp[k]);
  radix2(u, -1);
  radix2(v, -1);
  for (std::size_t k = 0; k < m; ++k) u[k] *= v[k];
  radix2(u, +1);
  for (std::size_t k = 0; k < n; ++k) a[k] = u[k] * chirp[k] / static_cast<double>(m);
}

void transform(std::vector<Complex>& a, int sign) {
  if (a.size() <= 1) return;
  if (is_power_of_two(a.size())) radix2(a, sign);
  else bluestein(a, sign);
}

}  // namespace

std::vector<Complex> fft(std::vector<Complex> x) {
  transform(x, -1);
  return x;
}

std::vector<Complex> inverse_fft(std::vector<Complex> x) {
  transform(x, +1);
  for (auto& v : x) v /= static_cast<double>(x.size());
  return x;
}

std::vector<Complex> fft(const std::vector<double>& x) {
  return fft(std::vector<Complex>(x.begin(), x.end()));
}

}  // namespace wecopt::waves
