#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hes::pipeline {

// A min-priority queue of candidate edge collapses keyed by edge index: an indexed 4-ary heap
// of 8-byte entries, so re-costing an edge moves its one entry (no stale entries to skip, and
// the heap stays as small as the set of queued edges). Ties go to the lower edge index, so runs
// are repeatable.
class CollapseQueue {
 public:
  explicit CollapseQueue(std::size_t edges);

  // Queues the edge at this cost, or re-costs it if it is queued.
  void push(std::uint32_t edge, double cost);
  // Takes the edge out of the queue, if it is there.
  void remove(std::uint32_t edge);
  // The initial fill: pushUnordered each edge once, then heapify() (linear time) before any
  // other call.
  void pushUnordered(std::uint32_t edge, double cost);
  void heapify();

  // The cheapest edge, removed from the queue; false when the queue is empty.
  bool pop(std::uint32_t& edge, double& cost);

  std::size_t entries() const { return heap_.size(); }
  bool contains(std::uint32_t edge) const { return position_[edge] != kAbsent; }

 private:
  struct Entry {
    float cost;  // a float's 24 bits order collapse costs finely enough, at half the memory
    std::uint32_t edge;
  };
  static constexpr std::uint32_t kAbsent = 0xffffffffu;
  static bool before(const Entry& a, const Entry& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.edge < b.edge);
  }
  static float key(double cost);
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    position_[e.edge] = std::uint32_t(i);
  }
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> position_;  // by edge: its index in heap_, or kAbsent
};

}  // namespace hes::pipeline
