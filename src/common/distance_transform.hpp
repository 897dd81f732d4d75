#pragma once
// The exact Euclidean feature transform of a voxel grid: for every voxel, the seed voxel
// nearest to it (distances between voxel centres), by the distance transform of sampled
// functions of Felzenszwalb and Huttenlocher (Theory of Computing 8, 2012), one pass per axis,
// each carrying the nearest seed's label.
#include <array>
#include <cstdint>
#include <vector>

namespace tpms {

// label: per voxel, x fastest then y then z, a seed's label (>= 0) or -1 where there is no
// seed. Returns, per voxel, the label of a nearest seed (-1 if there is no seed at all).
std::vector<int> nearest_seed(const std::array<int, 3>& n, std::vector<int> label);

// The same transform without labels: per voxel, the squared distance (in voxel edges squared)
// from its centre to the nearest seed voxel's centre (seed[v] != 0); +infinity without seeds.
std::vector<float> squared_distance_to_seeds(const std::array<int, 3>& n, const std::vector<std::uint8_t>& seed);

}  // namespace tpms
