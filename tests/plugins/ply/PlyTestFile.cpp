#include "PlyTestFile.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace ply_test {

namespace {

std::string canonical(const std::string& type) {
  if (type == "int8") return "char";
  if (type == "uint8") return "uchar";
  if (type == "int16") return "short";
  if (type == "uint16") return "ushort";
  if (type == "int32") return "int";
  if (type == "uint32") return "uint";
  if (type == "float32") return "float";
  if (type == "float64") return "double";
  return type;
}

void appendBits(std::string& out, std::uint64_t bits, int size, bool bigEndian) {
  for (int i = 0; i < size; ++i) {
    const int shift = 8 * (bigEndian ? size - 1 - i : i);
    out += char((bits >> shift) & 0xffu);
  }
}

}  // namespace

const std::vector<std::vector<double>> kCubeCorners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                       {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::vector<int>> kCubeQuads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                  {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

PlyTestFile::PlyTestFile(std::string format) : format_(std::move(format)) {}

PlyTestFile& PlyTestFile::header(const std::string& line) {
  header_.push_back(line);
  return *this;
}

PlyTestFile& PlyTestFile::value(const std::string& type, double v) {
  const std::string t = canonical(type);
  if (ascii()) {
    char text[64];
    if (t == "float" || t == "double")
      std::snprintf(text, sizeof text, "%.17g ", v);
    else
      std::snprintf(text, sizeof text, "%lld ", static_cast<long long>(v));
    body_ += text;
    return *this;
  }
  const bool big = format_ == "binary_big_endian";
  if (t == "char" || t == "uchar")
    appendBits(body_, std::uint64_t(std::int64_t(v)), 1, big);
  else if (t == "short" || t == "ushort")
    appendBits(body_, std::uint64_t(std::int64_t(v)), 2, big);
  else if (t == "int" || t == "uint")
    appendBits(body_, std::uint64_t(std::int64_t(v)), 4, big);
  else if (t == "float")
    appendBits(body_, std::bit_cast<std::uint32_t>(float(v)), 4, big);
  else if (t == "double")
    appendBits(body_, std::bit_cast<std::uint64_t>(v), 8, big);
  else
    throw std::invalid_argument("PlyTestFile: unknown type " + type);
  return *this;
}

PlyTestFile& PlyTestFile::values(const std::string& type, const std::vector<double>& vs) {
  for (double v : vs)
    value(type, v);
  return *this;
}

PlyTestFile& PlyTestFile::end() {
  if (ascii() && !body_.empty() && body_.back() == ' ') body_.back() = '\n';
  return *this;
}

std::string PlyTestFile::bytes() const {
  std::string out = "ply\nformat " + format_ + " 1.0\n";
  for (const auto& line : header_)
    out += line + "\n";
  out += "end_header\n";
  return out + body_;
}

std::size_t PlyTestFile::headerSize() const {
  return bytes().size() - body_.size();
}

PlyTestFile cube(const std::string& format, const std::string& coordinateType,
                 const std::string& countType, const std::string& indexType) {
  PlyTestFile file(format);
  file.header("comment a unit cube")
      .header("element vertex 8")
      .header("property " + coordinateType + " x")
      .header("property " + coordinateType + " y")
      .header("property " + coordinateType + " z")
      .header("element face 6")
      .header("property list " + countType + " " + indexType + " vertex_indices");
  for (const auto& corner : kCubeCorners)
    file.values(coordinateType, corner).end();
  for (const auto& quad : kCubeQuads) {
    file.value(countType, 4);
    for (int index : quad)
      file.value(indexType, index);
    file.end();
  }
  return file;
}

sg::ref_ptr<sg::Geometry> geometryOf(const sg::NodeResult& result) {
  EXPECT_TRUE(result.ok()) << result.message();
  if (!result.ok()) return {};
  auto geometry = result.object().cast<sg::Geometry>();
  EXPECT_TRUE(geometry) << "the reader did not return a Geometry";
  return geometry;
}

}  // namespace ply_test
