#include "MaskOps.h"

namespace hes::pipeline::levelset {
namespace {

std::size_t linear(glm::ivec3 d, int i, int j, int k) {
  return (std::size_t(k) * std::size_t(d.y) + std::size_t(j)) * std::size_t(d.x) + std::size_t(i);
}

// Voxel indices: segmentThresholdLevelSet refuses volumes of 2^32 voxels or more.
using Queue = VoxelBuffer<std::uint32_t>;

// Flood fill over voxels with mask == from, writing `to`, from the queued starts, 6-connected
// (or 4-connected within slices when `inSlice`).
void flood(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 d, Queue& queue, std::uint8_t from,
           std::uint8_t to, bool inSlice) {
  const std::size_t sx = 1, sy = std::size_t(d.x), sz = std::size_t(d.x) * std::size_t(d.y);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    std::size_t p = queue[head];
    int i = int(p % sy), j = int(p / sy % std::size_t(d.y)), k = int(p / sz);
    auto visit = [&](std::size_t q) {
      if (mask[q] == from) {
        mask[q] = to;
        queue.push_back(std::uint32_t(q));
      }
    };
    if (i > 0) visit(p - sx);
    if (i + 1 < d.x) visit(p + sx);
    if (j > 0) visit(p - sy);
    if (j + 1 < d.y) visit(p + sy);
    if (!inSlice) {
      if (k > 0) visit(p - sz);
      if (k + 1 < d.z) visit(p + sz);
    }
  }
}

}  // namespace

std::size_t keepComponentsWithSeeds(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims,
                                    const std::vector<glm::ivec3>& seeds) {
  for (auto& v : mask)
    v = v ? 1 : 0;
  Queue queue;
  for (const auto& s : seeds) {
    std::size_t p = linear(dims, s.x, s.y, s.z);
    if (mask[p] == 1) {
      mask[p] = 2;
      queue.push_back(std::uint32_t(p));
    }
  }
  flood(mask, dims, queue, 1, 2, false);
  for (auto& v : mask)
    v = v == 2 ? 1 : 0;
  return queue.size();
}

void fillHoles3d(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims) {
  for (auto& v : mask)
    v = v ? 1 : 0;
  Queue queue;
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        bool border =
            i == 0 || j == 0 || k == 0 || i + 1 == dims.x || j + 1 == dims.y || k + 1 == dims.z;
        std::size_t p = linear(dims, i, j, k);
        if (border && mask[p] == 0) {
          mask[p] = 2;
          queue.push_back(std::uint32_t(p));
        }
      }
  flood(mask, dims, queue, 0, 2, false);
  for (auto& v : mask)
    v = v == 2 ? 0 : 1;
}

void fillSmallHoles(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims, std::size_t maxVoxels) {
  for (auto& v : mask)
    v = v ? 1 : 0;
  Queue queue;
  const std::size_t sy = std::size_t(dims.x), sz = sy * std::size_t(dims.y);
  for (std::size_t start = 0; start < mask.size(); ++start) {
    if (mask[start] != 0) continue;
    queue.assign(1, std::uint32_t(start));
    mask[start] = 2;
    flood(mask, dims, queue, 0, 2, false);
    bool border = false;
    for (std::size_t p : queue) {
      int i = int(p % sy), j = int(p / sy % std::size_t(dims.y)), k = int(p / sz);
      if (i == 0 || j == 0 || k == 0 || i + 1 == dims.x || j + 1 == dims.y || k + 1 == dims.z) {
        border = true;
        break;
      }
    }
    if (!border && queue.size() <= maxVoxels)
      for (std::size_t p : queue)
        mask[p] = 1;
  }
  for (auto& v : mask)
    v = v == 1 ? 1 : 0;
}

void fillHolesPerSlice(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims) {
  for (auto& v : mask)
    v = v ? 1 : 0;
  Queue queue;
  for (int k = 0; k < dims.z; ++k) {
    queue.clear();
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        bool border = i == 0 || j == 0 || i + 1 == dims.x || j + 1 == dims.y;
        std::size_t p = linear(dims, i, j, k);
        if (border && mask[p] == 0) {
          mask[p] = 2;
          queue.push_back(std::uint32_t(p));
        }
      }
    flood(mask, dims, queue, 0, 2, true);
  }
  for (auto& v : mask)
    v = v == 2 ? 0 : 1;
}

}  // namespace hes::pipeline::levelset
