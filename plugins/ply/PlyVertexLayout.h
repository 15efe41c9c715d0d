#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "PlyHeader.h"

namespace hes::ply {

// What each property of the vertex element feeds, under the names PLY writers commonly use.
enum class VertexRole : std::uint8_t {
  None,
  X,
  Y,
  Z,
  NX,
  NY,
  NZ,
  Red,
  Green,
  Blue,
  Alpha,
  S,
  T,
  Count
};

class PlyVertexLayout {
 public:
  // The layout of `element`, or why it cannot be read (no scalar x, y and z). Attributes are
  // taken only when complete: all of nx/ny/nz, all three colour channels, both texture axes.
  static std::variant<PlyVertexLayout, std::string> analyse(const PlyElement& element);

  std::vector<VertexRole> roles;  // one per property
  std::vector<double> divisors;   // of the stored value: 255 for uchar colours, else 1
  bool hasNormals = false;
  bool hasColors = false;
  bool hasAlpha = false;
  bool hasTexCoords = false;
};

}  // namespace hes::ply
