#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/io/ReadResult.h"
#include "sg/nodes/Geometry.h"

namespace ply_test {

// Builds PLY files byte by byte in any of the three encodings, so tests state exactly what the
// reader is given (header lines, then values typed as the header declares them).
class PlyTestFile {
 public:
  // "ascii", "binary_little_endian" or "binary_big_endian".
  explicit PlyTestFile(std::string format);

  PlyTestFile& header(const std::string& line);
  // One value in the body, encoded as the PLY type `type` (any spelling, e.g. "uchar", "int16").
  PlyTestFile& value(const std::string& type, double v);
  PlyTestFile& values(const std::string& type, const std::vector<double>& vs);
  // Ends a record: a line break in ASCII, nothing in binary.
  PlyTestFile& end();

  bool ascii() const { return format_ == "ascii"; }
  std::string bytes() const;
  std::size_t headerSize() const;

 private:
  std::string format_;
  std::vector<std::string> header_;
  std::string body_;
};

// The 8 corners of the unit cube and its 6 faces as quads, outward winding.
extern const std::vector<std::vector<double>> kCubeCorners;
extern const std::vector<std::vector<int>> kCubeQuads;

// A cube: "element vertex 8" with x y z of `coordinateType`, "element face 6" with
// "property list <countType> <indexType> vertex_indices".
PlyTestFile cube(const std::string& format, const std::string& coordinateType = "float",
                 const std::string& countType = "uchar", const std::string& indexType = "int");

// The geometry a successful read produced (fails the test otherwise).
sg::ref_ptr<sg::Geometry> geometryOf(const sg::NodeResult& result);

}  // namespace ply_test
