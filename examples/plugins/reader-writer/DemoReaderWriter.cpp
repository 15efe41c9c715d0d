#include "DemoReaderWriter.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <system_error>
#include <variant>

#include "sg/io/FileIO.h"
#include "sg/io/Plugin.h"
#include "sg/io/TextScanner.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/visitors/GeometryInstances.h"

namespace hesdemo {

namespace {

// Parsing holds the whole file in memory: refuse files no hand-written mesh reaches.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(64) << 20;

sg::NodeResult parse(const std::string& text, const std::string& fileName) {
  // TextScanner knows line and column, so every error below says where it happened.
  sg::TextScanner in(text, fileName);
  if (in.token() != "hesdemo")
    return sg::NodeResult::failure(in.errorAtToken("not a hesdemo file: expected 'hesdemo 1'"));
  if (auto version = in.unsignedInteger(); !version || *version != 1)
    return sg::NodeResult::failure(in.errorAtToken("only hesdemo version 1 is known"));

  auto geometry = sg::Geometry::create();
  std::vector<std::uint32_t> indices;
  while (!in.atEnd()) {
    const std::string word(in.token());
    if (word == "vertex") {
      glm::vec3 p;
      for (int axis = 0; axis < 3; ++axis) {
        auto v = in.number();
        if (!v || !std::isfinite(*v))
          return sg::NodeResult::failure(in.errorAtToken("expected a finite coordinate"));
        p[axis] = float(*v);
      }
      geometry->vertices.push_back(p);
    } else if (word == "triangle") {
      for (int corner = 0; corner < 3; ++corner) {
        auto i = in.unsignedInteger();
        if (!i) return sg::NodeResult::failure(in.errorAtToken("expected a vertex index"));
        // Checked now, so no later code sees an index past the vertices.
        if (*i >= geometry->vertices.size())
          return sg::NodeResult::failure(
              in.errorAtToken("vertex index " + std::to_string(*i) + " out of range (" +
                              std::to_string(geometry->vertices.size()) + " vertices so far)"));
        indices.push_back(std::uint32_t(*i));
      }
    } else {
      return sg::NodeResult::failure(in.errorAtToken("unknown keyword '" + word + "'"));
    }
  }
  if (indices.empty())
    return sg::NodeResult::failure(sg::Diagnostic::inFile(fileName, "holds no triangles"));
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(indices)));
  geometry->dirty();
  auto root = sg::Group::create();
  root->addChild(geometry);
  return sg::NodeResult::loaded(root);
}

}  // namespace

std::vector<sg::FormatInfo> DemoReaderWriter::formats() const {
  sg::FormatInfo info;
  info.extension = "hesdemo";
  info.description = "HES example format (text: vertices and triangles)";
  info.readsNodes = true;
  info.writesNodes = true;
  return {info};
}

sg::NodeResult DemoReaderWriter::readNode(const std::filesystem::path& file,
                                          const sg::Options&) const {
  // Nothing may be thrown across the plugin boundary.
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return sg::NodeResult::notFound(file.string());
    auto bytes = sg::readFileBytes(file, kMaxFileBytes);
    if (auto* error = std::get_if<sg::Diagnostic>(&bytes)) return sg::NodeResult::failure(*error);
    return parse(std::get<std::string>(bytes), file.string());
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(file.string(), e.what()));
  }
}

sg::WriteResult DemoReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                            const sg::Options&) const {
  const std::string name = file.string();
  try {
    // One mesh: every geometry of the scene, moved by the transforms above it.
    const auto instances = sg::collectGeometryInstances(node);
    std::ofstream out(file, std::ios::binary);
    if (!out) return sg::WriteResult::failure(sg::Diagnostic::inFile(name, "cannot create"));
    out << "hesdemo 1\n";
    std::uint64_t base = 0;
    std::uint64_t triangles = 0;
    char line[128];
    for (const sg::GeometryInstance& instance : instances) {
      const sg::Geometry& g = *instance.geometry;
      for (const glm::vec3& v : g.vertices) {
        const glm::dvec3 p(instance.matrix * glm::dvec4(v, 1.0));
        std::snprintf(line, sizeof line, "vertex %.9g %.9g %.9g\n", p.x, p.y, p.z);
        out << line;
      }
      bool bad = false;
      for (const sg::PrimitiveSet& set : g.primitives) {
        sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
          // A scene from another reader may be inconsistent; never write what we cannot read.
          if (a >= g.vertices.size() || b >= g.vertices.size() || c >= g.vertices.size()) {
            bad = true;
            return;
          }
          out << "triangle " << base + a << ' ' << base + b << ' ' << base + c << '\n';
          ++triangles;
        });
      }
      if (bad)
        return sg::WriteResult::failure(sg::Diagnostic::inFile(
            name, "geometry '" + g.name + "' has a vertex index out of range"));
      base += g.vertices.size();
    }
    if (triangles == 0)
      return sg::WriteResult::failure(sg::Diagnostic::inFile(name, "the scene has no triangles"));
    out.flush();
    // The registry wrote to a temporary sibling and renames it only if this says written.
    if (!out) return sg::WriteResult::failure(sg::Diagnostic::inFile(name, "write failed"));
    return sg::WriteResult::written();
  } catch (const std::exception& e) {
    return sg::WriteResult::failure(sg::Diagnostic::inFile(name, e.what()));
  }
}

}  // namespace hesdemo

// The C entry point the registry looks for: kind, name, what it handles (extensions, space
// separated), a description, and the class it makes.
HES_PLUGIN(HES_PLUGIN_READER_WRITER, "hesdemo", "hesdemo",
           "example reader/writer built out of tree", hesdemo::DemoReaderWriter)
