#pragma once

namespace hes::render {

// The vertex attribute locations every HES shader declares with layout(location = N). A geometry
// without an array for one of them gets a constant value instead (normal (0,0,1), colour white,
// texture coordinates (0,0)); hes_AttributeMask tells the shader which arrays are real.
struct AttributeLocation {
  static constexpr unsigned kPosition = 0;
  static constexpr unsigned kNormal = 1;
  static constexpr unsigned kTexCoord0 = 2;
  static constexpr unsigned kTangent = 3;
  static constexpr unsigned kColor = 4;
  static constexpr unsigned kTexCoord1 = 5;
  static constexpr unsigned kCount = 6;
};

// Uniforms the renderer sets on every program that declares them (all optional). Matrices are
// float; "view" is eye space (camera at the origin looking down -z).
struct BuiltinUniform {
  static constexpr const char* kModelMatrix = "hes_ModelMatrix";            // mat4, local -> world
  static constexpr const char* kViewMatrix = "hes_ViewMatrix";              // mat4, world -> eye
  static constexpr const char* kProjectionMatrix = "hes_ProjectionMatrix";  // mat4
  static constexpr const char* kModelViewMatrix = "hes_ModelViewMatrix";    // mat4
  static constexpr const char* kModelViewProjectionMatrix = "hes_ModelViewProjectionMatrix";
  static constexpr const char* kNormalMatrix = "hes_NormalMatrix";    // mat3, local -> eye normals
  static constexpr const char* kAttributeMask = "hes_AttributeMask";  // int, bit per location
  static constexpr const char* kTextureMask = "hes_TextureMask";      // int, bit per bound unit
  static constexpr const char* kSceneCenter = "hes_SceneCenter";      // vec3, world bound centre
  static constexpr const char* kSceneRadius = "hes_SceneRadius";      // float, world bound radius
  static constexpr const char* kViewportSize = "hes_ViewportSize";    // vec2, pixels
  // The comparison toggles of RenderSettings (int, 1 on, 0 off): a shader with a specular term
  // or a normal map drops it when told 0. Defaults in GLSL should be 1 (`uniform int
  // hes_SpecularEnabled = 1;`) so that a program used without the renderer shows everything.
  static constexpr const char* kSpecularEnabled = "hes_SpecularEnabled";    // int, .specular
  static constexpr const char* kNormalMapEnabled = "hes_NormalMapEnabled";  // int, .normalMap
  // RenderSettings::indentation, the haptic tip's dimple, in eye space: where the tip touches,
  // the direction it pushes (unit), how deep (0: none) and the tip's radius (scene units).
  static constexpr const char* kIndentCenter = "hes_IndentCenter";        // vec3
  static constexpr const char* kIndentDirection = "hes_IndentDirection";  // vec3
  static constexpr const char* kIndentDepth = "hes_IndentDepth";          // float
  static constexpr const char* kIndentTipRadius = "hes_IndentTipRadius";  // float
};

}  // namespace hes::render
