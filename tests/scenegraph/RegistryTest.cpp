#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>

#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"

namespace fs = std::filesystem;

namespace {

const fs::path kPlugins = HES_TEST_PLUGIN_DIR;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Registry, LoadsAPluginAndDispatchesByExtension) {
  sg::Registry registry({kPlugins / "goodplugin"});
  ASSERT_EQ(registry.plugins().size(), 1u);
  const auto& p = registry.plugins().front();
  EXPECT_EQ(p.name, "registrytest");
  EXPECT_EQ(p.path.parent_path(), kPlugins / "goodplugin");
  EXPECT_EQ(p.handles, (std::vector<std::string>{"hestest", "hesfail"}));

  hes_test::TempDir dir;
  auto group = sg::Group::create();
  group->name = "liver";
  const auto file = dir / "scene.HESTEST";  // extensions match without regard to case
  ASSERT_TRUE(registry.writeNode(*group, file).ok());
  const auto read = registry.readNode(file);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read.object()->name, "liver");
}

TEST(Registry, RefusesAnotherAbiVersionAndSaysWhich) {
  sg::Registry registry({kPlugins / "wrongabiplugin", kPlugins / "notaplugin"});
  EXPECT_TRUE(registry.plugins().empty());
  const auto& problems = registry.problems();
  ASSERT_EQ(problems.size(), 2u);
  const bool abi = std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
    return contains(p, "ABI version " + std::to_string(HES_PLUGIN_ABI_VERSION + 41)) &&
           contains(p, "uses version " + std::to_string(HES_PLUGIN_ABI_VERSION));
  });
  EXPECT_TRUE(abi) << problems[0] << "\n" << problems[1];
  const bool entry = std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
    return contains(p, "not a HES plugin");
  });
  EXPECT_TRUE(entry);
}

TEST(Registry, FirstFolderWinsForAPluginName) {
  hes_test::TempDir copy;
  fs::copy_file(kPlugins / "goodplugin" / "hesplugin_goodplugin.so",
                copy / "hesplugin_goodplugin.so");
  sg::Registry registry({kPlugins / "goodplugin", copy.path()});
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins().front().path.parent_path(), kPlugins / "goodplugin");
  EXPECT_TRUE(registry.problems().empty());
  ASSERT_EQ(registry.shadowed().size(), 1u);
  EXPECT_TRUE(contains(registry.shadowed().front(), copy.path().string()));
  EXPECT_TRUE(contains(registry.shadowed().front(), "comes first"));
}

TEST(Registry, NothingHandlesListsFoldersAndPlugins) {
  hes_test::TempDir dir;
  const auto file = dir / "model.unknownext";
  hes_test::writeText(file, "x");
  sg::Registry registry({kPlugins / "goodplugin", dir / "missing-folder"});
  const auto read = registry.readNode(file);
  EXPECT_EQ(read.status(), sg::ReadStatus::NotHandled);
  const std::string m = read.message();
  EXPECT_TRUE(contains(m, file.string())) << m;
  EXPECT_TRUE(contains(m, "'.unknownext'")) << m;
  EXPECT_TRUE(contains(m, (kPlugins / "goodplugin").string())) << m;
  EXPECT_TRUE(contains(m, "missing-folder (does not exist)")) << m;
  EXPECT_TRUE(contains(m, "registrytest")) << m;
}

TEST(Registry, MissingFileIsNotFound) {
  sg::Registry registry({kPlugins / "goodplugin"});
  const auto read = registry.readNode("/nonexistent/scene.hestest");
  EXPECT_EQ(read.status(), sg::ReadStatus::NotFound);
  EXPECT_TRUE(contains(read.message(), "/nonexistent/scene.hestest"));
}

TEST(Registry, ErrorsKeepFileLineAndColumnAndAreNeverNotHandled) {
  hes_test::TempDir dir;
  const auto file = dir / "broken.hesfail";
  hes_test::writeText(file, "anything");
  sg::Registry registry({kPlugins / "goodplugin"});
  const auto read = registry.readNode(file);
  EXPECT_EQ(read.status(), sg::ReadStatus::Error);
  EXPECT_EQ(read.message(), file.string() + ":3:7: bad token");
}

TEST(Registry, FailedWriteLeavesNoFileBehind) {
  hes_test::TempDir dir;
  sg::Registry registry({kPlugins / "goodplugin"});
  auto group = sg::Group::create();
  group->name = "fail";
  const auto file = dir / "out.hestest";
  const auto written = registry.writeNode(*group, file);
  EXPECT_EQ(written.status(), sg::WriteStatus::Error);
  EXPECT_EQ(written.error().file, file.string());  // the final name, not the temporary one
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Registry, FailedWriteKeepsAnExistingFile) {
  hes_test::TempDir dir;
  sg::Registry registry({kPlugins / "goodplugin"});
  const auto file = dir / "out.hestest";
  hes_test::writeText(file, "previous\n");
  auto group = sg::Group::create();
  group->name = "fail";
  EXPECT_FALSE(registry.writeNode(*group, file).ok());
  EXPECT_EQ(hes_test::readText(file), "previous\n");
}

TEST(Registry, SearchPathTakesOnlyAbsoluteFoldersFromTheEnvironment) {
  ::setenv("HES_PLUGIN_PATH", ("relative/folder:" + kPlugins.string() + "/goodplugin").c_str(), 1);
  const auto folders = sg::Registry::defaultSearchFolders();
  ::unsetenv("HES_PLUGIN_PATH");
  ASSERT_GE(folders.size(), 2u);
  EXPECT_EQ(folders.front(), kPlugins / "goodplugin");
  for (const auto& f : folders)
    EXPECT_TRUE(f.is_absolute()) << f;
  // Then the folder beside libsg, then the build tree's; never the current directory.
  const auto cwd = fs::current_path();
  for (const auto& f : folders)
    EXPECT_NE(f, cwd);
}

TEST(Registry, DefaultFoldersEndWithTheBuildTreePluginFolder) {
  const auto folders = sg::Registry::defaultSearchFolders();
  ASSERT_FALSE(folders.empty());
  EXPECT_EQ(folders.back().filename(), "plugins");
  EXPECT_EQ(folders.back().parent_path().filename(), "hes");
}

class InCodeReader : public sg::Inherit<sg::ReaderWriter, InCodeReader> {
 public:
  std::vector<sg::FormatInfo> formats() const override {
    return {{"hestest", "in code", true, false, false, false}};
  }
  sg::NodeResult readNode(const std::filesystem::path&, const sg::Options&) const override {
    auto group = sg::Group::create();
    group->name = "from code";
    return sg::NodeResult::loaded(group);
  }
};

TEST(Registry, CodeRegisteredReaderWriterComesFirst) {
  hes_test::TempDir dir;
  const auto file = dir / "a.hestest";
  hes_test::writeText(file, "from plugin\n");
  sg::Registry registry(std::vector<fs::path>{kPlugins / "goodplugin"});
  registry.addReaderWriter("incode", InCodeReader::create());
  ASSERT_EQ(registry.plugins().size(), 2u);
  EXPECT_EQ(registry.plugins().front().name, "incode");
  EXPECT_EQ(registry.readNode(file).object()->name, "from code");
  // It reads only: writing still goes to the plugin.
  EXPECT_NE(registry.findReaderWriter("hestest", true, false), nullptr);
}

}  // namespace
