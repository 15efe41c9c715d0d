#include "PlyWriter.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>

#include "sg/nodes/Node.h"

namespace hes::ply {

namespace {

std::uint8_t toByte(float channel) {
  if (!(channel > 0.0f)) return 0;  // also NaN
  if (channel >= 1.0f) return 255;
  return std::uint8_t(std::lround(channel * 255.0f));
}

}  // namespace

std::string PlyWriter::header(const PlyMesh& mesh) const {
  std::string h = "ply\nformat ";
  h += encoding_ == Encoding::Ascii                ? "ascii"
       : encoding_ == Encoding::BinaryLittleEndian ? "binary_little_endian"
                                                   : "binary_big_endian";
  h += " 1.0\ncomment written by HES\n";
  h += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (!mesh.normals.empty()) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (!mesh.colors.empty())
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  if (!mesh.texCoords.empty()) h += "property float texture_u\nproperty float texture_v\n";
  if (!mesh.triangles.empty()) {
    h += "element face " + std::to_string(mesh.triangles.size() / 3) + "\n";
    h += "property list uchar int vertex_indices\n";
  }
  return h + "end_header\n";
}

void PlyWriter::appendFloat(std::string& out, float value) const {
  if (encoding_ == Encoding::Ascii) {
    // Shortest text that reads back as the same float, so ASCII files round-trip exactly too.
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, value);
    out.append(text, end);
    out += ' ';
    return;
  }
  appendInt(out, std::bit_cast<std::int32_t>(value));
}

void PlyWriter::appendInt(std::string& out, std::int32_t value) const {
  if (encoding_ == Encoding::Ascii) {
    out += std::to_string(value);
    out += ' ';
    return;
  }
  auto bits = std::bit_cast<std::uint32_t>(value);
  const bool big = encoding_ == Encoding::BinaryBigEndian;
  char bytes[4];
  for (int i = 0; i < 4; ++i)
    bytes[big ? 3 - i : i] = char((bits >> (8 * i)) & 0xffu);
  out.append(bytes, 4);
}

void PlyWriter::appendByte(std::string& out, std::uint8_t value) const {
  if (encoding_ == Encoding::Ascii) {
    out += std::to_string(value);
    out += ' ';
    return;
  }
  out += char(value);
}

void PlyWriter::endRecord(std::string& out) const {
  if (encoding_ != Encoding::Ascii) return;
  out.back() = '\n';  // replaces the blank after the record's last value
}

std::string PlyWriter::encode(const PlyMesh& mesh, std::string& error) const {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      error = "vertex " + std::to_string(i) + " has a coordinate that is not finite";
      return {};
    }
  }
  std::string out = header(mesh);
  const std::size_t floats = 3 + (mesh.normals.empty() ? 0 : 3) + (mesh.texCoords.empty() ? 0 : 2);
  out.reserve(out.size() + mesh.positions.size() * (floats * 4 + 4) + mesh.triangles.size() * 5);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int a = 0; a < 3; ++a)
      appendFloat(out, mesh.positions[i][a]);
    if (!mesh.normals.empty())
      for (int a = 0; a < 3; ++a)
        appendFloat(out, mesh.normals[i][a]);
    if (!mesh.colors.empty())
      for (int a = 0; a < 4; ++a)
        appendByte(out, toByte(mesh.colors[i][a]));
    if (!mesh.texCoords.empty())
      for (int a = 0; a < 2; ++a)
        appendFloat(out, mesh.texCoords[i][a]);
    endRecord(out);
  }
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    appendByte(out, 3);
    for (int k = 0; k < 3; ++k)
      appendInt(out, std::int32_t(mesh.triangles[t + std::size_t(k)]));
    endRecord(out);
  }
  return out;
}

sg::WriteResult writePly(const sg::Node& node, const std::filesystem::path& file,
                         const sg::Options& options) {
  try {
    auto merged = mergeMesh(node);
    if (auto* why = std::get_if<std::string>(&merged))
      return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), *why));
    PlyWriter::Encoding encoding = PlyWriter::Encoding::BinaryLittleEndian;
    if (options.getBool("ply.ascii", false))
      encoding = PlyWriter::Encoding::Ascii;
    else if (options.getBool("ply.bigEndian", false))
      encoding = PlyWriter::Encoding::BinaryBigEndian;
    std::string error;
    const std::string bytes = PlyWriter(encoding).encode(std::get<PlyMesh>(merged), error);
    if (!error.empty())
      return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), error));
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
      return sg::WriteResult::failure(sg::Diagnostic::inFile(
          file.string(), std::string("cannot open for writing: ") + std::strerror(errno)));
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out)
      return sg::WriteResult::failure(sg::Diagnostic::inFile(
          file.string(), std::string("write failed: ") + std::strerror(errno)));
    return sg::WriteResult::written();
  } catch (const std::bad_alloc&) {
    return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), "out of memory"));
  } catch (const std::exception& e) {
    return sg::WriteResult::failure(
        sg::Diagnostic::inFile(file.string(), std::string("internal error: ") + e.what()));
  }
}

}  // namespace hes::ply
