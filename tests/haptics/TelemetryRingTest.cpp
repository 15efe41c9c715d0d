#include <gtest/gtest.h>

#include <thread>

#include "sg/haptics/TelemetryRing.h"

using sg::haptics::TelemetryRing;
using sg::haptics::TickRecord;

TEST(TelemetryRing, FifoAndDropsWhenFull) {
  TelemetryRing ring(4);
  TickRecord r;
  for (int i = 0; i < 6; ++i) {
    r.timeNs = i;
    EXPECT_EQ(ring.push(r), i < 4);
  }
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.dropped(), 2u);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.pop(r));
    EXPECT_EQ(r.timeNs, i);
  }
  EXPECT_FALSE(ring.pop(r));
  EXPECT_EQ(ring.size(), 0u);
}

TEST(TelemetryRing, OneProducerOneConsumerLoseNothingInOrder) {
  TelemetryRing ring(256);
  constexpr std::int64_t kCount = 300'000;
  std::thread producer([&] {
    TickRecord r;
    for (std::int64_t i = 0; i < kCount;) {
      r.timeNs = i;
      r.forceN = glm::dvec3(double(i));
      if (ring.push(r)) ++i;  // the test retries; the servo drops instead
    }
  });
  std::int64_t expected = 0;
  TickRecord r;
  while (expected < kCount) {
    if (!ring.pop(r)) continue;
    ASSERT_EQ(r.timeNs, expected);
    ASSERT_EQ(r.forceN.z, double(expected));
    ++expected;
  }
  producer.join();
}
