// The scene stage: the textured mesh as Group > HapticNode > Geometry with the paper's state.
#include <gtest/gtest.h>

#include <cmath>

#include "LiverScene.h"
#include "TangentFrames.h"
#include "TexturedGeometry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/TissuePresets.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace hp = hes::pipeline;

namespace {

// An octahedron whose corners take u = x, v = y (so +u runs along +x), except that one vertex
// gets another coordinate in one of its faces, as where two coarse tiles meet.
sg::ref_ptr<hp::SurfaceMesh> texturedOctahedron(bool oneSplit) {
  auto surface = hp::SurfaceMesh::create();
  auto& m = surface->mesh;
  m.request_halfedge_texcoords2D();
  std::vector<hp::TriMesh::VertexHandle> v;
  for (const auto& p :
       {hp::TriMesh::Point(1, 0, 0), hp::TriMesh::Point(-1, 0, 0), hp::TriMesh::Point(0, 1, 0),
        hp::TriMesh::Point(0, -1, 0), hp::TriMesh::Point(0, 0, 1), hp::TriMesh::Point(0, 0, -1)})
    v.push_back(m.add_vertex(p));
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& f : faces)
    m.add_face(v[f[0]], v[f[1]], v[f[2]]);
  for (auto f : m.faces()) {
    for (auto h : m.fh_range(f)) {
      const auto& p = m.point(m.to_vertex_handle(h));
      m.set_texcoord2D(h, hp::TriMesh::TexCoord2D(float(p[0]), float(p[1])));
    }
  }
  if (oneSplit) {
    const auto f = *m.faces().begin();
    const auto h = *m.fh_range(f).begin();
    m.set_texcoord2D(h, hp::TriMesh::TexCoord2D(7.0f, 7.0f));
  }
  return surface;
}

sg::ref_ptr<hp::TextureSet> smallTextures() {
  auto textures = hp::TextureSet::create();
  textures->color = sg::Image::create(4, 7, 3, sg::PixelType::UInt8);
  textures->normalMap = sg::Image::create(4, 7, 3, sg::PixelType::UInt8);
  textures->color->fileName = "liver_texture.png";
  textures->normalMap->fileName = "liver_normal.png";
  return textures;
}

const sg::Geometry& geometryOf(const sg::Group& root) {
  const auto& haptic = dynamic_cast<const sg::HapticNode&>(*root.children.at(0));
  return dynamic_cast<const sg::Geometry&>(*haptic.children.at(0));
}

}  // namespace

TEST(TexturedGeometry, SplitsAVertexWhoseCornersDisagree) {
  auto plain = hp::toTexturedGeometry(*texturedOctahedron(false));
  auto split = hp::toTexturedGeometry(*texturedOctahedron(true));
  const auto& a = *std::get<sg::ref_ptr<sg::Geometry>>(plain);
  const auto& b = *std::get<sg::ref_ptr<sg::Geometry>>(split);
  EXPECT_EQ(a.vertices.size(), 6u);
  EXPECT_EQ(b.vertices.size(), 7u);
  EXPECT_EQ(a.triangleCount(), 8u);
  EXPECT_EQ(b.texCoords.at(0).size(), b.vertices.size());
  EXPECT_TRUE(b.validate().empty()) << b.validate();
  // The copy sits where the original does.
  int atSeven = 0;
  for (std::size_t i = 0; i < b.vertices.size(); ++i) {
    if (b.texCoords[0][i] == glm::vec2(7.0f)) {
      ++atSeven;
      bool twin = false;
      for (std::size_t j = 0; j < b.vertices.size(); ++j)
        twin |= j != i && b.vertices[j] == b.vertices[i];
      EXPECT_TRUE(twin);
    }
  }
  EXPECT_EQ(atSeven, 1);
}

TEST(TexturedGeometry, RefusesAMeshWithoutTextureCoordinates) {
  auto surface = hp::SurfaceMesh::create();
  auto made = hp::toTexturedGeometry(*surface);
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(made));
  EXPECT_NE(std::get<sg::Diagnostic>(made).message.find("uv stage"), std::string::npos);
}

TEST(TangentFrames, FollowIncreasingUOrthogonalToTheNormal) {
  auto made = hp::toTexturedGeometry(*texturedOctahedron(false));
  auto& g = *std::get<sg::ref_ptr<sg::Geometry>>(made);
  sg::smooth(g);
  hp::computeTangents(g);
  ASSERT_EQ(g.tangents.size(), g.vertices.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const glm::vec3 t(g.tangents[i]);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(t, g.normals[i]), 0.0f, 1e-5f);
    EXPECT_TRUE(g.tangents[i].w == 1.0f || g.tangents[i].w == -1.0f);
  }
  // At the top vertex (0, 0, 1) the normal is +z and u = x: the tangent is +x, v = y gives w +1.
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    if (g.vertices[i] == glm::vec3(0, 0, 1)) {
      EXPECT_GT(g.tangents[i].x, 0.99f);
      EXPECT_EQ(g.tangents[i].w, 1.0f);
    }
  }
}

TEST(LiverScene, BuildsTheGraphWithThePapersState) {
  hp::LiverSceneOptions options;
  options.material = sg::tissueMaterial(sg::findTissuePreset("F3")->youngsModulusKPa);
  auto built = hp::buildLiverScene(*texturedOctahedron(true), *smallTextures(), options);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<sg::Group>>(built));
  const auto& root = *std::get<sg::ref_ptr<sg::Group>>(built);
  const auto& haptic = dynamic_cast<const sg::HapticNode&>(*root.children.at(0));
  EXPECT_DOUBLE_EQ(haptic.material.youngsModulusKPa, 10.0);
  const auto& g = geometryOf(root);
  EXPECT_EQ(g.normals.size(), g.vertices.size());
  EXPECT_EQ(g.tangents.size(), g.vertices.size());
  // Normals welded by position: the split vertex and its twin point the same way.
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    for (std::size_t j = 0; j < g.vertices.size(); ++j) {
      if (g.vertices[i] == g.vertices[j]) {
        EXPECT_EQ(g.normals[i], g.normals[j]);
      }
    }
    EXPECT_GT(glm::dot(g.normals[i], g.vertices[i]), 0.5f) << "outward";
  }
  ASSERT_TRUE(g.stateSet);
  const auto& state = *g.stateSet;
  using N = hp::LiverSceneNames;
  EXPECT_EQ(state.program.name, N::kProgram);
  ASSERT_EQ(state.program.shaders.size(), 2u);
  EXPECT_EQ(state.textures.size(), 2u);
  EXPECT_EQ(state.textures.at(0).image->fileName, "liver_texture.png");
  EXPECT_EQ(state.textures.at(1).image->fileName, "liver_normal.png");
  EXPECT_EQ(state.textures.at(0).wrapS, sg::Wrap::Repeat);
  const auto uniform = [&](const char* name) {
    return std::get<float>(state.findUniform(name)->value);
  };
  EXPECT_FLOAT_EQ(uniform(N::kFresnel), 0.09f);
  EXPECT_FLOAT_EQ(uniform(N::kRoughness), 0.03f);
  EXPECT_FLOAT_EQ(uniform(N::kDiffuseFraction), 0.25f);
  EXPECT_EQ(std::get<int>(state.findUniform(N::kNormalMap)->value), 1);
}

TEST(LiverScene, CullsTheBackFacesOfAClosedOutwardSurfaceOnly) {
  const auto cullingOf = [](const hp::SurfaceMesh& mesh) {
    auto built = hp::buildLiverScene(mesh, *smallTextures(), {});
    return geometryOf(*std::get<sg::ref_ptr<sg::Group>>(built)).stateSet->faceCulling;
  };
  auto closed = texturedOctahedron(false);
  EXPECT_EQ(cullingOf(*closed), sg::FaceCulling::Back);

  // One triangle missing: the inside shows through the hole, so both sides are drawn.
  auto open = texturedOctahedron(false);
  open->mesh.delete_face(*open->mesh.faces().begin(), false);
  open->mesh.garbage_collection();
  EXPECT_FALSE(cullingOf(*open).has_value());

  // Wound inward (every triangle reversed): culling the back would show the inside only.
  auto inward = hp::SurfaceMesh::create();
  auto& m = inward->mesh;
  m.request_halfedge_texcoords2D();
  std::vector<hp::TriMesh::VertexHandle> v;
  for (auto vh : closed->mesh.vertices())
    v.push_back(m.add_vertex(closed->mesh.point(vh)));
  for (auto f : closed->mesh.faces()) {
    std::vector<hp::TriMesh::VertexHandle> corners;
    for (auto fv : closed->mesh.fv_range(f))
      corners.insert(corners.begin(), v[std::size_t(fv.idx())]);
    m.add_face(corners);
  }
  for (auto f : m.faces())
    for (auto h : m.fh_range(f)) {
      const auto& p = m.point(m.to_vertex_handle(h));
      m.set_texcoord2D(h, hp::TriMesh::TexCoord2D(float(p[0]), float(p[1])));
    }
  EXPECT_FALSE(cullingOf(*inward).has_value());
}

TEST(LiverScene, RefusesMissingTextures) {
  auto textures = smallTextures();
  textures->normalMap = nullptr;
  auto built = hp::buildLiverScene(*texturedOctahedron(false), *textures, {});
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(built));
  EXPECT_NE(std::get<sg::Diagnostic>(built).message.find("normal map"), std::string::npos);
}

TEST(TissuePresets, ByStageAndByMeasurement) {
  EXPECT_DOUBLE_EQ(sg::findTissuePreset("f0")->youngsModulusKPa, 5.0);
  EXPECT_DOUBLE_EQ(sg::findTissuePreset("healthy")->youngsModulusKPa, 5.0);
  EXPECT_DOUBLE_EQ(sg::findTissuePreset("F2")->youngsModulusKPa, 7.5);
  EXPECT_DOUBLE_EQ(sg::findTissuePreset("cirrhosis")->youngsModulusKPa, 13.0);
  EXPECT_DOUBLE_EQ(sg::findTissuePreset("F4+")->youngsModulusKPa, 25.0);
  EXPECT_FALSE(sg::findTissuePreset("F9"));
  EXPECT_DOUBLE_EQ(sg::youngsModulusFromShearKPa(2.0), 6.0);
}
