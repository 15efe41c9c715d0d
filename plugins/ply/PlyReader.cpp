#include "PlyReader.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <new>
#include <numbers>

#include "PlyAsciiCursor.h"
#include "PlyBinaryCursor.h"
#include "PlyVertexLayout.h"
#include "sg/nodes/Geometry.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace hes::ply {

namespace {

// double -> float without the undefined behaviour of converting a finite value beyond FLT_MAX.
float toFloat(double value) {
  if (value > FLT_MAX) return std::numeric_limits<float>::infinity();
  if (value < -FLT_MAX) return -std::numeric_limits<float>::infinity();
  return float(value);
}

const char* axisName(VertexRole role) {
  return role == VertexRole::X ? "x" : role == VertexRole::Y ? "y" : "z";
}

std::string number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

PlyReader::PlyReader(std::string_view bytes, std::string fileName, const sg::Options& options)
    : bytes_(bytes), file_(std::move(fileName)), options_(options) {}

PlyReader::~PlyReader() = default;

sg::Diagnostic PlyReader::failed(std::string_view element, std::uint64_t record) const {
  sg::Diagnostic d = cursor_->failure();
  d.message = std::string(element) + " " + std::to_string(record) + ": " + d.message;
  return d;
}

std::optional<sg::Diagnostic> PlyReader::checkCounts() const {
  // Lists count only their length here: their items are checked as each list is read.
  const std::uint64_t available = cursor_->remainingBytes();
  std::uint64_t used = 0;
  for (const PlyElement& element : header_.elements) {
    std::uint64_t record = 0;
    for (const PlyProperty& property : element.properties)
      record += cursor_->minimumBytes(property.isList ? property.countType : property.type);
    if (record == 0) continue;
    if (element.count > (available - used) / record)
      return sg::Diagnostic::at(
          file_, element.line, element.countColumn,
          "element '" + element.name + "' declares " + std::to_string(element.count) +
              " records of at least " + std::to_string(record) + " bytes, but only " +
              std::to_string(available - used) + " bytes of data are left for it");
    used += element.count * record;
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> PlyReader::skipList(const PlyProperty& property,
                                                  std::string_view element, std::uint64_t record) {
  std::int64_t count = 0;
  if (!cursor_->readInteger(property.countType, count)) return failed(element, record);
  const std::string where = std::string(element) + " " + std::to_string(record) + ": ";
  if (count < 0) return cursor_->at(where + "negative list length " + std::to_string(count));
  if (std::uint64_t(count) > cursor_->capacityFor(property.type))
    return cursor_->at(where + "list '" + property.name + "' of " + std::to_string(count) +
                       " items runs past the end of the data");
  for (std::int64_t i = 0; i < count; ++i)
    if (!cursor_->skip(property.type)) return failed(element, record);
  return std::nullopt;
}

std::optional<sg::Diagnostic> PlyReader::readVertices(const PlyElement& element) {
  if (element.count == 0) return std::nullopt;
  auto analysed = PlyVertexLayout::analyse(element);
  if (auto* why = std::get_if<std::string>(&analysed))
    return sg::Diagnostic::at(file_, element.line, 1, *why);
  const PlyVertexLayout& layout = std::get<PlyVertexLayout>(analysed);

  sg::Geometry& g = *geometry_;
  const std::size_t n = std::size_t(element.count);
  g.vertices.reserve(n);
  if (layout.hasNormals) g.normals.reserve(n);
  if (layout.hasColors) g.colors.reserve(n);
  if (layout.hasTexCoords) {
    g.texCoords.assign(1, {});
    g.texCoords[0].reserve(n);
  }

  constexpr std::size_t kRoles = std::size_t(VertexRole::Count);
  for (std::uint64_t v = 0; v < element.count; ++v) {
    float value[kRoles] = {};
    value[std::size_t(VertexRole::Alpha)] = 1.0f;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (property.isList) {
        if (auto error = skipList(property, "vertex", v)) return error;
        continue;
      }
      double stored = 0.0;
      if (!cursor_->readNumber(property.type, stored)) return failed("vertex", v);
      const VertexRole role = layout.roles[p];
      if (role == VertexRole::None) continue;
      const bool coordinate =
          role == VertexRole::X || role == VertexRole::Y || role == VertexRole::Z;
      if (coordinate && !(std::isfinite(stored) && std::fabs(stored) <= FLT_MAX))
        return cursor_->at("vertex " + std::to_string(v) + ": coordinate " + axisName(role) +
                           " is not a finite float (" + number(stored) + ")");
      // Divided in double, as OpenSceneGraph does (uchar / 255.0), then rounded once to float.
      value[std::size_t(role)] = toFloat(stored / layout.divisors[p]);
    }
    auto at = [&](VertexRole role) { return value[std::size_t(role)]; };
    g.vertices.emplace_back(at(VertexRole::X), at(VertexRole::Y), at(VertexRole::Z));
    if (layout.hasNormals)
      g.normals.emplace_back(at(VertexRole::NX), at(VertexRole::NY), at(VertexRole::NZ));
    if (layout.hasColors)
      g.colors.emplace_back(at(VertexRole::Red), at(VertexRole::Green), at(VertexRole::Blue),
                            at(VertexRole::Alpha));
    if (layout.hasTexCoords) g.texCoords[0].emplace_back(at(VertexRole::S), at(VertexRole::T));
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> PlyReader::readFaces(const PlyElement& element, int indexProperty) {
  // A fan per polygon: at least one triangle per face, more for polygons; capped so a header
  // cannot make us reserve much more than the data could fill.
  triangles_.reserve(std::size_t(std::min<std::uint64_t>(element.count, 1u << 24)) * 3);
  const PlyProperty& indices = element.properties[std::size_t(indexProperty)];
  for (std::uint64_t f = 0; f < element.count; ++f) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (int(p) != indexProperty) {
        if (property.isList) {
          if (auto error = skipList(property, "face", f)) return error;
        } else if (!cursor_->skip(property.type)) {
          return failed("face", f);
        }
        continue;
      }
      const std::string where = "face " + std::to_string(f) + ": ";
      std::int64_t count = 0;
      if (!cursor_->readInteger(indices.countType, count)) return failed("face", f);
      if (count < 0) return cursor_->at(where + "negative vertex count " + std::to_string(count));
      if (std::uint64_t(count) > cursor_->capacityFor(indices.type))
        return cursor_->at(where + std::to_string(count) +
                           " vertex indices run past the end of the data");
      std::uint32_t first = 0, previous = 0;
      for (std::int64_t k = 0; k < count; ++k) {
        std::int64_t index = 0;
        if (!cursor_->readInteger(indices.type, index)) return failed("face", f);
        if (index < 0)
          return cursor_->at(where + "vertex index " + std::to_string(index) + " is negative");
        if (std::uint64_t(index) >= vertexCount_)
          return cursor_->at(where + "vertex index " + std::to_string(index) +
                             " is out of range (the file has " + std::to_string(vertexCount_) +
                             " vertices)");
        const auto current = std::uint32_t(index);
        if (k == 0) first = current;
        if (k >= 2) triangles_.insert(triangles_.end(), {first, previous, current});
        previous = current;
      }
      if (count < 3 && degenerateFaces_++ == 0) {
        degenerateWarning_ = warnings_.size();
        warnings_.push_back(cursor_->at(where + "has " + std::to_string(count) +
                                        " vertices, fewer than a triangle; skipped"));
      }
    }
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> PlyReader::skipElement(const PlyElement& element) {
  if (element.properties.empty()) return std::nullopt;  // holds no data, whatever its count
  for (std::uint64_t r = 0; r < element.count; ++r)
    for (const PlyProperty& property : element.properties) {
      if (property.isList) {
        if (auto error = skipList(property, element.name, r)) return error;
      } else if (!cursor_->skip(property.type)) {
        return failed(element.name, r);
      }
    }
  return std::nullopt;
}

sg::NodeResult PlyReader::read() {
  auto parsed = PlyHeader::parse(bytes_, file_);
  if (auto* error = std::get_if<sg::Diagnostic>(&parsed)) return sg::NodeResult::failure(*error);
  header_ = std::move(std::get<PlyHeader>(parsed));

  const std::string_view body = bytes_.substr(header_.bodyOffset);
  if (header_.format == PlyFormat::Ascii)
    cursor_ = std::make_unique<PlyAsciiCursor>(body, header_.bodyLine, file_);
  else
    cursor_ = std::make_unique<PlyBinaryCursor>(
        body, header_.bodyOffset, header_.format == PlyFormat::BinaryBigEndian, file_);

  const int vertexElement = header_.find("vertex");
  if (vertexElement < 0)
    return sg::NodeResult::failure(sg::Diagnostic::at(file_, header_.endHeaderLine, 1,
                                                      "the header declares no 'vertex' element"));
  const PlyElement& vertices = header_.elements[std::size_t(vertexElement)];
  vertexCount_ = vertices.count;
  if (vertexCount_ > std::numeric_limits<std::uint32_t>::max())
    return sg::NodeResult::failure(sg::Diagnostic::at(
        file_, vertices.line, vertices.countColumn,
        "more vertices than 32-bit indices can address: " + std::to_string(vertexCount_)));

  const int faceElement = header_.find("face");
  int indexProperty = -1;
  if (faceElement >= 0) {
    const PlyElement& faces = header_.elements[std::size_t(faceElement)];
    indexProperty = faces.find("vertex_indices");
    if (indexProperty < 0) indexProperty = faces.find("vertex_index");
    if (indexProperty >= 0) {
      const PlyProperty& property = faces.properties[std::size_t(indexProperty)];
      if (!property.isList || !isInteger(property.type))
        return sg::NodeResult::failure(
            sg::Diagnostic::at(file_, property.line, 1,
                               "face property '" + property.name + "' must be a list of integers"));
    } else if (faces.count > 0) {
      warnings_.push_back(sg::Diagnostic::at(
          file_, faces.line, 1, "the face element has no vertex_indices list; faces ignored"));
    }
  }
  for (std::size_t e = 0; e < header_.elements.size(); ++e) {
    const std::string& name = header_.elements[e].name;
    if ((name == "vertex" && int(e) != vertexElement) || (name == "face" && int(e) != faceElement))
      return sg::NodeResult::failure(sg::Diagnostic::at(file_, header_.elements[e].line, 1,
                                                        "a second '" + name + "' element"));
  }
  if (auto error = checkCounts()) return sg::NodeResult::failure(*error, warnings_);

  auto geometry = sg::Geometry::create();
  geometry_ = geometry.get();
  for (std::size_t e = 0; e < header_.elements.size(); ++e) {
    const PlyElement& element = header_.elements[e];
    std::optional<sg::Diagnostic> error;
    if (int(e) == vertexElement)
      error = readVertices(element);
    else if (int(e) == faceElement && indexProperty >= 0)
      error = readFaces(element, indexProperty);
    else
      error = skipElement(element);
    if (error) return sg::NodeResult::failure(*error, warnings_);
  }
  if (degenerateFaces_ > 1)
    warnings_[degenerateWarning_].message +=
        " (and " + std::to_string(degenerateFaces_ - 1) + " more)";
  if (cursor_->hasTrailingData())
    warnings_.push_back(sg::Diagnostic::inFile(file_, "data after the last element ignored"));

  sg::Geometry& g = *geometry;
  g.name = std::filesystem::path(file_).stem().string();
  if (!triangles_.empty())
    g.primitives.push_back(
        sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(triangles_)));
  else if (!g.vertices.empty())
    g.primitives.push_back(
        sg::PrimitiveSet::arrays(sg::PrimitiveMode::Points, 0, std::uint32_t(g.vertices.size())));
  g.dirty();
  // As OpenSceneGraph 3.6.5's PLY reader: a mesh without normals gets them from the smoothing
  // visitor at pi/2, so hard edges (a cube's) stay hard.
  if (g.normals.empty() && g.triangleCount() > 0 && !options_.getBool("ply.noSmooth", false))
    sg::smooth(g, std::numbers::pi / 2);
  return sg::NodeResult::loaded(geometry, std::move(warnings_));
}

sg::NodeResult readPly(std::string_view bytes, const std::string& fileName,
                       const sg::Options& options) {
  try {
    return PlyReader(bytes, fileName, options).read();
  } catch (const std::bad_alloc&) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(fileName, "out of memory"));
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(
        sg::Diagnostic::inFile(fileName, std::string("internal error: ") + e.what()));
  }
}

}  // namespace hes::ply
