#pragma once

#include <string>
#include <variant>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/texture/TextureSet.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/TissueMaterial.h"

namespace hes::pipeline {

// The paper's look (Table 1) and the tissue under the haptic node.
struct LiverSceneOptions {
  sg::TissueMaterial material;
  float fresnel = 0.09f;          // f_lambda, reflectance at normal incidence
  float roughness = 0.03f;        // m, Beckmann
  float diffuseFraction = 0.25f;  // k
  float ambient = 0.08f;          // the ambient term of equation (15), as a grey level
};

// Uniform and shader names the scene gives the viewer's Cook-Torrance program.
struct LiverSceneNames {
  static constexpr const char* kProgram = "cook_torrance";
  static constexpr const char* kVertexShader = "cook_torrance.vert";
  static constexpr const char* kFragmentShader = "cook_torrance.frag";
  static constexpr const char* kFresnel = "fresnel";
  static constexpr const char* kRoughness = "roughness";
  static constexpr const char* kDiffuseFraction = "diffuseFraction";
  static constexpr const char* kAmbient = "ambient";
  static constexpr const char* kColorMap = "colorMap";    // texture unit 0
  static constexpr const char* kNormalMap = "normalMap";  // texture unit 1
};

// Group > HapticNode (the material) > Geometry: the textured mesh with smooth normals
// (sg::SmoothingVisitor), tangents for the normal map, and a state set naming the program, both
// textures (wrap repeat: the uv stage's coordinates run past a tile's edges) and the uniforms.
std::variant<sg::ref_ptr<sg::Group>, sg::Diagnostic> buildLiverScene(
    const SurfaceMesh& mesh, const TextureSet& textures, const LiverSceneOptions& options);

}  // namespace hes::pipeline
