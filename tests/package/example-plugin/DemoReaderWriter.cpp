#include "DemoReaderWriter.h"

#include <cmath>
#include <exception>
#include <string>
#include <variant>

#include "sg/io/FileIO.h"
#include "sg/io/Plugin.h"
#include "sg/io/TextScanner.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"

namespace hesdemo {

namespace {

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(64) << 20;

sg::NodeResult parse(const std::string& text, const std::string& fileName) {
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
  info.description = "HES example format";
  info.readsNodes = true;
  return {info};
}

sg::NodeResult DemoReaderWriter::readNode(const std::filesystem::path& file,
                                          const sg::Options&) const {
  // Nothing may be thrown across the plugin boundary.
  try {
    auto bytes = sg::readFileBytes(file, kMaxFileBytes);
    if (auto* error = std::get_if<sg::Diagnostic>(&bytes)) return sg::NodeResult::failure(*error);
    return parse(std::get<std::string>(bytes), file.string());
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(file.string(), e.what()));
  }
}

}  // namespace hesdemo

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "hesdemo", "hesdemo", "example plugin built out of tree",
           hesdemo::DemoReaderWriter)
