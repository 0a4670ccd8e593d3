#include "core/patch/glyph_groups.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "core/base/union_find.h"

namespace geotext {

std::vector<std::vector<int>> group_glyph_contours(const MeshGeometry& geom,
                                                   const std::vector<const MappedContour*>& contours) {
  const int n = static_cast<int>(contours.size());
  UnionFind sets(n);
  std::map<int, int> first_of_glyph;           // glyph -> its first contour
  std::unordered_map<int, int> contour_of_face;  // face -> first contour touching it
  std::vector<int> around;
  for (int c = 0; c < n; ++c) {
    auto [g, fresh] = first_of_glyph.emplace(contours[c]->glyph < 0 ? -1 : contours[c]->glyph, c);
    if (!fresh) sets.unite(c, g->second);
    auto touch = [&](int face) {
      auto [it, first] = contour_of_face.emplace(face, c);
      if (!first) sets.unite(c, it->second);
    };
    for_each_touched_face(geom, *contours[c], around, touch);
  }
  std::vector<std::vector<int>> groups;
  std::unordered_map<int, size_t> group_of_root;
  for (int c = 0; c < n; ++c) {
    auto [it, fresh] = group_of_root.emplace(sets.find(c), groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(c);
  }
  return groups;
}

}  // namespace geotext
