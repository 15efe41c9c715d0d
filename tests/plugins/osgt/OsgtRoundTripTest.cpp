#include <gtest/gtest.h>

#include "OsgtReader.h"
#include "OsgtReaderWriter.h"
#include "OsgtTestScene.h"
#include "OsgtWriter.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/HapticNode.h"

namespace {

TEST(OsgtRoundTrip, EverySupportedNodeAndStateComesBackEqual) {
  auto scene = hes_test::makeOsgtTestScene();
  hes_test::TempDir dir;
  const auto file = dir / "scene.osgt";
  sg::WriteResult written = hes::osgt::writeOsgt(*scene, file, {});
  ASSERT_TRUE(written.ok()) << written.message();
  sg::Options options;
  options.set("osgt.loadImages", "false");
  sg::NodeResult back = hes::osgt::readOsgt(hes_test::readText(file), file.string(), options);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_TRUE(back.warnings.empty()) << back.warnings[0].format();
  hes_test::expectSameScene(*scene, *back.object());
}

TEST(OsgtRoundTrip, RewritingWhatWasReadGivesTheSameText) {
  auto scene = hes_test::makeOsgtTestScene();
  auto first = hes::osgt::formatOsgt(*scene, {});
  ASSERT_TRUE(std::holds_alternative<std::string>(first));
  sg::Options options;
  options.set("osgt.loadImages", "false");
  sg::NodeResult back = hes::osgt::readOsgt(std::get<std::string>(first), "x.osgt", options);
  ASSERT_TRUE(back.ok()) << back.message();
  auto second = hes::osgt::formatOsgt(*back.object(), {});
  ASSERT_TRUE(std::holds_alternative<std::string>(second));
  EXPECT_EQ(std::get<std::string>(first), std::get<std::string>(second));
}

TEST(OsgtRoundTrip, ThroughTheRegistryAndThePlugin) {
  sg::Registry registry;  // the build tree's plugin folder
  const sg::PluginRecord* plugin = registry.findPlugin(HES_PLUGIN_READER_WRITER, "osgt");
  ASSERT_NE(plugin, nullptr) << registry.describeSearch();
  EXPECT_EQ(plugin->description, "OpenSceneGraph ASCII scene (native format)");
  auto scene = hes_test::makeOsgtTestScene();
  hes_test::TempDir dir;
  ASSERT_TRUE(registry.writeNode(*scene, dir / "s.osgt").ok());
  sg::Options options;
  options.set("osgt.loadImages", "false");
  sg::NodeResult back = registry.readNode(dir / "s.osgt", options);
  ASSERT_TRUE(back.ok()) << back.message();
  hes_test::expectSameScene(*scene, *back.object());
}

TEST(OsgtRoundTrip, ReaderWriterSaysWhatItHandles) {
  hes::osgt::OsgtReaderWriter rw;
  const auto formats = rw.formats();
  ASSERT_EQ(formats.size(), 1u);
  EXPECT_EQ(formats[0].extension, "osgt");
  EXPECT_TRUE(formats[0].readsNodes);
  EXPECT_TRUE(formats[0].writesNodes);
  EXPECT_FALSE(formats[0].readsImages);
  EXPECT_EQ(rw.readNode("/no/such/file.osgt", {}).status(), sg::ReadStatus::NotFound);
}

}  // namespace
