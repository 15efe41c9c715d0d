#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "HapticTestShapes.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/HapticNode.h"

namespace {

std::string hesHaptics() {
  return (hes_test::binDir() / "hes-haptics").string();
}

std::map<std::string, std::string> keyValues(const std::string& text) {
  std::map<std::string, std::string> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) values[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return values;
}

}  // namespace

TEST(HesHaptics, BenchOnASphereScenePrintsTheKeys) {
  hes_test::TempDir dir;
  auto root = sg::Group::create();
  auto haptic = sg::HapticNode::create();
  haptic->addChild(hes_test::icosphere(60.0, 4));
  root->addChild(haptic);
  ASSERT_TRUE(sg::Registry::instance().writeNode(*root, dir / "ball.osgt").ok());
  const auto r = hes_test::run(
      hesHaptics(), {"bench", (dir / "ball.osgt").string(), "--seconds", "1", "--preset", "F4"});
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  const auto v = keyValues(r.out);
  for (const char* key :
       {"tick_p50_us", "tick_p99_us", "period_mean_us", "period_p99_us", "period_p999_us",
        "period_max_us", "bvh_speedup", "max_force_n", "realtime"})
    EXPECT_EQ(v.count(key), 1u) << key << " missing from\n" << r.out;
  EXPECT_EQ(v.at("youngs_modulus_kpa"), "13.00");
  EXPECT_EQ(v.at("bvh_agrees"), "yes");
  EXPECT_GT(std::stod(v.at("max_force_n")), 0.05);  // it did press into the ball
  EXPECT_LE(std::stod(v.at("max_force_n")), 3.0);   // and never past the clamp
  EXPECT_GT(std::stod(v.at("period_mean_us")), 500.0);
}

TEST(HesHaptics, MissingModelFailsWithAMessage) {
  const auto r =
      hes_test::run(hesHaptics(), {"bench", "/nonexistent/liver.osgt", "--seconds", "1"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("/nonexistent/liver.osgt"), std::string::npos) << r.err;
}

TEST(HesHaptics, ModelWithoutHapticNodeFailsWithAMessage) {
  hes_test::TempDir dir;
  auto root = sg::Group::create();
  root->addChild(hes_test::icosphere(60.0, 2));
  ASSERT_TRUE(sg::Registry::instance().writeNode(*root, dir / "plain.osgt").ok());
  const auto r =
      hes_test::run(hesHaptics(), {"bench", (dir / "plain.osgt").string(), "--seconds", "1"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("no HapticNode"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plain.osgt"), std::string::npos) << r.err;
}

TEST(HesHaptics, BadOptionsFail) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "garbage.osgt", "this is not a scene\n");
  auto r = hes_test::run(hesHaptics(), {"bench", (dir / "garbage.osgt").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("garbage.osgt"), std::string::npos) << r.err;
  r = hes_test::run(hesHaptics(), {"bench", (dir / "garbage.osgt").string(), "--preset", "F9"});
  EXPECT_NE(r.exitCode, 0);
  r = hes_test::run(hesHaptics(), {"bench", (dir / "garbage.osgt").string(), "--seconds", "-1"});
  EXPECT_NE(r.exitCode, 0);
  r = hes_test::run(hesHaptics(), {});
  EXPECT_NE(r.exitCode, 0);
}

TEST(HesHaptics, DevicesListsTheSimDevice) {
  const auto r = hes_test::run(hesHaptics(), {"devices"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("sim"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  sim  "), std::string::npos) << r.out;
}
