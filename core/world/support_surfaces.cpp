#include "core/world/support_surfaces.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr {
namespace {

SupportSurface surfaceAt(const Furniture& f, double z) {
  return {f.name, f.X_WF * Eigen::Translation3d(0, 0, z), f.size.head<2>()};
}

}  // namespace

std::vector<SupportSurface> supportSurfaces(const World& world) {
  std::vector<SupportSurface> out;
  for (const Furniture& f : world.furniture) {
    switch (f.kind) {
      case FurnitureKind::Box:
      case FurnitureKind::Table:
        out.push_back(surfaceAt(f, f.size.z()));
        break;
      case FurnitureKind::Shelf: {
        std::vector<double> levels = f.shelf_levels;
        std::sort(levels.begin(), levels.end());
        for (double z : levels) out.push_back(surfaceAt(f, z));
        out.push_back(surfaceAt(f, f.size.z()));
        break;
      }
      case FurnitureKind::Rack:  // holds its objects by their sides: no surface
      case FurnitureKind::Mesh:
        break;
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> surfaceSamples(const SupportSurface& surface, double spacing,
                                            double height) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("surfaceSamples: spacing must be > 0");
  if (!(height >= 0) || !std::isfinite(height))
    throw std::invalid_argument("surfaceSamples: height must be >= 0");
  const int nx = std::max(1, static_cast<int>(std::ceil(surface.size.x() / spacing - 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::ceil(surface.size.y() / spacing - 1e-9)));
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(nx) * ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Eigen::Vector3d p_S((i + 0.5) / nx * surface.size.x() - surface.size.x() / 2,
                                (j + 0.5) / ny * surface.size.y() - surface.size.y() / 2, height);
      out.push_back(surface.X_WS * p_S);
    }
  }
  return out;
}

}  // namespace asr
