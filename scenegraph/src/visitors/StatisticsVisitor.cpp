#include "sg/visitors/StatisticsVisitor.h"

#include <sstream>

#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace sg {

namespace {
std::string count(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + ' ' + (n == 1 ? one : many);
}
}  // namespace

std::string SceneStatistics::summary() const {
  std::ostringstream out;
  out << count(vertices, "vertex", "vertices") << ", " << count(triangles, "triangle", "triangles")
      << ", " << count(geometries, "geometry", "geometries") << ", "
      << count(groups + transforms + switches + cameras + hapticNodes, "group", "groups");
  if (transforms) out << " (" << count(transforms, "transform", "transforms") << ")";
  if (hapticNodes) out << ", " << count(hapticNodes, "haptic node", "haptic nodes");
  return out.str();
}

void StatisticsVisitor::apply(const Node& node) {
  if (node.stateSet) ++statistics.stateSets;
}
void StatisticsVisitor::apply(const Group& group) {
  ++statistics.groups;
  apply(static_cast<const Node&>(group));
  traverse(group);
}
void StatisticsVisitor::apply(const Transform& transform) {
  ++statistics.transforms;
  apply(static_cast<const Node&>(transform));
  traverse(transform);
}
void StatisticsVisitor::apply(const Switch& sw) {
  ++statistics.switches;
  apply(static_cast<const Node&>(sw));
  traverse(sw);
}
void StatisticsVisitor::apply(const Camera& camera) {
  ++statistics.cameras;
  apply(static_cast<const Node&>(camera));
  traverse(camera);
}
void StatisticsVisitor::apply(const HapticNode& node) {
  ++statistics.hapticNodes;
  apply(static_cast<const Node&>(node));
  traverse(node);
}
void StatisticsVisitor::apply(const Geometry& geometry) {
  ++statistics.geometries;
  apply(static_cast<const Node&>(geometry));
  statistics.vertices += geometry.vertices.size();
  statistics.triangles += geometry.triangleCount();
  statistics.primitiveSets += geometry.primitives.size();
}

SceneStatistics collectStatistics(const Node& node) {
  StatisticsVisitor visitor;
  node.accept(visitor);
  return visitor.statistics;
}

}  // namespace sg
