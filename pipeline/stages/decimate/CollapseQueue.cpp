#include "CollapseQueue.h"

#include <cmath>
#include <limits>

namespace hes::pipeline {

CollapseQueue::CollapseQueue(std::size_t edges) : position_(edges, kAbsent) {
  heap_.reserve(edges);
}

float CollapseQueue::key(double cost) {
  // NaN would break the heap's order; it sorts last, with the impossible collapses.
  return std::isnan(cost) ? std::numeric_limits<float>::infinity() : float(cost);
}

void CollapseQueue::push(std::uint32_t edge, double cost) {
  const Entry e{key(cost), edge};
  std::uint32_t i = position_[edge];
  if (i == kAbsent) {
    heap_.push_back(e);
    place(heap_.size() - 1, e);
    siftUp(heap_.size() - 1);
    return;
  }
  const bool cheaper = before(e, heap_[i]);
  place(i, e);
  if (cheaper)
    siftUp(i);
  else
    siftDown(i);
}

void CollapseQueue::remove(std::uint32_t edge) {
  const std::uint32_t i = position_[edge];
  if (i == kAbsent) return;
  position_[edge] = kAbsent;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (i == heap_.size()) return;
  const bool cheaper = before(last, heap_[i]);
  place(i, last);
  if (cheaper)
    siftUp(i);
  else
    siftDown(i);
}

void CollapseQueue::pushUnordered(std::uint32_t edge, double cost) {
  heap_.push_back({key(cost), edge});
  position_[edge] = std::uint32_t(heap_.size() - 1);
}

void CollapseQueue::heapify() {
  for (std::size_t i = heap_.size() / 4 + 1; i-- > 0;)
    siftDown(i);
}

bool CollapseQueue::pop(std::uint32_t& edge, double& cost) {
  if (heap_.empty()) return false;
  edge = heap_[0].edge;
  cost = heap_[0].cost;
  remove(edge);
  return true;
}

void CollapseQueue::siftUp(std::size_t i) {
  const Entry e = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

void CollapseQueue::siftDown(std::size_t i) {
  const std::size_t n = heap_.size();
  if (i >= n) return;
  const Entry e = heap_[i];
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t end = first + 4 < n ? first + 4 : n;
    for (std::size_t c = first + 1; c < end; ++c) {
      if (before(heap_[c], heap_[best])) best = c;
    }
    if (!before(heap_[best], e)) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, e);
}

}  // namespace hes::pipeline
