#include "LiverScene.h"

#include "TangentFrames.h"
#include "TexturedGeometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace hes::pipeline {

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
