#include "render/DeferredShaderPlan.h"

#include <map>
#include <regex>

namespace hes::render {
namespace {

// The source with comments blanked out (newlines kept), so that declarations in comments are
// not taken for real ones and line structure stays.
std::string withoutComments(std::string_view source) {
  std::string out(source);
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (out[i] == '/' && out[i + 1] == '/') {
      for (; i < out.size() && out[i] != '\n'; ++i)
        out[i] = ' ';
    } else if (out[i] == '/' && out[i + 1] == '*') {
      std::size_t j = i;
      for (; j < out.size() && !(out[j] == '*' && j + 1 < out.size() && out[j + 1] == '/'); ++j)
        if (out[j] != '\n') out[j] = ' ';
      for (std::size_t k = j; k < out.size() && k < j + 2; ++k)
        out[k] = ' ';
      i = j + 1;
    }
  }
  return out;
}

struct Declaration {
  std::size_t line = 0;
  std::string name;
  int components = 0;
  DeferredVarying::Interpolation interpolation = DeferredVarying::Interpolation::Smooth;
};

struct Interface {
  std::vector<Declaration> declarations;  // `in` or `out` float/vecN at global scope
  std::vector<std::string> others;        // other `in`/`out` declarations, as written
};

// The global `qualifier` (in or out) declarations of a comment-free source, line by line.
Interface interfaceOf(const std::string& source, const char* qualifier) {
  static const std::regex kDeclaration(
      R"(^\s*(?:layout\s*\([^)]*\)\s*)?((?:(?:smooth|flat|noperspective|centroid)\s+)*))"
      R"((in|out)\s+(?:(?:highp|mediump|lowp)\s+)?(float|vec2|vec3|vec4)\s+(\w+)\s*;\s*$)");
  static const std::regex kAnyInOut(
      R"(^\s*(?:layout\s*\([^)]*\)\s*)?(?:(?:smooth|flat|noperspective|centroid)\s+)*(in|out)\s)");
  Interface out;
  int depth = 0;
  std::size_t start = 0, lineNumber = 0;
  while (start <= source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string::npos) end = source.size();
    const std::string line = source.substr(start, end - start);
    std::smatch m;
    if (depth == 0 && std::regex_search(line, m, kDeclaration) && m[2] == qualifier) {
      Declaration d;
      d.line = lineNumber;
      d.name = m[4];
      const std::string type = m[3];
      d.components = type == "float" ? 1 : type[3] - '0';
      const std::string qualifiers = m[1];
      if (qualifiers.find("flat") != std::string::npos)
        d.interpolation = DeferredVarying::Interpolation::Flat;
      else if (qualifiers.find("noperspective") != std::string::npos)
        d.interpolation = DeferredVarying::Interpolation::NoPerspective;
      out.declarations.push_back(d);
    } else if (depth == 0 && std::regex_search(line, m, kAnyInOut) && m[1] == qualifier) {
      out.others.push_back(line);
    }
    for (char c : line)
      depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    start = end + 1;
    ++lineNumber;
  }
  return out;
}

bool uses(const std::string& source, const char* word) {
  return std::regex_search(source, std::regex(std::string("\\b") + word + "\\b"));
}

// Declarations the resolve shader adds after #version and #extension lines.
constexpr const char* kPrologue = R"(
uniform usampler2D hes_DeferredIds;
uniform usamplerBuffer hes_DeferredIndices;
uniform samplerBuffer hes_DeferredVertices;
uniform int hes_DeferredStride;
uniform ivec2 hes_DeferredOrigin;
uniform vec2 hes_DeferredViewport;
uniform ivec2 hes_DeferredIdOrigin;
uniform uint hes_DeferredTriangles;
bool hes_FrontFacing = true;
)";

}  // namespace

const char* const kDeferredResolveVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
)";

// The triangle pass draws a mesh's triangles unindexed, the index buffer read as a vertex
// attribute and each vertex fetching its captured clip position at that index, so that gl_VertexID
// / 3 is the triangle: gl_PrimitiveID costs llvmpipe a primitive-assembly stage that copies every
// triangle's vertices (a third of the pass's time on the liver).
const char* const kDeferredIdVertex = R"(#version 330 core
layout(location = 0) in uint hes_Index;
uniform samplerBuffer hes_Vertices;
uniform int hes_Stride;
flat out uint hes_Triangle;
void main() {
  gl_Position = texelFetch(hes_Vertices, int(hes_Index) * hes_Stride);
  hes_Triangle = uint(gl_VertexID / 3) + 1u;
}
)";

const char* const kDeferredIdFragment = R"(#version 330 core
flat in uint hes_Triangle;
out uint hes_Id;
void main() { hes_Id = hes_Triangle; }
)";

std::optional<DeferredShaderPlan> planDeferredShading(std::string_view vertexSource,
                                                      std::string_view fragmentSource,
                                                      std::string* whyNot) {
  const auto refuse = [whyNot](std::string why) -> std::optional<DeferredShaderPlan> {
    if (whyNot) *whyNot = std::move(why);
    return std::nullopt;
  };
  const std::string vs = withoutComments(vertexSource);
  const std::string fs = withoutComments(fragmentSource);
  if (!std::regex_search(fs, std::regex(R"(^\s*#version\s+(3[3-9]0|4[0-6]0))")))
    return refuse("the fragment shader is not GLSL 3.30 or later");
  for (const char* unknown :
       {"gl_FragDepth", "gl_PrimitiveID", "gl_SampleID", "gl_SamplePosition", "gl_SampleMaskIn",
        "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset", "gl_Layer",
        "gl_ViewportIndex", "gl_ClipDistance", "gl_PointCoord"})
    if (uses(fs, unknown)) return refuse(std::string("the fragment shader uses ") + unknown);

  const Interface inputs = interfaceOf(fs, "in");
  if (!inputs.others.empty())
    return refuse("input '" + inputs.others.front() + "' is not a vector");
  const Interface outputs = interfaceOf(vs, "out");
  std::map<std::string, const Declaration*> written;
  for (const Declaration& d : outputs.declarations)
    written[d.name] = &d;

  DeferredShaderPlan plan;
  plan.captureNames.push_back("gl_Position");
  for (const Declaration& d : inputs.declarations) {
    auto it = written.find(d.name);
    if (it == written.end() || it->second->components != d.components)
      return refuse("input '" + d.name + "' is not written by the vertex shader as the same type");
    plan.varyings.push_back({d.name, d.components, d.interpolation});
    plan.captureNames.push_back(d.name);
    if (d.components < 4)
      plan.captureNames.push_back("gl_SkipComponents" + std::to_string(4 - d.components));
  }

  // The rewritten fragment shader, built line by line from the original (comments and all, so
  // that compile errors point where they would have).
  std::vector<std::string> lines;
  {
    std::size_t start = 0;
    const std::string original(fragmentSource);
    while (start <= original.size()) {
      std::size_t end = original.find('\n', start);
      if (end == std::string::npos) end = original.size();
      lines.push_back(original.substr(start, end - start));
      start = end + 1;
    }
  }
  static const char* kTypes[] = {"", "float", "vec2", "vec3", "vec4"};
  for (const Declaration& d : inputs.declarations)
    lines[d.line] = std::string(kTypes[d.components]) + " " + d.name + ";";
  // After #version and the #extension lines that must come before any declaration.
  const std::vector<std::string> stripped = [&] {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= fs.size()) {
      std::size_t end = fs.find('\n', start);
      if (end == std::string::npos) end = fs.size();
      out.push_back(fs.substr(start, end - start));
      start = end + 1;
    }
    return out;
  }();
  std::size_t prologueAt = 0;
  for (std::size_t i = 0; i < stripped.size(); ++i) {
    const std::string& line = stripped[i];
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line.compare(first, 8, "#version") == 0 || line.compare(first, 10, "#extension") == 0)
      prologueAt = i + 1;
    else
      break;
  }
  std::string body;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == prologueAt) body += kPrologue;
    body += lines[i];
    if (i + 1 < lines.size()) body += '\n';
  }
  if (prologueAt >= lines.size()) body += kPrologue;
  body = std::regex_replace(body, std::regex(R"(\bgl_FrontFacing\b)"), "hes_FrontFacing");
  const std::regex kMain(R"(\bvoid\s+main\s*\(\s*(void)?\s*\))");
  if (!std::regex_search(body, kMain)) return refuse("the fragment shader has no main()");
  body = std::regex_replace(body, kMain, "void hes_shadeMain()");

  // The prologue's work: the pixel's triangle, its three captured vertices, and the inputs
  // interpolated there. Barycentrics come from the clip coordinates in homogeneous 2D (Olano
  // and Greer), right for vertices behind the eye too; the helper pixels of a 2x2 quad that lie
  // off the model read triangle 0 (their id is none, another mesh's or a stale one), so that
  // derivatives stay finite.
  std::string fetch = R"(
void hes_fetchInputs() {
  ivec2 hes_pixel = ivec2(gl_FragCoord.xy) - hes_DeferredIdOrigin;
  uint hes_id = texelFetch(hes_DeferredIds, hes_pixel, 0).r;
  int hes_t = hes_id == 0u || hes_id > hes_DeferredTriangles ? 0 : int(hes_id - 1u) * 3;
  int hes_v0 = int(texelFetch(hes_DeferredIndices, hes_t).r) * hes_DeferredStride;
  int hes_v1 = int(texelFetch(hes_DeferredIndices, hes_t + 1).r) * hes_DeferredStride;
  int hes_v2 = int(texelFetch(hes_DeferredIndices, hes_t + 2).r) * hes_DeferredStride;
  vec4 hes_c0 = texelFetch(hes_DeferredVertices, hes_v0);
  vec4 hes_c1 = texelFetch(hes_DeferredVertices, hes_v1);
  vec4 hes_c2 = texelFetch(hes_DeferredVertices, hes_v2);
  mat3 hes_m = mat3(hes_c0.xyw, hes_c1.xyw, hes_c2.xyw);
  float hes_det = determinant(hes_m);
  hes_FrontFacing = hes_det > 0.0;
  vec2 hes_ndc = (gl_FragCoord.xy - vec2(hes_DeferredOrigin)) / hes_DeferredViewport * 2.0 - 1.0;
  vec3 hes_b = abs(hes_det) > 1e-30 ? inverse(hes_m) * vec3(hes_ndc, 1.0) : vec3(1.0, 0.0, 0.0);
  hes_b /= (hes_b.x + hes_b.y + hes_b.z);
  vec3 hes_s = hes_b * vec3(hes_c0.w, hes_c1.w, hes_c2.w);
  hes_s /= (hes_s.x + hes_s.y + hes_s.z);
)";
  static const char* kSwizzles[] = {"", ".x", ".xy", ".xyz", ""};
  for (std::size_t k = 0; k < plan.varyings.size(); ++k) {
    const DeferredVarying& v = plan.varyings[k];
    const std::string at = std::to_string(k + 1);
    const auto vertex = [&](int i) {
      return "texelFetch(hes_DeferredVertices, hes_v" + std::to_string(i) + " + " + at + ")";
    };
    std::string value;
    if (v.interpolation == DeferredVarying::Interpolation::Flat) {
      value = vertex(2);  // the provoking vertex: the last, OpenGL's default
    } else {
      const char* w = v.interpolation == DeferredVarying::Interpolation::Smooth ? "hes_b" : "hes_s";
      value = "(" + std::string(w) + ".x * " + vertex(0) + " + " + w + ".y * " + vertex(1) + " + " +
              w + ".z * " + vertex(2) + ")";
    }
    fetch += "  " + v.name + " = " + value + kSwizzles[v.components] + ";\n";
  }
  fetch += "}\n\nvoid main() {\n  hes_fetchInputs();\n  hes_shadeMain();\n}\n";
  plan.resolveFragment = body + "\n" + fetch;
  return plan;
}

}  // namespace hes::render
