// The absorber's sliding window: first in, first out across the wrap and
// the growth, and no new storage once the window's span is reached.
#include <gtest/gtest.h>

#include "wecopt/waves/ring_buffer.hpp"

using wecopt::waves::RingBuffer;

TEST(RingBuffer, KeepsOrderAcrossWrapAndGrowth) {
  RingBuffer<int> q;
  int next_in = 0, next_out = 0;
  for (int round = 0; round < 50; ++round) {  // window of 100, then 37, then 150
    const int span = round < 20 ? 100 : round < 35 ? 37 : 150;
    while (static_cast<int>(q.size()) < span) q.push_back(next_in++);
    while (static_cast<int>(q.size()) > span / 2) {
      ASSERT_EQ(q.front(), next_out++);
      q.pop_front();
    }
    for (std::size_t k = 0; k < q.size(); ++k) ASSERT_EQ(q[k], next_out + static_cast<int>(k));
  }
}

TEST(RingBuffer, StopsAllocatingOnceItHoldsItsLongestWindow) {
  RingBuffer<double> q;
  for (int k = 0; k < 300; ++k) q.push_back(k);  // one period of samples
  const std::size_t cap = q.capacity();
  for (int k = 300; k < 100000; ++k) {  // slide: one in, one out
    q.push_back(k);
    q.pop_front();
  }
  EXPECT_EQ(q.capacity(), cap);
  EXPECT_EQ(q.size(), 300u);
  EXPECT_EQ(q.front(), 100000 - 300);
}
