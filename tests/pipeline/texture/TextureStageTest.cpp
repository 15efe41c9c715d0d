// The texture stage through the registry: its contract, its counts, the user's own files, and
// bad parameters and files refused by name.
#include <gtest/gtest.h>

#include "LiverTexture.h"
#include "TextureFiles.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/stage/Runner.h"
#include "pipeline/texture/TextureSet.h"

namespace fs = std::filesystem;
namespace hp = hes::pipeline;
namespace tx = hes::pipeline::texture;

namespace {

class Quiet : public hp::RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

hp::RunOutcome runTexture(const hp::ParameterValues& values) {
  sg::Registry registry;
  auto stage = hp::loadStage(registry, "texture");
  EXPECT_TRUE(std::holds_alternative<sg::ref_ptr<hp::Stage>>(stage));
  if (!std::holds_alternative<sg::ref_ptr<hp::Stage>>(stage)) return {};
  Quiet quiet;
  return hp::runChain({std::get<sg::ref_ptr<hp::Stage>>(stage)}, {values}, {}, quiet);
}

const hp::TextureSet* textureSet(const hp::RunOutcome& outcome) {
  return outcome.outputs.empty() ? nullptr
                                 : dynamic_cast<const hp::TextureSet*>(outcome.outputs[0].get());
}

double count(const hp::RunOutcome& outcome, const std::string& name) {
  for (const auto& [key, value] : outcome.stages.at(0).counts)
    if (key == name) return value;
  ADD_FAILURE() << "no count " << name;
  return -1;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(TextureStage, DeclaresNoInputAndATextureSet) {
  sg::Registry registry;
  auto loaded = hp::loadStage(registry, "texture");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::Stage>>(loaded));
  auto stage = std::get<sg::ref_ptr<hp::Stage>>(loaded);
  EXPECT_TRUE(stage->inputs().empty());
  EXPECT_EQ(stage->output(), hp::DataType::TextureSet);
  auto resolved = stage->resolve({});
  ASSERT_TRUE(std::holds_alternative<hp::ParameterValues>(resolved));
  EXPECT_EQ(std::get<hp::ParameterValues>(resolved).at("width"), "1024");
  EXPECT_EQ(std::get<hp::ParameterValues>(resolved).at("seed"), "1");
}

TEST(TextureStage, MakesTheGeneratedPairWithCounts) {
  auto outcome = runTexture({{"width", "128"}, {"seed", "3"}, {"lobules", "8"}});
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  const auto* set = textureSet(outcome);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->color->width, 128);
  EXPECT_EQ(set->color->height, hp::TextureTile::heightFor(128));
  EXPECT_EQ(set->color->fileName, "liver_texture.png");
  EXPECT_EQ(set->normalMap->fileName, "liver_normal.png");
  EXPECT_EQ(count(outcome, "width"), 128);
  EXPECT_EQ(count(outcome, "height"), 222);
  EXPECT_GT(count(outcome, "lobules"), 50);
  // The same as the library makes for those options.
  tx::LiverTextureOptions o;
  o.width = 128;
  o.seed = 3;
  o.lobulesPerEdge = 8;
  EXPECT_EQ(tx::LiverTexture(o).makeImages()->color->data, set->color->data);
}

TEST(TextureStage, RefusesBadParameters) {
  for (const hp::ParameterValues& values : std::vector<hp::ParameterValues>{{{"width", "0"}},
                                                                            {{"width", "-1"}},
                                                                            {{"width", "100000"}},
                                                                            {{"width", "12abc"}},
                                                                            {{"seed", "x"}},
                                                                            {{"lobules", "0"}}}) {
    auto outcome = runTexture(values);
    ASSERT_FALSE(outcome.ok()) << values.begin()->first << "=" << values.begin()->second;
    EXPECT_TRUE(contains(outcome.error->format(), values.begin()->first))
        << outcome.error->format();
  }
}

TEST(TextureStage, RefusesAMissingOrUnreadableUserFileByName) {
  hes_test::TempDir dir;
  const std::string missing = (dir / "no_such_texture.png").string();
  auto outcome = runTexture({{"width", "64"}, {"color_file", missing}});
  ASSERT_FALSE(outcome.ok());
  EXPECT_TRUE(contains(outcome.error->format(), missing)) << outcome.error->format();
  hes_test::writeText(dir / "garbage.png", std::string(300, 'g'));
  outcome = runTexture({{"width", "64"}, {"normal_file", (dir / "garbage.png").string()}});
  ASSERT_FALSE(outcome.ok());
  EXPECT_TRUE(contains(outcome.error->format(), (dir / "garbage.png").string()))
      << outcome.error->format();
}

TEST(TextureStage, TakesTheUsersOwnPair) {
  hes_test::TempDir dir;
  sg::Registry registry;
  tx::LiverTextureOptions o;
  o.width = 96;
  o.seed = 9;
  auto own = tx::LiverTexture(o).makeImages();
  ASSERT_FALSE(tx::writeTextureSet(registry, *own, dir.path()));
  ASSERT_TRUE(fs::exists(dir / "liver_texture.png"));
  ASSERT_TRUE(fs::exists(dir / "liver_normal.png"));
  auto outcome = runTexture({{"color_file", (dir / "liver_texture.png").string()},
                             {"normal_file", (dir / "liver_normal.png").string()}});
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  const auto* set = textureSet(outcome);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->color->data, own->color->data);
  EXPECT_EQ(set->normalMap->data, own->normalMap->data);
  EXPECT_EQ(set->color->fileName, "liver_texture.png");
  EXPECT_TRUE(outcome.warnings.empty());
  EXPECT_EQ(count(outcome, "width"), 96);
}

TEST(TextureStage, WarnsOfAUserTextureOfAnotherAspect) {
  hes_test::TempDir dir;
  sg::Registry registry;
  auto square = sg::Image::create(32, 32, 3, sg::PixelType::UInt8);
  for (std::size_t i = 0; i < square->data.size(); ++i)
    square->data[i] = std::uint8_t(i * 7);
  ASSERT_TRUE(registry.writeImage(*square, dir / "square.png").ok());
  auto outcome = runTexture({{"width", "64"},
                             {"color_file", (dir / "square.png").string()},
                             {"normal_file", (dir / "square.png").string()}});
  ASSERT_TRUE(outcome.ok()) << outcome.error->format();
  ASSERT_FALSE(outcome.warnings.empty());
  EXPECT_TRUE(contains(outcome.warnings[0].format(), "square.png")) << outcome.warnings[0].format();
  EXPECT_TRUE(contains(outcome.warnings[0].format(), "32x32")) << outcome.warnings[0].format();
  EXPECT_EQ(textureSet(outcome)->color->data, square->data);
}
