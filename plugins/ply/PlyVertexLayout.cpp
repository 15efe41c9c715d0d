#include "PlyVertexLayout.h"

#include <array>
#include <string_view>

namespace hes::ply {

namespace {

int scalar(const PlyElement& element, std::string_view name) {
  const int i = element.find(name);
  return i >= 0 && !element.properties[std::size_t(i)].isList ? i : -1;
}

}  // namespace

std::variant<PlyVertexLayout, std::string> PlyVertexLayout::analyse(const PlyElement& element) {
  PlyVertexLayout layout;
  layout.roles.assign(element.properties.size(), VertexRole::None);
  layout.divisors.assign(element.properties.size(), 1.0);
  auto assign = [&](int index, VertexRole role) { layout.roles[std::size_t(index)] = role; };

  const int x = scalar(element, "x"), y = scalar(element, "y"), z = scalar(element, "z");
  if (x < 0 || y < 0 || z < 0)
    return std::string("the vertex element has no scalar x, y and z properties");
  assign(x, VertexRole::X);
  assign(y, VertexRole::Y);
  assign(z, VertexRole::Z);

  const int nx = scalar(element, "nx"), ny = scalar(element, "ny"), nz = scalar(element, "nz");
  if (nx >= 0 && ny >= 0 && nz >= 0) {
    assign(nx, VertexRole::NX);
    assign(ny, VertexRole::NY);
    assign(nz, VertexRole::NZ);
    layout.hasNormals = true;
  }

  // red/green/blue is what most writers use; diffuse_* is the older Stanford spelling.
  for (const char* prefix : {"", "diffuse_"}) {
    const std::string p(prefix);
    const int r = scalar(element, p + "red"), g = scalar(element, p + "green"),
              b = scalar(element, p + "blue");
    if (r < 0 || g < 0 || b < 0) continue;
    assign(r, VertexRole::Red);
    assign(g, VertexRole::Green);
    assign(b, VertexRole::Blue);
    int a = scalar(element, p + "alpha");
    if (a < 0) a = scalar(element, "alpha");
    if (a >= 0) {
      assign(a, VertexRole::Alpha);
      layout.hasAlpha = true;
    }
    layout.hasColors = true;
    break;
  }
  if (layout.hasColors)
    for (std::size_t i = 0; i < layout.roles.size(); ++i) {
      const VertexRole role = layout.roles[i];
      const PlyScalarType type = element.properties[i].type;
      const bool channel = role == VertexRole::Red || role == VertexRole::Green ||
                           role == VertexRole::Blue || role == VertexRole::Alpha;
      if (channel && isInteger(type)) layout.divisors[i] = double(maximumOf(type));
    }

  static constexpr std::array<std::array<const char*, 2>, 4> uvNames{
      {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}}};
  for (const auto& [sName, tName] : uvNames) {
    const int s = scalar(element, sName), t = scalar(element, tName);
    if (s < 0 || t < 0) continue;
    assign(s, VertexRole::S);
    assign(t, VertexRole::T);
    layout.hasTexCoords = true;
    break;
  }
  return layout;
}

}  // namespace hes::ply
