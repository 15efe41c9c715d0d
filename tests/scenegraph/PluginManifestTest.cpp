#include <gtest/gtest.h>

#include <filesystem>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/PluginManifest.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"

namespace fs = std::filesystem;

namespace {

const fs::path kPlugins = HES_TEST_PLUGIN_DIR;
const fs::path kGood = kPlugins / "goodplugin" / "hesplugin_goodplugin.so";
const fs::path kWrongAbi = kPlugins / "wrongabiplugin" / "hesplugin_wrongabiplugin.so";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A plugin folder of its own holding a copy of `library` and, if given, a manifest text.
fs::path stage(const hes_test::TempDir& dir, const fs::path& library, const std::string& manifest,
               const std::string& stem = "hesplugin_staged") {
  const fs::path so = dir / (stem + ".so");
  fs::copy_file(library, so);
  if (!manifest.empty()) hes_test::writeText(sg::manifestPathFor(so), manifest);
  return so;
}

TEST(PluginManifest, FormatsAndParsesBack) {
  sg::PluginManifest m{HES_PLUGIN_ABI_VERSION,
                       HES_PLUGIN_STAGE,
                       "levelset",
                       {"levelset", "ls"},
                       "threshold level set"};
  const auto back = sg::parseManifest(sg::formatManifest(m));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->abiVersion, m.abiVersion);
  EXPECT_EQ(back->kind, m.kind);
  EXPECT_EQ(back->name, m.name);
  EXPECT_EQ(back->handles, m.handles);
  EXPECT_EQ(back->description, m.description);
  EXPECT_FALSE(sg::parseManifest("abi x\nkind 1\nname a\n"));
  EXPECT_FALSE(sg::parseManifest("kind 1\nname a\n"));
  EXPECT_FALSE(sg::parseManifest(""));
}

TEST(PluginManifest, BuildWritesOneForThePlugin) {
  const auto manifest = sg::parseManifest(hes_test::readText(sg::manifestPathFor(kGood)));
  ASSERT_TRUE(manifest);
  EXPECT_EQ(manifest->name, "registrytest");
  EXPECT_EQ(manifest->handles, (std::vector<std::string>{"hestest", "hesfail"}));
}

TEST(PluginManifest, DefersLoadingUntilAFileNeedsThePlugin) {
  sg::Registry registry({kPlugins / "goodplugin"});
  ASSERT_EQ(registry.knownPlugins().size(), 1u);
  EXPECT_FALSE(registry.knownPlugins().front().loaded);

  hes_test::TempDir dir;
  hes_test::writeText(dir / "x.other", "?");
  EXPECT_EQ(registry.readNode(dir / "x.other").status(), sg::ReadStatus::NotHandled);
  EXPECT_FALSE(registry.knownPlugins().front().loaded);

  hes_test::writeText(dir / "x.hestest", "lobe\n");
  const auto read = registry.readNode(dir / "x.hestest");
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read.object()->name, "lobe");
  EXPECT_TRUE(registry.knownPlugins().front().loaded);
}

TEST(PluginManifest, StaleManifestIsIgnored) {
  hes_test::TempDir dir;
  const fs::path so =
      stage(dir, kGood, hes_test::readText(sg::manifestPathFor(kGood)), "hesplugin_good");
  fs::last_write_time(sg::manifestPathFor(so), fs::last_write_time(so) - std::chrono::hours(1));
  sg::Registry registry({dir.path()});
  ASSERT_EQ(registry.knownPlugins().size(), 1u);
  EXPECT_TRUE(registry.knownPlugins().front().loaded);  // opened at once, not trusted
}

TEST(PluginManifest, AbiIsCheckedWhenTheLibraryIsOpened) {
  // The manifest claims the current ABI; the library itself says otherwise.
  hes_test::TempDir dir;
  sg::PluginManifest lie{
      HES_PLUGIN_ABI_VERSION, HES_PLUGIN_READER_WRITER, "wrongabi", {"wrongabi"}, ""};
  stage(dir, kWrongAbi, sg::formatManifest(lie));
  sg::Registry registry({dir.path()});
  hes_test::writeText(dir / "x.wrongabi", "?");
  EXPECT_EQ(registry.readNode(dir / "x.wrongabi").status(), sg::ReadStatus::NotHandled);
  ASSERT_EQ(registry.problems().size(), 1u);
  EXPECT_TRUE(contains(registry.problems().front(),
                       "ABI version " + std::to_string(HES_PLUGIN_ABI_VERSION + 41)))
      << registry.problems().front();
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginManifest, ManifestNamingAnotherPluginIsRefused) {
  hes_test::TempDir dir;
  sg::PluginManifest other{
      HES_PLUGIN_ABI_VERSION, HES_PLUGIN_READER_WRITER, "impostor", {"hestest"}, ""};
  stage(dir, kGood, sg::formatManifest(other));
  sg::Registry registry({dir.path()});
  EXPECT_EQ(registry.findReaderWriter("hestest", false, false), nullptr);
  ASSERT_EQ(registry.problems().size(), 1u);
  EXPECT_TRUE(contains(registry.problems().front(), "manifest describes another plugin"));
}

TEST(PluginManifest, ToolRefusesWhatIsNotAPlugin) {
  const auto tool = (hes_test::binDir() / "hes-plugin-manifest").string();
  hes_test::TempDir dir;
  const auto bad = hes_test::run(tool, {kWrongAbi.string(), (dir / "w.manifest").string()});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_TRUE(contains(bad.err, "ABI version")) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "w.manifest"));
  const auto missing = hes_test::run(tool, {(dir / "none.so").string()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(contains(missing.err, "none.so")) << missing.err;
}

}  // namespace
