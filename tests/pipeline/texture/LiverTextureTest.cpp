// The generated liver texture: it repeats, has the tile group's symmetry, is the same for a
// seed, looks reddish-brown with real variation, and its normal map is a tangent-space one.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "LiverTexture.h"

namespace tx = hes::pipeline::texture;
using hes::pipeline::TextureTile;

namespace {

constexpr double kSqrt3 = TextureTile::kSqrt3;

void expectSame(const tx::TextureSample& a, const tx::TextureSample& b, const char* what) {
  EXPECT_NEAR(a.color.r, b.color.r, 1e-5f) << what;
  EXPECT_NEAR(a.color.g, b.color.g, 1e-5f) << what;
  EXPECT_NEAR(a.color.b, b.color.b, 1e-5f) << what;
  EXPECT_NEAR(a.height, b.height, 1e-7f) << what;
}

tx::LiverTextureOptions small(int width = 256, std::uint64_t seed = 1) {
  tx::LiverTextureOptions o;
  o.width = width;
  o.seed = seed;
  return o;
}

struct Stats {
  double mean[3] = {0, 0, 0};
  double stddev[3] = {0, 0, 0};
};

Stats stats(const sg::Image& image) {
  Stats s;
  const double n = double(image.width) * image.height;
  double sq[3] = {0, 0, 0};
  for (std::size_t i = 0; i < image.data.size(); i += 3)
    for (int c = 0; c < 3; ++c) {
      s.mean[c] += image.data[i + std::size_t(c)];
      sq[c] += double(image.data[i + std::size_t(c)]) * image.data[i + std::size_t(c)];
    }
  for (int c = 0; c < 3; ++c) {
    s.mean[c] /= n;
    s.stddev[c] = std::sqrt(std::max(0.0, sq[c] / n - s.mean[c] * s.mean[c]));
  }
  return s;
}

// Mean absolute difference between two columns (or rows) of an image.
double columnDifference(sg::Image& image, int a, int b) {
  double sum = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int c = 0; c < 3; ++c)
      sum += std::abs(int(image.pixel<std::uint8_t>(a, y)[c]) -
                      int(image.pixel<std::uint8_t>(b, y)[c]));
  return sum / (3.0 * image.height);
}
double rowDifference(sg::Image& image, int a, int b) {
  double sum = 0.0;
  for (int x = 0; x < image.width; ++x)
    for (int c = 0; c < 3; ++c)
      sum += std::abs(int(image.pixel<std::uint8_t>(x, a)[c]) -
                      int(image.pixel<std::uint8_t>(x, b)[c]));
  return sum / (3.0 * image.width);
}

}  // namespace

TEST(LiverTexture, RepeatsExactlyOverTextureCoordinates) {
  tx::LiverTexture texture(small());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < 3000; ++n) {
    const glm::dvec2 uv(unit(rng), unit(rng));
    const auto s = texture.sampleUv(uv);
    expectSame(s, texture.sampleUv(uv + glm::dvec2(1.0, 0.0)), "u + 1");
    expectSame(s, texture.sampleUv(uv + glm::dvec2(0.0, 1.0)), "v + 1");
    expectSame(s, texture.sampleUv(uv + glm::dvec2(-2.0, 3.0)), "u - 2, v + 3");
  }
}

TEST(LiverTexture, EveryTileIsSymmetricAndMirrorsItsNeighbours) {
  tx::LiverTexture texture(small());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(-2.0, 2.0);
  const glm::dvec2 centroid(0.5, kSqrt3 / 6.0);
  const double c120 = -0.5, s120 = kSqrt3 / 2.0;
  // The edge from (0, 0) to (1/2, sqrt(3)/2) runs at 60 degrees; from (1, 0) at 120 degrees.
  const glm::dvec2 d60(0.5, kSqrt3 / 2.0), d120(-0.5, kSqrt3 / 2.0);
  auto mirror = [](glm::dvec2 p, glm::dvec2 origin, glm::dvec2 dir) {
    const glm::dvec2 r = p - origin;
    return origin + 2.0 * glm::dot(r, dir) * dir - r;
  };
  int differentFromShifted = 0;
  for (int n = 0; n < 3000; ++n) {
    const glm::dvec2 p(any(rng), any(rng));
    const auto s = texture.sampleTile(p);
    expectSame(s, texture.sampleTile({p.x, -p.y}), "mirror across the edge y = 0");
    expectSame(s, texture.sampleTile(mirror(p, {0.0, 0.0}, d60)), "mirror across the 60 edge");
    expectSame(s, texture.sampleTile(mirror(p, {1.0, 0.0}, d120)), "mirror across the 120 edge");
    const glm::dvec2 r = p - centroid;
    expectSame(
        s,
        texture.sampleTile(centroid + glm::dvec2(c120 * r.x - s120 * r.y, s120 * r.x + c120 * r.y)),
        "rotation by 120 degrees about the centroid");
    // The symmetry is not that of a constant: a small shift changes the value.
    if (std::abs(texture.sampleTile(p + glm::dvec2(0.013, 0.007)).color.r - s.color.r) > 1e-3f)
      ++differentFromShifted;
  }
  EXPECT_GT(differentFromShifted, 1500);
}

TEST(LiverTexture, ImageSizeFollowsTheTileAndBordersContinue) {
  auto set = tx::LiverTexture(small(300)).makeImages();
  ASSERT_TRUE(set->color && set->normalMap);
  for (sg::Image* image : {set->color.get(), set->normalMap.get()}) {
    EXPECT_EQ(image->width, 300);
    EXPECT_EQ(image->height, TextureTile::heightFor(300));
    EXPECT_EQ(image->channels, 3);
    EXPECT_EQ(image->pixelType, sg::PixelType::UInt8);
    // Across the wrap the step between neighbours is like any other step between neighbours.
    const int w = image->width, h = image->height;
    double inner = 0.0;
    for (int x = 0; x + 1 < w; ++x)
      inner += columnDifference(*image, x, x + 1);
    inner /= (w - 1);
    EXPECT_LT(columnDifference(*image, w - 1, 0), 2.0 * inner + 1.0);
    double innerRows = 0.0;
    for (int y = 0; y + 1 < h; y += 3)
      innerRows += rowDifference(*image, y, y + 1);
    innerRows /= ((h - 1 + 2) / 3);
    EXPECT_LT(rowDifference(*image, h - 1, 0), 2.0 * innerRows + 1.0);
    // Far apart texels do differ: the check above would pass for a constant image.
    EXPECT_GT(columnDifference(*image, 0, w / 3), 1.5 * inner);
  }
  EXPECT_EQ(set->color->fileName, "liver_texture.png");
  EXPECT_EQ(set->normalMap->fileName, "liver_normal.png");
}

TEST(LiverTexture, DeterministicForASeedAndDifferentForAnother) {
  auto a = tx::LiverTexture(small(200, 1)).makeImages();
  auto b = tx::LiverTexture(small(200, 1)).makeImages();
  auto c = tx::LiverTexture(small(200, 2)).makeImages();
  EXPECT_EQ(a->color->data, b->color->data);
  EXPECT_EQ(a->normalMap->data, b->normalMap->data);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a->color->data.size(); ++i)
    differ += std::abs(int(a->color->data[i]) - int(c->color->data[i])) > 4;
  EXPECT_GT(differ, a->color->data.size() / 4);
  // One thread or two: the same texels.
  auto one = small(200, 1);
  one.threads = 1;
  EXPECT_EQ(tx::LiverTexture(one).makeImages()->color->data, a->color->data);
}

TEST(LiverTexture, ColourIsReddishBrownWithRealVariation) {
  auto set = tx::LiverTexture(small(512)).makeImages();
  const Stats s = stats(*set->color);
  EXPECT_GT(s.mean[0], s.mean[1]);
  EXPECT_GT(s.mean[1], s.mean[2]);
  EXPECT_GT(s.mean[0] - s.mean[2], 50.0);
  EXPECT_GT(s.mean[0], 70.0);   // not black
  EXPECT_LT(s.mean[0], 200.0);  // not washed out
  for (int c = 0; c < 3; ++c)
    EXPECT_GT(s.stddev[c], 4.0) << c;
}

TEST(LiverTexture, NormalMapDecodesToUnitVectorsFacingOut) {
  auto set = tx::LiverTexture(small(512)).makeImages();
  const sg::Image& n = *set->normalMap;
  double sx = 0, sy = 0, sxx = 0, syy = 0;
  const double count = double(n.width) * n.height;
  for (std::size_t i = 0; i < n.data.size(); i += 3) {
    const glm::dvec3 v(n.data[i] / 255.0 * 2.0 - 1.0, n.data[i + 1] / 255.0 * 2.0 - 1.0,
                       n.data[i + 2] / 255.0 * 2.0 - 1.0);
    ASSERT_NEAR(glm::length(v), 1.0, 0.02);
    ASSERT_GT(v.z, 0.3);
    sx += v.x;
    sy += v.y;
    sxx += v.x * v.x;
    syy += v.y * v.y;
  }
  // A periodic height field slopes up as much as down.
  EXPECT_NEAR(sx / count, 0.0, 0.02);
  EXPECT_NEAR(sy / count, 0.0, 0.02);
  EXPECT_GT(std::sqrt(sxx / count), 0.05);
  EXPECT_GT(std::sqrt(syy / count), 0.05);
}

// The normal map's x and y follow +u and +v: where the height rises to the right (+u) and up
// (+v, towards the image's top row) the normal leans left and down.
TEST(LiverTexture, NormalMapAxesFollowTheTextureCoordinates) {
  tx::LiverTexture texture(small(512));
  auto set = texture.makeImages();
  sg::Image& n = *set->normalMap;
  const int w = n.width, h = n.height;
  double agreeX = 0, agreeY = 0;
  for (int y = 1; y < h - 1; y += 7)
    for (int x = 1; x < w - 1; x += 7) {
      const double v = (h - y - 0.5) / h;
      const double u = (x + 0.5) / w;
      const double du = 1.0 / w, dv = 1.0 / h;
      const double hx = texture.sampleUv({u + du, v}).height - texture.sampleUv({u - du, v}).height;
      const double hy = texture.sampleUv({u, v + dv}).height - texture.sampleUv({u, v - dv}).height;
      const double nx = n.pixel<std::uint8_t>(x, y)[0] / 255.0 * 2.0 - 1.0;
      const double ny = n.pixel<std::uint8_t>(x, y)[1] / 255.0 * 2.0 - 1.0;
      agreeX += -hx * nx;
      agreeY += -hy * ny;
    }
  EXPECT_GT(agreeX, 0.0);
  EXPECT_GT(agreeY, 0.0);
}

TEST(LiverTexture, RefusesBadOptionsWithAMessage) {
  for (int width : {0, -4, tx::LiverTextureOptions::kMaxWidth + 1, 1000000}) {
    auto made = tx::generateLiverTexture(small(width));
    ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(made)) << width;
    const std::string message = std::get<sg::Diagnostic>(made).format();
    EXPECT_NE(message.find("width"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(width)), std::string::npos) << message;
  }
  for (double lobules : {0.0, -3.0, 500.0, std::nan("")}) {
    auto o = small();
    o.lobulesPerEdge = lobules;
    auto error = tx::LiverTexture::validate(o);
    ASSERT_TRUE(error) << lobules;
    EXPECT_NE(error->format().find("lobules"), std::string::npos) << error->format();
  }
  EXPECT_FALSE(tx::LiverTexture::validate(small(1)));
  EXPECT_FALSE(tx::LiverTexture::validate(small(tx::LiverTextureOptions::kMaxWidth)));
}

// Prints the time for the report (speed is the benchmark's business: nothing timed is asserted).
TEST(LiverTexture, DefaultPairSize) {
  const auto start = std::chrono::steady_clock::now();
  auto set = tx::LiverTexture(tx::LiverTextureOptions{}).makeImages();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("1024x%d colour + normal map: %.1f ms\n", set->color->height, ms);
  EXPECT_EQ(set->color->height, 1774);
  EXPECT_EQ(set->normalMap->height, set->color->height);
}

// The ends of the lobule range and the smallest width still make a symmetric pattern.
TEST(LiverTexture, ExtremeOptionsStillMakeTheTiling) {
  for (double lobules : {1.0, 2.5, 50.0}) {
    auto o = small(64);
    o.lobulesPerEdge = lobules;
    tx::LiverTexture texture(o);
    EXPECT_GT(texture.lobules().lobulesPerPeriod(), 0.0) << lobules;
    for (double x : {0.1, 0.37, 0.8})
      for (double y : {0.05, 0.5, 1.3}) {
        const auto s = texture.sampleTile({x, y});
        expectSame(s, texture.sampleTile({x, -y}), "mirror");
        expectSame(s, texture.sampleTile({x + 1.0, y + kSqrt3}), "period");
        EXPECT_TRUE(std::isfinite(s.color.r) && std::isfinite(s.height));
      }
    auto set = texture.makeImages();
    EXPECT_EQ(set->color->height, TextureTile::heightFor(64));
  }
  auto tiny = tx::LiverTexture(small(1)).makeImages();
  EXPECT_EQ(tiny->color->width, 1);
  EXPECT_EQ(tiny->color->height, 2);
}
