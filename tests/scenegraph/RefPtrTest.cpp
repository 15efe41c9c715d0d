#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "sg/nodes/Group.h"

namespace {

class Tracked : public sg::Inherit<sg::Node, Tracked> {
 public:
  explicit Tracked(int* deaths) : deaths_(deaths) {}
  ~Tracked() override { ++*deaths_; }

 private:
  int* deaths_;
};

TEST(RefPtr, DeletesWhenTheLastReferenceGoes) {
  int deaths = 0;
  {
    auto a = Tracked::create(&deaths);
    EXPECT_EQ(a->referenceCount(), 1u);
    {
      sg::ref_ptr<Tracked> b = a;
      EXPECT_EQ(a->referenceCount(), 2u);
    }
    EXPECT_EQ(a->referenceCount(), 1u);
    EXPECT_EQ(deaths, 0);
  }
  EXPECT_EQ(deaths, 1);
}

TEST(RefPtr, MoveDoesNotTouchTheCount) {
  int deaths = 0;
  auto a = Tracked::create(&deaths);
  sg::ref_ptr<Tracked> b = std::move(a);
  EXPECT_FALSE(a);
  EXPECT_EQ(b->referenceCount(), 1u);
}

TEST(RefPtr, ConvertsToBaseAndCastsBack) {
  int deaths = 0;
  sg::ref_ptr<sg::Node> node = Tracked::create(&deaths);
  EXPECT_TRUE(node.cast<Tracked>());
  EXPECT_FALSE(node.cast<sg::Group>());
}

TEST(RefPtr, GroupOwnsItsChildren) {
  int deaths = 0;
  {
    auto group = sg::Group::create();
    group->addChild(Tracked::create(&deaths));
    group->addChild(Tracked::create(&deaths));
    EXPECT_EQ(group->numChildren(), 2u);
    EXPECT_TRUE(group->removeChild(group->children[0].get()));
    EXPECT_EQ(deaths, 1);
  }
  EXPECT_EQ(deaths, 2);
}

TEST(RefPtr, CountIsAtomicAcrossThreads) {
  int deaths = 0;
  auto shared = Tracked::create(&deaths);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&shared] {
      for (int i = 0; i < 100000; ++i)
        sg::ref_ptr<Tracked> copy = shared;
    });
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(shared->referenceCount(), 1u);
  EXPECT_EQ(deaths, 0);
}

}  // namespace
