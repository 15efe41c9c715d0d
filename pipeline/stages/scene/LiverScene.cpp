#include "LiverScene.h"

#include "TangentFrames.h"
#include "TexturedGeometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace hes::pipeline {

namespace {

// Closed (every edge between two triangles) and wound outward (a positive signed volume): then
// the first surface any line of sight meets is a front face, also where the haptic tip dents
// it, and back faces can be culled without a hole showing.
bool closedAndOutward(const TriMesh& mesh) {
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e)) return false;
  double sixVolume = 0.0;
  for (auto f : mesh.faces()) {
    auto v = mesh.cfv_iter(f);
    const auto a = mesh.point(*v), b = mesh.point(*++v), c = mesh.point(*++v);
    sixVolume += OpenMesh::dot(a, OpenMesh::cross(b, c));
  }
  return mesh.n_faces() > 0 && sixVolume > 0.0;
}

}  // namespace

std::variant<sg::ref_ptr<sg::Group>, sg::Diagnostic> buildLiverScene(
    const SurfaceMesh& mesh, const TextureSet& textures, const LiverSceneOptions& options) {
  if (!textures.color || !textures.normalMap || textures.color->empty() ||
      textures.normalMap->empty()) {
    return sg::Diagnostic::inFile("scene", "the texture set needs a colour image and a normal map");
  }
  auto made = toTexturedGeometry(mesh);
  if (auto* error = std::get_if<sg::Diagnostic>(&made)) return *error;
  auto geometry = std::get<sg::ref_ptr<sg::Geometry>>(made);
  geometry->name = "liver";
  sg::smooth(*geometry);
  computeTangents(*geometry);

  using N = LiverSceneNames;
  auto state = sg::StateSet::create();
  state->program.name = N::kProgram;
  state->program.shaders = {{sg::ShaderStage::Vertex, N::kVertexShader, ""},
                            {sg::ShaderStage::Fragment, N::kFragmentShader, ""}};
  sg::Texture color, normal;
  color.image = textures.color;
  normal.image = textures.normalMap;
  state->textures[0] = color;
  state->textures[1] = normal;
  state->setUniform(N::kColorMap, 0);
  state->setUniform(N::kNormalMap, 1);
  state->setUniform(N::kFresnel, options.fresnel);
  state->setUniform(N::kRoughness, options.roughness);
  state->setUniform(N::kDiffuseFraction, options.diffuseFraction);
  state->setUniform(N::kAmbient, glm::vec3(options.ambient));
  // Half the triangles face away: culled, the rasteriser shades half as much (1.8 times the
  // frame rate on llvmpipe). An open surface keeps both sides, its inside seen through the gaps.
  if (closedAndOutward(mesh.mesh)) state->faceCulling = sg::FaceCulling::Back;
  geometry->stateSet = state;

  auto haptic = sg::HapticNode::create();
  haptic->name = "liver tissue";
  haptic->material = options.material;
  haptic->addChild(geometry);
  auto root = sg::Group::create();
  root->name = "HES liver";
  root->addChild(haptic);
  return root;
}

}  // namespace hes::pipeline
