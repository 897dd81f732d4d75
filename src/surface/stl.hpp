#pragma once
// STL in millimetres (the unit slicers assume): binary written atomically; binary or ASCII read.
#include <filesystem>
#include <string>

#include "surface/triangle_mesh.hpp"

namespace tpms::surface {

void write_binary_stl(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& header);

// Reads a binary STL back (metres), merging bit-identical vertices.
TriangleMesh read_binary_stl(const std::filesystem::path& path);

// An ASCII STL (solid, facet normal, outer loop, three vertex lines, endloop, endfacet,
// endsolid; the default export of OpenSCAD and most CAD tools), its coordinates read as floats
// (a binary STL's precision) and merged as read_binary_stl does. Throws Error naming the file
// and the line of a malformed one.
TriangleMesh read_ascii_stl(const std::filesystem::path& path);

// True where the file's bytes are an ASCII STL: they begin with "solid" and are not the
// size a binary STL's triangle count gives.
bool is_ascii_stl(const std::string& bytes);

// Either form, as the bytes (the file's) show.
TriangleMesh read_stl(const std::filesystem::path& path, const std::string& bytes);

}  // namespace tpms::surface
