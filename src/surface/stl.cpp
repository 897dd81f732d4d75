#include "surface/stl.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::surface {

namespace {
constexpr double kMillimetresPerMetre = 1e3;
}

void write_binary_stl(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& header) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw Error("cannot open '" + tmp.string() + "' for writing");
    char head[80] = {};
    std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), 80));
    out.write(head, 80);
    const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : mesh.triangles) {
      // The normal is computed from the rounded (float) corners, as readers recompute it.
      std::array<float, 12> record{};
      for (int v = 0; v < 3; ++v) {
        for (int k = 0; k < 3; ++k) {
          record[3 + 3 * v + k] = static_cast<float>(mesh.vertices[t[v]][k] * kMillimetresPerMetre);
        }
      }
      const Vec3 a(record[3], record[4], record[5]), b(record[6], record[7], record[8]),
          c(record[9], record[10], record[11]);
      const Vec3 n = (b - a).cross(c - a).normalized();
      for (int k = 0; k < 3; ++k) record[k] = static_cast<float>(n[k]);
      out.write(reinterpret_cast<const char*>(record.data()), sizeof record);
      const std::uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
    if (!out) throw Error("write to '" + tmp.string() + "' failed (disk full?)");
  });
}

TriangleMesh read_binary_stl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open STL '" + path.string() + "'");
  char head[80];
  std::uint32_t count = 0;
  in.read(head, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw Error("'" + path.string() + "' is not a binary STL (short header)");
  TriangleMesh mesh;
  std::map<std::array<float, 3>, int> index;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::array<float, 12> record{};
    std::uint16_t attributes = 0;
    in.read(reinterpret_cast<char*>(record.data()), sizeof record);
    in.read(reinterpret_cast<char*>(&attributes), 2);
    if (!in)
      throw Error("'" + path.string() + "' ends after " + std::to_string(i) + " of " + std::to_string(count) +
                  " triangles");
    for (int k = 3; k < 12; ++k)
      if (!std::isfinite(record[k]))
        throw Error("'" + path.string() + "': triangle " + std::to_string(i) +
                    " has a corner that is not a finite number (allowed: finite coordinates)");
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const std::array<float, 3> p{record[3 + 3 * k], record[4 + 3 * k], record[5 + 3 * k]};
      auto [it, inserted] = index.emplace(p, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(Vec3(p[0], p[1], p[2]) / kMillimetresPerMetre);
      tri[k] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

}  // namespace tpms::surface
