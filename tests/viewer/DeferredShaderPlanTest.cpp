// Planning deferred shading from GLSL alone (no GL): which programs can be shaded from a
// visibility buffer, and the resolve shader made from the fragment shader.
#include <gtest/gtest.h>

#include <string>

#include "render/DeferredShaderPlan.h"
#include "render/ShaderLibrary.h"

namespace {

using hes::render::DeferredVarying;
using hes::render::planDeferredShading;

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
out vec3 eyePosition;   // smooth
flat out vec4 tint;
noperspective out vec2 screen;
out float unused;
/* out vec3 commented; */
void main() {
  eyePosition = position;
  tint = vec4(1.0);
  screen = position.xy;
  unused = 0.0;
  gl_Position = vec4(position, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 330 core
#extension GL_ARB_shading_language_420pack : enable
in vec3 eyePosition;
flat in vec4 tint;
noperspective in vec2 screen;
// in vec3 notAnInput;
out vec4 color;
float helper(in vec3 p) { return p.x; }
void main() {
  color = tint * helper(eyePosition) * (gl_FrontFacing ? 1.0 : 0.5) + vec4(screen, 0.0, 0.0);
}
)";

TEST(DeferredShaderPlan, ReadsTheInputsTheirTypesAndInterpolation) {
  std::string why;
  auto plan = planDeferredShading(kVertex, kFragment, &why);
  ASSERT_TRUE(plan) << why;
  ASSERT_EQ(plan->varyings.size(), 3u);
  EXPECT_EQ(plan->varyings[0].name, "eyePosition");
  EXPECT_EQ(plan->varyings[0].components, 3);
  EXPECT_EQ(plan->varyings[0].interpolation, DeferredVarying::Interpolation::Smooth);
  EXPECT_EQ(plan->varyings[1].name, "tint");
  EXPECT_EQ(plan->varyings[1].interpolation, DeferredVarying::Interpolation::Flat);
  EXPECT_EQ(plan->varyings[2].interpolation, DeferredVarying::Interpolation::NoPerspective);
  EXPECT_EQ(plan->stride(), 4);
  // Each input padded to a vec4 after the clip position.
  const std::vector<std::string> expected{"gl_Position", "eyePosition", "gl_SkipComponents1",
                                          "tint",        "screen",      "gl_SkipComponents2"};
  EXPECT_EQ(plan->captureNames, expected);
}

TEST(DeferredShaderPlan, ResolveShaderFetchesItsInputsAndKeepsTheRest) {
  auto plan = planDeferredShading(kVertex, kFragment);
  ASSERT_TRUE(plan);
  const std::string& r = plan->resolveFragment;
  EXPECT_EQ(r.rfind("#version 330 core\n#extension GL_ARB_shading_language_420pack : enable\n", 0),
            0u)
      << "the directives stay first";
  EXPECT_EQ(r.find("in vec3 eyePosition;"), std::string::npos);
  EXPECT_NE(r.find("vec3 eyePosition;"), std::string::npos);
  EXPECT_NE(r.find("// in vec3 notAnInput;"), std::string::npos) << "comments are left alone";
  EXPECT_NE(r.find("float helper(in vec3 p)"), std::string::npos);
  EXPECT_EQ(r.find("gl_FrontFacing"), std::string::npos);
  EXPECT_NE(r.find("hes_FrontFacing ? 1.0 : 0.5"), std::string::npos);
  EXPECT_NE(r.find("void hes_shadeMain()"), std::string::npos);
  EXPECT_NE(r.find("hes_fetchInputs();\n  hes_shadeMain();"), std::string::npos);
  // Flat inputs come from the provoking (last) vertex, others from the barycentrics.
  EXPECT_NE(r.find("tint = texelFetch(hes_DeferredVertices, hes_v2 + 2);"), std::string::npos);
  EXPECT_NE(r.find("eyePosition = (hes_b.x *"), std::string::npos);
  EXPECT_NE(r.find("screen = (hes_s.x *"), std::string::npos);
  for (const char* uniform :
       {hes::render::DeferredUniform::kIds, hes::render::DeferredUniform::kIndices,
        hes::render::DeferredUniform::kVertices, hes::render::DeferredUniform::kStride,
        hes::render::DeferredUniform::kOrigin, hes::render::DeferredUniform::kSize,
        hes::render::DeferredUniform::kIdOrigin, hes::render::DeferredUniform::kTriangles})
    EXPECT_NE(r.find(std::string(uniform) + ";"), std::string::npos) << uniform;
}

TEST(DeferredShaderPlan, RefusesWhatAResolvePassCannotReproduce) {
  const auto why = [](const std::string& vertex, const std::string& fragment) {
    std::string reason;
    EXPECT_FALSE(planDeferredShading(vertex, fragment, &reason)) << fragment;
    return reason;
  };
  const std::string vs = kVertex;
  const std::string head = "#version 330 core\nin vec3 eyePosition;\nout vec4 c;\n";
  EXPECT_NE(why(vs, head + "void main() { c = vec4(eyePosition, 1); gl_FragDepth = 0.5; }")
                .find("gl_FragDepth"),
            std::string::npos);
  EXPECT_NE(
      why(vs, head + "void main() { c = vec4(float(gl_PrimitiveID)); }").find("gl_PrimitiveID"),
      std::string::npos);
  EXPECT_NE(why(vs, "#version 330 core\nin mat3 frame;\nout vec4 c;\nvoid main() { c = vec4(1); }")
                .find("frame"),
            std::string::npos);
  EXPECT_NE(
      why(vs, "#version 330 core\nin vec3 missing;\nout vec4 c;\nvoid main() { c = vec4(1); }")
          .find("'missing'"),
      std::string::npos);
  EXPECT_NE(
      why(vs,
          "#version 330 core\nin vec4 eyePosition;\nout vec4 c;\nvoid main() { c = eyePosition; }")
          .find("same type"),
      std::string::npos);
  EXPECT_NE(why(vs, "#version 150\nin vec3 eyePosition;\nout vec4 c;\nvoid main() { c = vec4(1); }")
                .find("3.30"),
            std::string::npos);
  EXPECT_NE(why(vs, head + "void shade() { c = vec4(eyePosition, 1); }").find("main"),
            std::string::npos);
}

TEST(DeferredShaderPlan, TheShippedProgramsArePlanned) {
  hes::render::ShaderLibrary library;
  for (const char* name : {"default", "cook_torrance", "slice"}) {
    std::string error;
    auto vertex = library.load(std::string(name) + ".vert", error);
    auto fragment = library.load(std::string(name) + ".frag", error);
    ASSERT_TRUE(vertex && fragment) << error;
    std::string why;
    EXPECT_TRUE(planDeferredShading(*vertex, *fragment, &why)) << name << ": " << why;
  }
}

}  // namespace
