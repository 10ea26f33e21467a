#include "keep_curved_pieces_valid.h"

#include <algorithm>
#include <array>

#include "hexdual/geometry/hex_jacobian.h"

namespace hexdual {

void keep_curved_pieces_valid(HexMesh& mesh, std::vector<HexHandle> suspects, const std::vector<Vec3>& curved,
                              const std::vector<Vec3>& straight, const std::vector<char>& movable) {
  const HexTopology& t = mesh.topology();
  const auto inverted = [&](HexHandle h, const std::vector<Vec3>* at) {
    std::array<Vec3, 8> corners;
    const auto v = t.hex_vertices(h);
    for (int i = 0; i < 8; ++i) corners[i] = at != nullptr ? (*at)[v[i].index()] : mesh.position(v[i]);
    return min_corner_jacobian(corners) <= 0.0;
  };
  const auto sort_unique = [](auto& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  };
  std::vector<double> weight(curved.size(), 1.0);
  for (int round = 0; !suspects.empty(); ++round) {
    std::vector<VertexHandle> moved;
    for (HexHandle h : suspects) {
      if (!inverted(h, nullptr) || inverted(h, &straight)) continue;
      for (VertexHandle v : t.hex_vertices(h))
        if (movable[v.index()] != 0 && weight[v.index()] > 0.0) moved.push_back(v);
    }
    sort_unique(moved);
    suspects.clear();
    for (VertexHandle v : moved) {
      const std::size_t i = v.index();
      weight[i] = round >= 6 ? 0.0 : weight[i] / 2;
      mesh.set_position(v, straight[i] + weight[i] * (curved[i] - straight[i]));
      for (HexHandle h : t.hexes_at_vertex(v)) suspects.push_back(h);
    }
    sort_unique(suspects);
  }
}

}  // namespace hexdual
