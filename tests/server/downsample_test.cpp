#include <gtest/gtest.h>

#include <cmath>

#include "wecopt/server/downsample.hpp"

namespace wecopt::server {

TEST(Downsample, ShortSeriesAreReturnedWhole) {
  auto p = downsample_min_max({0, 1, 2}, {5, 6, 7}, 10);
  EXPECT_EQ(p.values, (std::vector<double>{5, 6, 7}));
  EXPECT_EQ(p.time, (std::vector<double>{0, 1, 2}));
}

TEST(Downsample, KeepsThePeaksAndStaysWithinTheLimit) {
  std::vector<double> t, v;
  for (int i = 0; i < 10000; ++i) {
    t.push_back(i * 0.01);
    v.push_back(std::sin(i * 0.01));
  }
  v[4321] = 50.0;  // a spike one sample wide
  auto p = downsample_min_max(t, v, 200);
  EXPECT_LE(p.values.size(), 200u);
  EXPECT_GE(p.values.size(), 150u);
  EXPECT_DOUBLE_EQ(*std::max_element(p.values.begin(), p.values.end()), 50.0);
  EXPECT_TRUE(std::is_sorted(p.time.begin(), p.time.end()));
  // The envelope of a sine is kept to within one bucket's change (tolerance:
  // 50 samples of slope <= 0.01 per sample).
  EXPECT_NEAR(*std::min_element(p.values.begin(), p.values.end()), -1.0, 0.5e-2);
}

}  // namespace wecopt::server
