#include "OsgtWriter.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <new>
#include <optional>
#include <system_error>
#include <unordered_set>

#include "OsgtGeometryWriter.h"
#include "OsgtStateSetWriter.h"
#include "OsgtWriteState.h"
#include "sg/core/ConstVisitor.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

#ifndef HES_OSGT_GENERATOR_VERSION
#define HES_OSGT_GENERATOR_VERSION "0.1"
#endif

namespace hes::osgt {

namespace {

enum class NodeKind { Node, Group, Transform, Switch, Camera, HapticNode, Geometry };

// Finds the most derived sg class of a node (a class HES adds later falls back to its base).
class KindOf : public sg::ConstVisitor {
 public:
  using sg::ConstVisitor::apply;
  void apply(const sg::Node&) override { kind = NodeKind::Node; }
  void apply(const sg::Group&) override { kind = NodeKind::Group; }
  void apply(const sg::Transform&) override { kind = NodeKind::Transform; }
  void apply(const sg::Switch&) override { kind = NodeKind::Switch; }
  void apply(const sg::Camera&) override { kind = NodeKind::Camera; }
  void apply(const sg::HapticNode&) override { kind = NodeKind::HapticNode; }
  void apply(const sg::Geometry&) override { kind = NodeKind::Geometry; }
  NodeKind kind = NodeKind::Node;
};

const char* osgClassOf(NodeKind kind) {
  switch (kind) {
    case NodeKind::Node:
      return "osg::Node";
    case NodeKind::Group:
    case NodeKind::HapticNode:
      return "osg::Group";
    case NodeKind::Transform:
      return "osg::MatrixTransform";
    case NodeKind::Switch:
      return "osg::Switch";
    case NodeKind::Camera:
      return "osg::Camera";
    case NodeKind::Geometry:
      return "osg::Geometry";
  }
  return "osg::Node";
}

struct UserValue {
  const char* className;
  const char* name;
  std::variant<double, std::string, std::uint32_t> value;
};

class SceneWriter {
 public:
  explicit SceneWriter(OsgtWriteState& state) : state_(state), out_(state.out) {}

  void writeNode(const sg::Node& node);

 private:
  void writeUserValues(const std::vector<UserValue>& values);
  void writeChildren(const sg::Group& group);
  void writeMatrix(const char* name, const glm::dmat4& matrix);

  OsgtWriteState& state_;
  OsgtTextWriter& out_;
  std::unordered_set<const sg::Node*> open_;
};

void SceneWriter::writeNode(const sg::Node& node) {
  KindOf kindOf;
  node.accept(kindOf);
  const NodeKind kind = kindOf.kind;
  out_.open(osgClassOf(kind));
  if (const std::uint32_t id = state_.idOf(&node)) {
    if (open_.count(&node))
      throw OsgtWriteError("node '" + node.name + "' contains itself: the scene has a cycle");
    out_.begin().word("UniqueID").number(id).end();
    out_.close();
    return;
  }
  open_.insert(&node);
  out_.begin().word("UniqueID").number(state_.assignId(&node)).end();
  if (!node.name.empty()) out_.begin().word("Name").quoted(node.name).end();

  if (kind == NodeKind::HapticNode) {
    const auto& material = static_cast<const sg::HapticNode&>(node).material;
    for (double v : {material.youngsModulusKPa, material.poissonRatio, material.damping})
      if (!std::isfinite(v))
        throw OsgtWriteError("haptic node '" + node.name + "': its material is not finite");
    writeUserValues({{"osg::StringValueObject", "hes.class", std::string("HapticNode")},
                     {"osg::DoubleValueObject", "hes.youngsModulusKPa", material.youngsModulusKPa},
                     {"osg::DoubleValueObject", "hes.poissonRatio", material.poissonRatio},
                     {"osg::DoubleValueObject", "hes.damping", material.damping}});
  } else if (kind == NodeKind::Geometry &&
             !static_cast<const sg::Geometry&>(node).tangents.empty()) {
    writeUserValues({{"osg::UIntValueObject", "hes.tangentAttribute", kTangentAttribute}});
  }
  if (node.nodeMask != 0xffffffffu) {
    char mask[16];
    std::snprintf(mask, sizeof mask, "0x%x", unsigned(node.nodeMask));
    out_.begin().word("NodeMask").word(mask).end();
  }
  if (node.stateSet) OsgtStateSetWriter(state_).write(*node.stateSet);

  switch (kind) {
    case NodeKind::Node:
      break;
    case NodeKind::Geometry:
      writeGeometryFields(state_, static_cast<const sg::Geometry&>(node));
      break;
    case NodeKind::Group:
    case NodeKind::HapticNode:
      writeChildren(static_cast<const sg::Group&>(node));
      break;
    case NodeKind::Transform: {
      const auto& transform = static_cast<const sg::Transform&>(node);
      writeChildren(transform);
      writeMatrix("Matrix", transform.matrix);
      break;
    }
    case NodeKind::Switch: {
      const auto& sw = static_cast<const sg::Switch&>(node);
      writeChildren(sw);
      std::size_t count = 0;
      out_.begin().word("ValueList");
      for (const auto& child : sw.children)
        count += child ? 1 : 0;
      out_.number(std::int64_t(count)).openHere();
      out_.begin();
      for (std::size_t i = 0; i < sw.children.size(); ++i)
        if (sw.children[i]) out_.word(sw.childEnabled(i) ? "TRUE" : "FALSE");
      out_.end();
      out_.close();
      break;
    }
    case NodeKind::Camera: {
      const auto& camera = static_cast<const sg::Camera&>(node);
      writeChildren(camera);
      for (int i = 0; i < 4; ++i)
        if (!std::isfinite(camera.clearColor[i]))
          throw OsgtWriteError("camera '" + node.name + "': its clear colour is not finite");
      out_.begin().word("ClearColor");
      for (int i = 0; i < 4; ++i)
        out_.number(camera.clearColor[i]);
      out_.end();
      if (camera.viewport[2] > 0 && camera.viewport[3] > 0) {
        out_.open("Viewport TRUE");
        out_.open("osg::Viewport");
        out_.begin().word("UniqueID").number(out_.nextId()).end();
        out_.begin().word("Area");
        for (int i = 0; i < 4; ++i)
          out_.number(camera.viewport[i]);
        out_.end();
        out_.close();
        out_.close();
      }
      writeMatrix("ProjectionMatrix", camera.projectionMatrix);
      writeMatrix("ViewMatrix", camera.viewMatrix);
      break;
    }
  }
  open_.erase(&node);
  out_.close();
}

void SceneWriter::writeUserValues(const std::vector<UserValue>& values) {
  out_.open("UserDataContainer TRUE");
  out_.open("osg::DefaultUserDataContainer");
  out_.begin().word("UniqueID").number(out_.nextId()).end();
  out_.begin().word("UDC_UserObjects").number(std::int64_t(values.size())).openHere();
  for (const auto& v : values) {
    out_.open(v.className);
    out_.begin().word("UniqueID").number(out_.nextId()).end();
    out_.begin().word("Name").quoted(v.name).end();
    out_.begin().word("Value");
    if (const double* d = std::get_if<double>(&v.value)) out_.number(*d);
    if (const std::string* s = std::get_if<std::string>(&v.value)) out_.quoted(*s);
    if (const std::uint32_t* u = std::get_if<std::uint32_t>(&v.value)) out_.number(*u);
    out_.end();
    out_.close();
  }
  out_.close();
  out_.close();
  out_.close();
}

void SceneWriter::writeChildren(const sg::Group& group) {
  std::size_t count = 0;
  for (const auto& child : group.children)
    count += child ? 1 : 0;
  if (count == 0) return;
  out_.begin().word("Children").number(std::int64_t(count)).openHere();
  for (const auto& child : group.children)
    if (child) writeNode(*child);
  out_.close();
}

void SceneWriter::writeMatrix(const char* name, const glm::dmat4& matrix) {
  // GLM's column-major storage is the row-by-row order of OpenSceneGraph's row-vector Matrixd.
  const double* p = glm::value_ptr(matrix);
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(p[i])) throw OsgtWriteError(std::string(name) + " is not finite");
  out_.open(name);
  for (int row = 0; row < 4; ++row) {
    out_.begin();
    for (int col = 0; col < 4; ++col)
      out_.number(p[row * 4 + col]);
    out_.end();
  }
  out_.close();
}

// About how many bytes the arrays of a scene take as text, so the output grows only once.
class SizeEstimate : public sg::ConstVisitor {
 public:
  SizeEstimate() : sg::ConstVisitor(sg::TraversalMode::AllChildren) {}
  using sg::ConstVisitor::apply;
  void apply(const sg::Group& group) override {
    // Once per node: shared nodes are written once, and a cycle must not recurse forever.
    if (seen_.insert(&group).second) traverse(group);
  }
  void apply(const sg::Geometry& g) override {
    if (!seen_.insert(&g).second) return;
    constexpr std::size_t kPerNumber = 14;
    std::size_t numbers =
        3 * (g.vertices.size() + g.normals.size()) + 4 * (g.colors.size() + g.tangents.size());
    for (const auto& unit : g.texCoords)
      numbers += 2 * unit.size();
    bytes += numbers * kPerNumber;
    for (const auto& set : g.primitives)
      bytes += set.indices.size() * 8;
  }
  std::size_t bytes = 1 << 16;

 private:
  std::unordered_set<const sg::Node*> seen_;
};

// Writes the whole file into state.out (and its sink, if it has one); the error if the scene
// cannot be written.
std::optional<sg::Diagnostic> format(const sg::Node& node, OsgtWriteState& state) {
  try {
    state.out.line("#Ascii Scene");
    state.out.line("#Version 161");
    state.out.line("#Generator HES " HES_OSGT_GENERATOR_VERSION);
    state.out.line("");
    SceneWriter(state).writeNode(node);
    return std::nullopt;
  } catch (const OsgtWriteError& e) {
    return sg::Diagnostic::inFile("", e.what());
  } catch (const std::bad_alloc&) {
    return sg::Diagnostic::inFile("", "out of memory");
  }
}

}  // namespace

std::variant<std::string, sg::Diagnostic> formatOsgt(const sg::Node& node,
                                                     const sg::Options& options) {
  OsgtWriteState state;
  state.writeImages = options.getBool("osgt.writeImages", false);
  SizeEstimate estimate;
  node.accept(estimate);
  state.out.reserve(estimate.bytes);
  if (auto error = format(node, state)) return *error;
  return state.out.take();
}

sg::WriteResult writeOsgt(const sg::Node& node, const std::filesystem::path& file,
                          const sg::Options& options) {
  OsgtWriteState state;
  state.writeImages = options.getBool("osgt.writeImages", false);
  const auto failure = [&](std::string message) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
    sg::WriteResult failed =
        sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), message));
    for (auto w : state.warnings) {
      w.file = file.string();
      failed.warnings.push_back(std::move(w));
    }
    return failed;
  };
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  if (!stream) return failure(std::string("cannot open for writing: ") + std::strerror(errno));
  state.out.streamTo(&stream);
  if (auto error = format(node, state)) return failure(error->message);
  if (!state.out.flush() || (stream.close(), !stream))
    return failure(std::string("cannot write: ") + std::strerror(errno));
  for (const sg::Image* image : state.images) {
    std::filesystem::path target(image->fileName);
    if (target.is_relative()) target = file.parent_path() / target;
    sg::WriteResult written = sg::Registry::instance().writeImage(*image, target);
    if (!written.ok())
      return failure("cannot save the texture image beside it: " + written.message());
  }
  sg::WriteResult result = sg::WriteResult::written();
  for (auto w : state.warnings) {
    w.file = file.string();
    result.warnings.push_back(std::move(w));
  }
  return result;
}

}  // namespace hes::osgt
