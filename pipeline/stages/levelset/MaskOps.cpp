#include "MaskOps.h"

#include <algorithm>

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

std::size_t splitAtNecks(VoxelBuffer<std::uint8_t>& core, const VoxelBuffer<float>& squaredDepth,
                         glm::ivec3 d, double ratio) {
  Queue order;
  for (std::size_t q = 0; q < core.size(); ++q)
    if (core[q]) order.push_back(std::uint32_t(q));
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return squaredDepth[a] > squaredDepth[b] || (squaredDepth[a] == squaredDepth[b] && a < b);
  });
  // Union-find over the flooded voxels. A root is the deepest voxel of its part (parts merge
  // into the one with the deeper root), so its depth is the part's peak. 32-bit links halve the
  // memory on a CT volume; the two largest values mark voxels not yet flooded and voxels cut.
  constexpr std::uint32_t kDry = 0xFFFFFFFFu, kCut = 0xFFFFFFFEu;
  if (core.size() >= kCut) return 0;
  Queue parent(core.size(), kDry);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  const float r2 = float(ratio * ratio);  // compare squared depths
  const std::size_t sy = std::size_t(d.x), sz = sy * std::size_t(d.y);
  std::size_t removed = 0;
  for (std::uint32_t q : order) {
    const int i = int(q % sy), j = int(q / sy % std::size_t(d.y)), k = int(q / sz);
    std::uint32_t roots[6];
    int count = 0;
    const auto look = [&](bool inside, std::size_t n) {
      if (!inside || parent[n] >= kCut) return;
      const std::uint32_t r = find(std::uint32_t(n));
      for (int t = 0; t < count; ++t)
        if (roots[t] == r) return;
      roots[count++] = r;
    };
    look(i > 0, q - 1);
    look(i + 1 < d.x, q + 1);
    look(j > 0, q - sy);
    look(j + 1 < d.y, q + sy);
    look(k > 0, q - sz);
    look(k + 1 < d.z, q + sz);
    if (count == 0) {
      parent[q] = q;  // a new peak
      continue;
    }
    for (int t = 1; t < count; ++t)
      if (squaredDepth[roots[t]] > squaredDepth[roots[0]]) std::swap(roots[0], roots[t]);
    bool cut = false;
    for (int t = 1; t < count; ++t) {
      // roots[0] is the deepest, so roots[t] holds the shallower peak of the two.
      if (squaredDepth[q] < r2 * squaredDepth[roots[t]])
        cut = true;
      else
        parent[roots[t]] = roots[0];
    }
    parent[q] = cut ? kCut : roots[0];
    if (cut) {
      core[q] = 0;
      ++removed;
    }
  }
  return removed;
}

}  // namespace hes::pipeline::levelset
