#include <gtest/gtest.h>

#include <cstdlib>

#include "hes_test/TestEnvironment.h"
#include "render/ShaderLibrary.h"

namespace {

using hes::render::ShaderLibrary;

TEST(ShaderLibrary, FindsTheDefaultShadersOfTheSourceTree) {
  ShaderLibrary library;
  auto vert = library.find("default.vert");
  ASSERT_TRUE(vert.has_value());
  EXPECT_TRUE(std::filesystem::exists(*vert));
  std::string error;
  auto source = library.load("default.frag", error);
  ASSERT_TRUE(source.has_value()) << error;
  EXPECT_NE(source->find("#version 330 core"), std::string::npos);
}

TEST(ShaderLibrary, FirstFolderWins) {
  hes_test::TempDir first, second;
  hes_test::writeText(first / "a.frag", "first");
  hes_test::writeText(second / "a.frag", "second");
  hes_test::writeText(second / "b.frag", "only second");
  ShaderLibrary library({first.path(), second.path()});
  std::string error;
  EXPECT_EQ(library.load("a.frag", error).value_or(""), "first");
  EXPECT_EQ(library.load("b.frag", error).value_or(""), "only second");
}

TEST(ShaderLibrary, MissingOrPathLikeNamesNameTheFolders) {
  hes_test::TempDir folder;
  hes_test::writeText(folder / "x.vert", "x");
  ShaderLibrary library({folder / "sub"});
  std::string error;
  EXPECT_FALSE(library.load("x.vert", error).has_value());
  EXPECT_NE(error.find("x.vert"), std::string::npos);
  EXPECT_NE(error.find((folder / "sub").string()), std::string::npos);
  EXPECT_FALSE(library.find("../x.vert").has_value());
  EXPECT_FALSE(library.find("sub/x.vert").has_value());
  EXPECT_FALSE(library.find("").has_value());
}

}  // namespace

namespace {

TEST(ShaderLibrary, EnvironmentFoldersComeFirstAndOnlyAbsoluteOnes) {
  hes_test::TempDir folder;
  const std::string value = "relative/shaders:" + folder.path().string();
  ASSERT_EQ(setenv("HES_SHADER_PATH", value.c_str(), 1), 0);
  const auto folders = hes::render::ShaderLibrary::defaultSearchFolders();
  unsetenv("HES_SHADER_PATH");
  ASSERT_GE(folders.size(), 2u);
  EXPECT_EQ(folders.front(), folder.path().lexically_normal());
  for (const auto& f : folders)
    EXPECT_TRUE(f.is_absolute()) << f;
  EXPECT_EQ(folders.back(), (hes_test::sourceDir() / "shaders").lexically_normal());
}

}  // namespace
