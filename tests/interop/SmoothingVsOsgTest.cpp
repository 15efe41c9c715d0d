// sg::smooth against OpenSceneGraph 3.6.5's osgUtil::SmoothingVisitor, run in the same test:
// `osgconv --smooth` (crease angle pi), osgconv's PLY reader (it smooths with pi/2), and, where
// OpenSceneGraph's development files were found at configure time, a small program calling the
// visitor with any angle. The inputs are written here as .osgt or PLY text, and only the arrays
// and primitive sets of what OpenSceneGraph writes back are read, so this test depends on no HES
// reader or writer. Every case must give the same vertex count, the same vertices in the same
// order, the same triangles, and normals within 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/nodes/Geometry.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace {

namespace fs = std::filesystem;
using sg::PrimitiveMode;
using sg::PrimitiveSet;

constexpr double kPi = std::numbers::pi;
constexpr double kNormalTolerance = 1e-5;

// ---------------------------------------------------------------------------------------------
// Inputs written for OpenSceneGraph

std::string number(float f) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", double(f));  // round-trips every float
  return buffer;
}

const char* modeName(PrimitiveMode mode) {
  switch (mode) {
    case PrimitiveMode::Points:
      return "POINTS";
    case PrimitiveMode::Lines:
      return "LINES";
    case PrimitiveMode::LineLoop:
      return "LINE_LOOP";
    case PrimitiveMode::LineStrip:
      return "LINE_STRIP";
    case PrimitiveMode::Triangles:
      return "TRIANGLES";
    case PrimitiveMode::TriangleStrip:
      return "TRIANGLE_STRIP";
    case PrimitiveMode::TriangleFan:
      return "TRIANGLE_FAN";
    case PrimitiveMode::Quads:
      return "QUADS";
    case PrimitiveMode::QuadStrip:
      return "QUAD_STRIP";
    case PrimitiveMode::Polygon:
      return "POLYGON";
  }
  return "POINTS";
}

// One osg::Vec*Array object; OpenSceneGraph's text reader does not mind the indentation.
template <class Vec>
void writeArray(std::ostream& out, const char* type, const std::vector<Vec>& values,
                const char* binding, int& id) {
  out << type << " {\nUniqueID " << id++ << "\nBinding " << binding << "\nvector " << values.size()
      << " {\n";
  for (const auto& v : values) {
    for (int k = 0; k < Vec::length(); ++k)
      out << number(v[k]) << ' ';
    out << '\n';
  }
  out << "}\n}\n";
}

// A Geode holding the geometry, in the field order of OpenSceneGraph's serializers.
std::string toOsgt(const sg::Geometry& g) {
  std::ostringstream out;
  int id = 3;
  out << "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n\n";
  out << "osg::Geode {\nUniqueID 1\nDrawables 1 {\nosg::Geometry {\nUniqueID 2\n";
  out << "PrimitiveSetList " << g.primitives.size() << " {\n";
  for (const auto& set : g.primitives) {
    if (set.indexed()) {
      out << "osg::DrawElementsUInt {\nUniqueID " << id++ << "\nMode " << modeName(set.mode)
          << "\nvector " << set.indices.size() << " {";
      for (std::uint32_t i : set.indices)
        out << ' ' << i;
      out << " }\n}\n";
    } else {
      out << "osg::DrawArrays {\nUniqueID " << id++ << "\nMode " << modeName(set.mode) << "\nFirst "
          << set.first << "\nCount " << set.count << "\n}\n";
    }
  }
  out << "}\nVertexArray TRUE {\n";
  writeArray(out, "osg::Vec3Array", g.vertices, "BIND_PER_VERTEX", id);
  out << "}\n";
  if (!g.colors.empty()) {
    out << "ColorArray TRUE {\n";
    writeArray(out, "osg::Vec4Array", g.colors,
               g.colorBinding == sg::Binding::Overall ? "BIND_OVERALL" : "BIND_PER_VERTEX", id);
    out << "}\n";
  }
  if (!g.texCoords.empty()) {
    out << "TexCoordArrayList " << g.texCoords.size() << " {\n";
    for (const auto& unit : g.texCoords)
      writeArray(out, "osg::Vec2Array", unit, "BIND_PER_VERTEX", id);
    out << "}\n";
  }
  out << "}\n}\n}\n";
  return out.str();
}

// ASCII PLY: OpenSceneGraph's reader makes one triangle set and one quad set from the faces, so
// the geometry must be exactly that: indexed Triangles, then optionally indexed Quads.
std::string toPly(const sg::Geometry& g) {
  std::size_t faces = 0;
  for (const auto& set : g.primitives)
    faces += set.indices.size() / (set.mode == PrimitiveMode::Quads ? 4 : 3);
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex " << g.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  const bool colors = !g.colors.empty();
  if (colors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "element face " << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const auto& v = g.vertices[i];
    out << number(v.x) << ' ' << number(v.y) << ' ' << number(v.z);
    if (colors)
      for (int k = 0; k < 3; ++k)
        out << ' ' << int(std::lround(g.colors[i][k] * 255.0f));
    out << '\n';
  }
  for (const auto& set : g.primitives) {
    const std::size_t corners = set.mode == PrimitiveMode::Quads ? 4 : 3;
    for (std::size_t f = 0; f + corners <= set.indices.size(); f += corners) {
      out << corners;
      for (std::size_t k = 0; k < corners; ++k)
        out << ' ' << set.indices[f + k];
      out << '\n';
    }
  }
  return out.str();
}

// ---------------------------------------------------------------------------------------------
// What OpenSceneGraph wrote back: just enough of .osgt to find the arrays and primitive sets.

struct OsgGeometry {
  std::vector<glm::vec3> vertices;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec2> texCoords;  // unit 0
  std::vector<PrimitiveSet> primitives;
};

PrimitiveMode modeFromName(const std::string& name) {
  for (std::uint32_t m = 0; m <= std::uint32_t(PrimitiveMode::Polygon); ++m)
    if (name == modeName(PrimitiveMode(m))) return PrimitiveMode(m);
  ADD_FAILURE() << "unknown mode " << name;
  return PrimitiveMode::Points;
}

std::optional<OsgGeometry> parseOsgt(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;)
    tokens.push_back(t);
  OsgGeometry g;
  std::string pending;  // the array field whose "vector" comes next
  std::size_t i = 0;
  auto next = [&]() -> const std::string& {
    static const std::string none;
    return i < tokens.size() ? tokens[i++] : none;
  };
  auto readFloats = [&](std::size_t count) {
    std::vector<float> values(count);
    for (auto& v : values)
      v = std::strtof(next().c_str(), nullptr);
    return values;
  };
  while (i < tokens.size()) {
    const std::string t = next();
    if (t == "VertexArray" || t == "NormalArray" || t == "ColorArray" || t == "TexCoordArrayList") {
      pending = t;
    } else if (t == "Mode") {
      PrimitiveSet set;
      set.mode = modeFromName(next());
      // DrawElements: "vector N { ... }"; DrawArrays: "First a Count b", each left out at 0.
      if (i < tokens.size() && tokens[i] == "vector") {
        ++i;
        const std::size_t count = std::stoul(next());
        if (next() != "{") return std::nullopt;
        for (std::size_t k = 0; k < count; ++k)
          set.indices.push_back(std::uint32_t(std::stoul(next())));
      } else {
        if (i < tokens.size() && tokens[i] == "First") {
          ++i;
          set.first = std::uint32_t(std::stoul(next()));
        }
        if (i < tokens.size() && tokens[i] == "Count") {
          ++i;
          set.count = std::uint32_t(std::stoul(next()));
        }
      }
      g.primitives.push_back(std::move(set));
    } else if (t == "vector" && !pending.empty()) {
      const std::size_t count = std::stoul(next());
      if (next() != "{") return std::nullopt;
      const std::size_t width = pending == "ColorArray"          ? 4
                                : pending == "TexCoordArrayList" ? 2
                                                                 : 3;
      const std::vector<float> values = readFloats(count * width);
      for (std::size_t k = 0; k < count; ++k) {
        const float* v = &values[k * width];
        if (pending == "VertexArray") g.vertices.emplace_back(v[0], v[1], v[2]);
        if (pending == "NormalArray") g.normals.emplace_back(v[0], v[1], v[2]);
        if (pending == "ColorArray") g.colors.emplace_back(v[0], v[1], v[2], v[3]);
        if (pending == "TexCoordArrayList") g.texCoords.emplace_back(v[0], v[1]);
      }
      pending.clear();
    }
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// Running OpenSceneGraph

#ifdef HES_OSG_SMOOTH_ORACLE
const char* const kOracle = HES_OSG_SMOOTH_ORACLE;
#else
const char* const kOracle = nullptr;
#endif

bool haveOracle() {
  return kOracle && fs::exists(kOracle);
}

std::optional<OsgGeometry> runOsg(const std::string& program, const std::string& inputName,
                                  const std::string& inputText,
                                  const std::vector<std::string>& extraArgs, bool argsFirst) {
  hes_test::TempDir dir;
  const fs::path in = dir / inputName;
  const fs::path out = dir / "out.osgt";
  hes_test::writeText(in, inputText);
  std::vector<std::string> args;
  if (argsFirst) args = extraArgs;
  args.push_back(in.string());
  args.push_back(out.string());
  if (!argsFirst) args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  const auto result = hes_test::run(program, args);
  EXPECT_EQ(result.exitCode, 0) << program << ": " << result.err;
  if (result.exitCode != 0 || !fs::exists(out)) return std::nullopt;
  auto parsed = parseOsgt(hes_test::readText(out));
  EXPECT_TRUE(parsed) << "cannot parse what " << program << " wrote";
  return parsed;
}

// osgconv --smooth: osgUtil::SmoothingVisitor with its default crease angle, pi.
std::optional<OsgGeometry> osgconvSmooth(const sg::Geometry& g) {
  return runOsg("osgconv", "in.osgt", toOsgt(g), {"--smooth"}, true);
}

// osgconv reading PLY without normals: its reader smooths with pi/2.
std::optional<OsgGeometry> osgconvPlyReader(const sg::Geometry& g) {
  return runOsg("osgconv", "in.ply", toPly(g), {}, true);
}

// osgUtil::SmoothingVisitor at any angle, through the oracle program.
std::optional<OsgGeometry> oracleSmooth(const sg::Geometry& g, double degrees) {
  char angle[32];
  std::snprintf(angle, sizeof angle, "%.17g", degrees);
  return runOsg(kOracle, "in.osgt", toOsgt(g), {angle}, false);
}

// The radians osg::DegreesToRadians gives, computed the same way.
double radians(double degrees) {
  return degrees * kPi / 180.0;
}

#define REQUIRE_OSGCONV() \
  if (!hes_test::haveProgram("osgconv")) GTEST_SKIP() << "osgconv (openscenegraph) not installed"
#define REQUIRE_ORACLE() \
  if (!haveOracle())     \
  GTEST_SKIP() << "OpenSceneGraph development files were not found at configure time"

// ---------------------------------------------------------------------------------------------
// Comparison

double maxDifference(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, double(std::fabs(a[i][k] - b[i][k])));
  return worst;
}

bool samePrimitive(const PrimitiveSet& a, const PrimitiveSet& b) {
  if (a.mode != b.mode || a.indexed() != b.indexed()) return false;
  if (a.indexed()) return a.indices == b.indices;
  return a.first == b.first && a.count == b.count;
}

// Smooths `input` with sg::smooth and compares with what OpenSceneGraph made of the same input.
void expectSameAsOsg(const sg::Geometry& input, double creaseAngle,
                     const std::optional<OsgGeometry>& osg, const std::string& label) {
  ASSERT_TRUE(osg) << label;
  auto hes = sg::Geometry::create(input);
  sg::smooth(*hes, creaseAngle);
  ASSERT_EQ(hes->vertices.size(), osg->vertices.size()) << label;
  ASSERT_EQ(hes->normals.size(), osg->normals.size()) << label;
  // osgconv writes six significant digits: positions are compared relative to their size.
  for (std::size_t i = 0; i < osg->vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(hes->vertices[i][k], osg->vertices[i][k],
                  1e-5 * std::max(1.0f, std::fabs(hes->vertices[i][k])))
          << label << ": vertex " << i << " is not where OpenSceneGraph put it";
  const double normalDifference = maxDifference(hes->normals, osg->normals);
  EXPECT_LE(normalDifference, kNormalTolerance) << label;
  ASSERT_EQ(hes->primitives.size(), osg->primitives.size()) << label;
  for (std::size_t s = 0; s < osg->primitives.size(); ++s)
    EXPECT_TRUE(samePrimitive(hes->primitives[s], osg->primitives[s]))
        << label << ": primitive set " << s << " differs";
  if (!osg->colors.empty()) {
    ASSERT_EQ(hes->colors.size(), osg->colors.size()) << label;
    for (std::size_t i = 0; i < osg->colors.size(); ++i)
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(hes->colors[i][k], osg->colors[i][k], 1e-5) << label << ": colour " << i;
  }
  if (!osg->texCoords.empty()) {
    ASSERT_FALSE(hes->texCoords.empty()) << label;
    ASSERT_EQ(hes->texCoords[0].size(), osg->texCoords.size()) << label;
    for (std::size_t i = 0; i < osg->texCoords.size(); ++i)
      for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(hes->texCoords[0][i][k], osg->texCoords[i][k], 1e-5)
            << label << ": texture coordinate " << i;
  }
  std::cout << "[ smooth   ] " << label << ": " << input.vertices.size() << " -> "
            << osg->vertices.size() << " vertices, max normal difference " << normalDifference
            << '\n';
}

// ---------------------------------------------------------------------------------------------
// Test geometry

sg::ref_ptr<sg::Geometry> cube(bool quads = false) {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  if (quads)
    g->primitives.push_back(PrimitiveSet::elements(
        PrimitiveMode::Quads,
        {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7}));
  else
    g->primitives.push_back(PrimitiveSet::elements(
        PrimitiveMode::Triangles, {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                   1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7}));
  return g;
}

// A closed n-sided prism (a cylinder for large n): the ring vertices are shared by the sides and
// the caps, so the cap edges are sharp (90 degrees) and the side edges meet at 360/n degrees.
sg::ref_ptr<sg::Geometry> prism(int n, float radius = 1.0f, float height = 2.0f) {
  auto g = sg::Geometry::create();
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    const float x = float(radius * std::cos(a)), y = float(radius * std::sin(a));
    g->vertices.push_back({x, y, 0.0f});
    g->vertices.push_back({x, y, height});
  }
  const auto bottomCentre = std::uint32_t(g->vertices.size());
  g->vertices.push_back({0, 0, 0});
  g->vertices.push_back({0, 0, height});
  std::vector<std::uint32_t> t;
  for (int i = 0; i < n; ++i) {
    const auto b0 = std::uint32_t(2 * i), t0 = b0 + 1;
    const auto b1 = std::uint32_t(2 * ((i + 1) % n)), t1 = b1 + 1;
    t.insert(t.end(), {b0, b1, t1, b0, t1, t0});
    t.insert(t.end(), {bottomCentre, b1, b0});
    t.insert(t.end(), {bottomCentre + 1, t0, t1});
  }
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, t));
  return g;
}

// Every triangle with its own three vertices, drawn as one array.
sg::ref_ptr<sg::Geometry> soupOf(const sg::Geometry& indexed) {
  auto g = sg::Geometry::create();
  for (const auto& set : indexed.primitives)
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      for (std::uint32_t i : {a, b, c})
        g->vertices.push_back(indexed.vertices[i]);
    });
  g->primitives.push_back(
      PrimitiveSet::arrays(PrimitiveMode::Triangles, 0, std::uint32_t(g->vertices.size())));
  return g;
}

// A bumpy height field with a sharp ridge at x = 3, drawn with every surface mode at once (and a
// line set, which smoothing must leave alone).
sg::ref_ptr<sg::Geometry> everyMode() {
  auto g = sg::Geometry::create();
  const int w = 7, h = 7;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      g->vertices.push_back(
          {float(x), float(y), float(0.3 * std::sin(x * 0.9 + y * 0.4) - 0.8 * std::abs(x - 3))});
  auto at = [&](int x, int y) { return std::uint32_t(y * w + x); };
  std::vector<std::uint32_t> strip, quads, quadStrip, triangles;
  for (int x = 0; x < w; ++x)  // rows 0-1 as a strip of elements
    strip.insert(strip.end(), {at(x, 1), at(x, 0)});
  for (int x = 0; x + 1 < w; ++x)  // rows 2-3 as quads
    quads.insert(quads.end(), {at(x, 2), at(x + 1, 2), at(x + 1, 3), at(x, 3)});
  for (int x = 0; x < w; ++x)  // rows 3-4 as a quad strip
    quadStrip.insert(quadStrip.end(), {at(x, 3), at(x, 4)});
  for (int x = 0; x + 1 < w; ++x)  // rows 5-6 as triangles
    triangles.insert(triangles.end(),
                     {at(x, 5), at(x + 1, 5), at(x + 1, 6), at(x, 5), at(x + 1, 6), at(x, 6)});
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::TriangleStrip, strip));
  g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::TriangleStrip, 7, 7));  // row 1
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Quads, quads));
  g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::QuadStrip, 0, 4));
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::QuadStrip, quadStrip));
  // Row 4-5 as a fan and a polygon around the middle of the ridge.
  g->primitives.push_back(PrimitiveSet::elements(
      PrimitiveMode::TriangleFan, {at(3, 5), at(3, 4), at(2, 4), at(1, 4), at(0, 4), at(0, 5)}));
  g->primitives.push_back(PrimitiveSet::elements(
      PrimitiveMode::Polygon, {at(3, 5), at(6, 5), at(6, 4), at(5, 4), at(4, 4), at(3, 4)}));
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, triangles));
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Lines, {at(0, 0), at(6, 6)}));
  return g;
}

// A folded sheet with a zero-area triangle (distinct, collinear corners) and a triangle that
// repeats an index, inside the mesh.
sg::ref_ptr<sg::Geometry> withDegenerateTriangles() {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0},    {1, 0, 0}, {2, 0, 0},    {0, 1, 0.2f}, {1, 1, 0.5f},
                 {2, 1, 0.2f}, {0, 2, 1}, {1, 2, 1.4f}, {2, 2, 1},    {0.5f, 0, 0}};
  g->primitives.push_back(PrimitiveSet::elements(
      PrimitiveMode::Triangles,
      {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7, 0, 9, 1, 4, 4, 5}));
  return g;
}

// Binary STL, as a soup of triangles (the way OpenSceneGraph's reader keeps it).
sg::ref_ptr<sg::Geometry> readBinaryStl(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 84) return {};
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() != 84 + std::size_t(count) * 50) return {};
  auto g = sg::Geometry::create();
  g->vertices.reserve(std::size_t(count) * 3);
  for (std::size_t t = 0; t < count; ++t)
    for (int corner = 0; corner < 3; ++corner) {
      float p[3];
      std::memcpy(p, bytes.data() + 84 + t * 50 + 12 + corner * 12, 12);
      g->vertices.push_back({p[0], p[1], p[2]});
    }
  g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::Triangles, 0, count * 3));
  return g;
}

// The soup made indexed: one vertex per distinct position, in order of first use.
sg::ref_ptr<sg::Geometry> weld(const sg::Geometry& soup) {
  auto g = sg::Geometry::create();
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::uint32_t> triangles;
  for (const auto& v : soup.vertices) {
    auto [it, added] = index.try_emplace({v.x, v.y, v.z}, std::uint32_t(g->vertices.size()));
    if (added) g->vertices.push_back(v);
    triangles.push_back(it->second);
  }
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, triangles));
  return g;
}

sg::ref_ptr<sg::Geometry> liver() {
  return readBinaryStl(hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl");
}

// ---------------------------------------------------------------------------------------------
// Crease angle pi: osgconv --smooth

TEST(SmoothingVsOsg, CubeAtPi) {
  REQUIRE_OSGCONV();
  auto g = cube();
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "cube, pi");
}

TEST(SmoothingVsOsg, SoupIsWeldedByExactPositionAtPi) {
  REQUIRE_OSGCONV();
  auto g = soupOf(*prism(7));
  // A position one float step away is another point; -0 is the same point as +0.
  g->vertices[4].x = std::nextafter(g->vertices[4].x, 10.0f);
  g->vertices[10].z = std::nextafter(g->vertices[10].z, 10.0f);
  for (auto& v : g->vertices)
    if (v.z == 0.0f && v.x > 0.5f) v.z = -0.0f;
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "prism soup, pi");
}

TEST(SmoothingVsOsg, EveryPrimitiveModeAtPi) {
  REQUIRE_OSGCONV();
  auto g = everyMode();
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "every mode, pi");
}

TEST(SmoothingVsOsg, DegenerateTrianglesAtPi) {
  REQUIRE_OSGCONV();
  auto g = withDegenerateTriangles();
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "degenerate, pi");
}

TEST(SmoothingVsOsg, PrismAtPi) {
  REQUIRE_OSGCONV();
  auto g = prism(12);
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "prism 12, pi");
}

TEST(SmoothingVsOsg, LiverAtPi) {
  REQUIRE_OSGCONV();
  auto g = liver();
  ASSERT_TRUE(g) << "cannot read LiverSurface.stl from " << hes_test::sharedData();
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "liver soup, pi");
}

TEST(SmoothingVsOsg, WeldedLiverAtPi) {
  REQUIRE_OSGCONV();
  auto soup = liver();
  ASSERT_TRUE(soup);
  auto g = weld(*soup);
  expectSameAsOsg(*g, kPi, osgconvSmooth(*g), "liver indexed, pi");
}

// ---------------------------------------------------------------------------------------------
// Crease angle pi/2: osgconv's PLY reader

TEST(SmoothingVsOsg, CubeThroughPlyReader) {
  REQUIRE_OSGCONV();
  auto g = cube();
  expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "cube, pi/2 (PLY)");
}

TEST(SmoothingVsOsg, CubeOfQuadsThroughPlyReader) {
  REQUIRE_OSGCONV();
  auto g = cube(true);
  expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "cube of quads, pi/2 (PLY)");
}

TEST(SmoothingVsOsg, PrismsThroughPlyReader) {
  REQUIRE_OSGCONV();
  // Side edges of 120, 90, 60, 30 and 15 degrees; the caps always meet the sides at 90.
  for (int n : {3, 4, 6, 12, 24}) {
    auto g = prism(n);
    expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "prism " + std::to_string(n) + ", pi/2");
  }
}

TEST(SmoothingVsOsg, ColoursFollowSplitVerticesThroughPlyReader) {
  REQUIRE_OSGCONV();
  auto g = prism(5);
  for (std::size_t i = 0; i < g->vertices.size(); ++i)
    g->colors.push_back(
        {float(i % 3) / 255.0f * 100.0f, float(i * 17 % 256) / 255.0f, float(i) / 255.0f, 1.0f});
  expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "coloured prism, pi/2 (PLY)");
}

TEST(SmoothingVsOsg, DegenerateTrianglesThroughPlyReader) {
  REQUIRE_OSGCONV();
  auto g = withDegenerateTriangles();
  expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "degenerate, pi/2 (PLY)");
}

TEST(SmoothingVsOsg, WeldedLiverThroughPlyReader) {
  REQUIRE_OSGCONV();
  auto soup = liver();
  ASSERT_TRUE(soup);
  auto g = weld(*soup);
  expectSameAsOsg(*g, kPi / 2, osgconvPlyReader(*g), "liver indexed, pi/2 (PLY)");
}

// ---------------------------------------------------------------------------------------------
// Any crease angle: osgUtil::SmoothingVisitor through the oracle program

TEST(SmoothingVsOsg, CubeAtSeveralAngles) {
  REQUIRE_ORACLE();
  auto g = cube();
  for (double degrees : {1.0, 30.0, 60.0, 89.0, 90.0, 120.0, 179.0, 200.0})
    expectSameAsOsg(*g, radians(degrees), oracleSmooth(*g, degrees),
                    "cube, " + std::to_string(int(degrees)) + " degrees");
}

TEST(SmoothingVsOsg, PrismsAtSeveralAngles) {
  REQUIRE_ORACLE();
  for (int n : {6, 12, 24})
    for (double degrees : {10.0, 20.0, 30.0, 45.0, 60.0, 89.0, 100.0}) {
      auto g = prism(n);
      expectSameAsOsg(
          *g, radians(degrees), oracleSmooth(*g, degrees),
          "prism " + std::to_string(n) + ", " + std::to_string(int(degrees)) + " degrees");
    }
}

TEST(SmoothingVsOsg, EveryPrimitiveModeAtSeveralAngles) {
  REQUIRE_ORACLE();
  auto g = everyMode();
  for (double degrees : {5.0, 30.0, 60.0, 120.0})
    expectSameAsOsg(*g, radians(degrees), oracleSmooth(*g, degrees),
                    "every mode, " + std::to_string(int(degrees)) + " degrees");
}

TEST(SmoothingVsOsg, DegenerateTrianglesAtSeveralAngles) {
  REQUIRE_ORACLE();
  auto g = withDegenerateTriangles();
  for (double degrees : {10.0, 60.0})
    expectSameAsOsg(*g, radians(degrees), oracleSmooth(*g, degrees),
                    "degenerate, " + std::to_string(int(degrees)) + " degrees");
}

TEST(SmoothingVsOsg, ColoursAndTextureCoordinatesFollowSplitVertices) {
  REQUIRE_ORACLE();
  auto g = prism(8);
  g->texCoords.resize(1);
  for (std::size_t i = 0; i < g->vertices.size(); ++i) {
    g->colors.push_back({float(i) / 32.0f, 0.5f, 1.0f - float(i) / 32.0f, 1.0f});
    g->texCoords[0].push_back({float(i) * 0.25f, float(i % 2)});
  }
  expectSameAsOsg(*g, radians(40.0), oracleSmooth(*g, 40.0), "textured prism, 40 degrees");
}

TEST(SmoothingVsOsg, WeldedLiverAtSeveralAngles) {
  REQUIRE_ORACLE();
  auto soup = liver();
  ASSERT_TRUE(soup);
  auto g = weld(*soup);
  for (double degrees : {20.0, 45.0})
    expectSameAsOsg(*g, radians(degrees), oracleSmooth(*g, degrees),
                    "liver indexed, " + std::to_string(int(degrees)) + " degrees");
}

}  // namespace
