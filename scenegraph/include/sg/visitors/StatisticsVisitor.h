#pragma once

#include <cstdint>
#include <string>

#include "sg/core/ConstVisitor.h"

namespace sg {

struct SceneStatistics {
  std::uint64_t groups = 0;  // plain groups only
  std::uint64_t transforms = 0;
  std::uint64_t switches = 0;
  std::uint64_t cameras = 0;
  std::uint64_t hapticNodes = 0;
  std::uint64_t geometries = 0;
  std::uint64_t stateSets = 0;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::uint64_t primitiveSets = 0;

  std::string summary() const;  // one line, for hes-conv and the viewer's statistics
};

// Counts nodes by type, vertices and triangles of a subtree. Every child of a Switch is counted
// unless the traversal mode is ActiveChildren.
class StatisticsVisitor : public ConstVisitor {
 public:
  explicit StatisticsVisitor(TraversalMode mode = TraversalMode::AllChildren)
      : ConstVisitor(mode) {}
  using ConstVisitor::apply;

  void apply(const Node& node) override;
  void apply(const Group& group) override;
  void apply(const Transform& transform) override;
  void apply(const Switch& sw) override;
  void apply(const Camera& camera) override;
  void apply(const HapticNode& node) override;
  void apply(const Geometry& geometry) override;

  SceneStatistics statistics;
};

SceneStatistics collectStatistics(const Node& node);

}  // namespace sg
