#include "scene/scene.h"

#include <algorithm>

namespace raycast {

void Scene::index_sources() {
  std::size_t covered = 0;
  for (const ShapeSource& source : sources) covered = std::max(covered, source.first_shape + source.shape_count);
  source_index.assign(covered, kNoSource);
  for (std::size_t k = 0; k < sources.size(); ++k)
    std::fill_n(source_index.begin() + std::ptrdiff_t(sources[k].first_shape), sources[k].shape_count,
                std::uint32_t(k));
}

}  // namespace raycast
