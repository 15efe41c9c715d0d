#include <gtest/gtest.h>

#include <bit>
#include <glm/glm.hpp>

#include "MarchingCubesTable.h"

namespace hp = hes::pipeline;
using Table = hp::MarchingCubesTable;

namespace {

glm::dvec3 cornerPosition(int c) {
  return glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
}

glm::dvec3 edgeMidpoint(int edge) {
  const auto [a, b] = Table::edgeCorners(edge);
  return 0.5 * (cornerPosition(a) + cornerPosition(b));
}

bool crossed(int config, int edge) {
  const auto [a, b] = Table::edgeCorners(edge);
  return ((config >> a) & 1) != ((config >> b) & 1);
}

}  // namespace

TEST(MarchingCubesTable, FaceCornersRunCounterClockwiseSeenFromOutside) {
  for (int f = 0; f < Table::kFaces; ++f) {
    glm::dvec3 outward(0.0);
    outward[f / 2] = (f % 2) ? 1.0 : -1.0;
    const auto& q = Table::kFaceCorners[f];
    for (int i = 0; i < 4; ++i) {
      const glm::dvec3 a = cornerPosition(q[i]), b = cornerPosition(q[(i + 1) % 4]);
      const glm::dvec3 c = cornerPosition(q[(i + 2) % 4]);
      EXPECT_NEAR(glm::dot(glm::cross(b - a, c - b), outward), 1.0, 1e-12) << "face " << f;
      EXPECT_EQ(a[f / 2], (f % 2) ? 1.0 : 0.0);
    }
  }
}

TEST(MarchingCubesTable, EdgesAreNamedByTheirCorners) {
  for (int e = 0; e < Table::kEdges; ++e) {
    const auto [a, b] = Table::edgeCorners(e);
    EXPECT_LT(a, b);
    EXPECT_EQ(std::popcount(unsigned(a ^ b)), 1);
    EXPECT_EQ(1 << (e / 4), a ^ b) << "edge " << e << " runs along axis e / 4";
    EXPECT_EQ(Table::edgeBetween(a, b), e);
    EXPECT_EQ(Table::edgeBetween(b, a), e);
    EXPECT_EQ(std::popcount(unsigned(Table::edgeFaces(e))), 2);
  }
}

TEST(MarchingCubesTable, AmbiguousFacesHaveDiagonalInsideCorners) {
  const auto& table = Table::instance();
  EXPECT_EQ(table.ambiguousFaces(0), 0);
  EXPECT_EQ(table.ambiguousFaces(255), 0);
  // Corners 0 and 3 lie diagonally on face z = 0 (bit 4), corners 0 and 6 on face x = 0.
  EXPECT_EQ(table.ambiguousFaces((1 << 0) | (1 << 3)), 1 << 4);
  EXPECT_EQ(table.ambiguousFaces((1 << 0) | (1 << 6)), 1 << 0);
  // The cube's two ends of its main diagonal share no face.
  EXPECT_EQ(table.ambiguousFaces((1 << 0) | (1 << 7)), 0);
}

// Every case, with every choice on its ambiguous faces: each crossed edge in exactly one polygon,
// no uncrossed edge at all, and no fan diagonal lying on a cube face.
TEST(MarchingCubesTable, EveryCaseUsesEachCrossedEdgeOnce) {
  const auto& table = Table::instance();
  int centroidPolygons = 0;
  for (int config = 0; config < 256; ++config) {
    const int ambiguous = table.ambiguousFaces(config);
    for (int joined = 0; joined < 64; ++joined) {
      if (joined & ~ambiguous) continue;
      int uses[Table::kEdges] = {};
      const auto polygons = table.polygons(config, joined);
      for (std::size_t p = 0; p < polygons.size();) {
        const int n = polygons[p];
        ASSERT_GE(n, 3);
        const bool fan = polygons[p + 1] == std::uint8_t(Table::Fill::Fan);
        const std::uint8_t* e = polygons.data() + p + 2;
        for (int i = 0; i < n; ++i)
          ++uses[e[i]];
        if (fan) {
          for (int i = 2; i + 1 < n; ++i) {
            EXPECT_EQ(Table::edgeFaces(e[0]) & Table::edgeFaces(e[i]), 0)
                << "config " << config << " joined " << joined;
          }
        } else {
          ++centroidPolygons;
        }
        // Consecutive polygon vertices are joined across one cube face.
        for (int i = 0; i < n; ++i) {
          EXPECT_NE(Table::edgeFaces(e[i]) & Table::edgeFaces(e[(i + 1) % n]), 0);
        }
        p += 2 + n;
      }
      for (int edge = 0; edge < Table::kEdges; ++edge) {
        EXPECT_EQ(uses[edge], crossed(config, edge) ? 1 : 0)
            << "config " << config << " joined " << joined << " edge " << edge;
      }
    }
  }
  // Only loops that hold both segments of an ambiguous face need a centroid.
  EXPECT_GT(centroidPolygons, 0);
}

TEST(MarchingCubesTable, ACutOffCornerFacesAwayFromAnInsideCorner) {
  const auto& table = Table::instance();
  for (int c = 0; c < 8; ++c) {
    for (const bool insideCorner : {true, false}) {
      const int config = insideCorner ? (1 << c) : (255 ^ (1 << c));
      const auto polygons = table.polygons(config, 0);
      ASSERT_EQ(polygons.size(), 5u);
      ASSERT_EQ(polygons[0], 3);
      const glm::dvec3 a = edgeMidpoint(polygons[2]), b = edgeMidpoint(polygons[3]);
      const glm::dvec3 d = edgeMidpoint(polygons[4]);
      const glm::dvec3 normal = glm::cross(b - a, d - a);
      const double away = glm::dot(normal, (a + b + d) / 3.0 - cornerPosition(c));
      EXPECT_EQ(away > 0.0, insideCorner) << "corner " << c;
    }
  }
}
