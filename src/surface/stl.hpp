#pragma once
// Binary STL in millimetres (the unit slicers assume), written atomically.
#include <filesystem>
#include <string>

#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

void write_binary_stl(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& header);

// Reads a binary STL back (metres), merging bit-identical vertices.
TriangleMesh read_binary_stl(const std::filesystem::path& path);

}  // namespace tpms::surface
