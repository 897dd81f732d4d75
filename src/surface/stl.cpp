#include "surface/stl.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

namespace {

// Merges bit-identical corners (as floats, the precision of a binary STL), so the two forms of
// one part give the same mesh.
class MeshBuilder {
 public:
  void add(const std::array<std::array<float, 3>, 3>& corners) {
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = index_.emplace(corners[k], static_cast<int>(mesh_.vertices.size()));
      if (inserted)
        mesh_.vertices.emplace_back(Vec3(corners[k][0], corners[k][1], corners[k][2]) / kMillimetresPerMetre);
      tri[k] = it->second;
    }
    mesh_.triangles.push_back(tri);
  }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
  std::map<std::array<float, 3>, int> index_;
};

std::string not_finite(const std::filesystem::path& path, std::size_t triangle) {
  return "'" + path.string() + "': triangle " + std::to_string(triangle) +
         " has a corner that is not a finite number (allowed: finite coordinates)";
}

}  // namespace

bool is_ascii_stl(const std::string& bytes) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || bytes.compare(start, 5, "solid") != 0) return false;
  if (bytes.size() < 84) return true;
  std::uint32_t count = 0;  // a binary STL whose 80-byte header happens to begin with "solid"
  for (int k = 0; k < 4; ++k) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + k])) << (8 * k);
  return bytes.size() != 84 + 50 * static_cast<std::size_t>(count);
}

TriangleMesh read_ascii_stl(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open STL '" + path.string() + "'");
  MeshBuilder mesh;
  std::string word;
  std::size_t line = 1, triangles = 0;
  // The next word, counting lines; "" at the end of the file.
  const auto next = [&]() {
    word.clear();
    char ch;
    while (in.get(ch)) {
      if (ch == '\n') ++line;
      if (std::isspace(static_cast<unsigned char>(ch))) {
        if (!word.empty()) break;
        continue;
      }
      word += ch;
    }
    return word;
  };
  const auto expect = [&](const std::string& want, const std::string& what) {
    if (next() != want)
      throw Error("'" + path.string() + "' line " + std::to_string(line) + ": '" + word + "' where " + what +
                  " was expected (allowed: an ASCII STL of solid, facet normal, outer loop, three vertex lines, "
                  "endloop, endfacet, endsolid)");
  };
  expect("solid", "'solid'");
  std::getline(in, word);  // the solid's name
  ++line;
  for (;;) {
    next();
    if (word == "endsolid") break;
    if (word != "facet")
      throw Error("'" + path.string() + "' line " + std::to_string(line) + ": '" + word +
                  "' where 'facet' or 'endsolid' was expected (allowed: an ASCII STL)" +
                  (word.empty() ? ": it ends without endsolid" : ""));
    expect("normal", "'normal'");
    for (int k = 0; k < 3; ++k) next();  // the normal: recomputed from the corners
    expect("outer", "'outer loop'");
    expect("loop", "'outer loop'");
    std::array<std::array<float, 3>, 3> corners{};
    for (int v = 0; v < 3; ++v) {
      expect("vertex", "'vertex x y z'");
      for (int k = 0; k < 3; ++k) {
        next();
        char* end = nullptr;
        corners[v][k] = std::strtof(word.c_str(), &end);
        if (word.empty() || *end != '\0')
          throw Error("'" + path.string() + "' line " + std::to_string(line) + ": '" + word +
                      "' is not a coordinate (allowed: numbers)");
        if (!std::isfinite(corners[v][k])) throw Error(not_finite(path, triangles));
      }
    }
    expect("endloop", "'endloop'");
    expect("endfacet", "'endfacet'");
    mesh.add(corners);
    ++triangles;
  }
  return mesh.take();
}

TriangleMesh read_stl(const std::filesystem::path& path, const std::string& bytes) {
  return is_ascii_stl(bytes) ? read_ascii_stl(path) : read_binary_stl(path);
}

TriangleMesh read_binary_stl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open STL '" + path.string() + "'");
  char head[80];
  std::uint32_t count = 0;
  in.read(head, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw Error("'" + path.string() + "' is not a binary STL (short header)");
  MeshBuilder mesh;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::array<float, 12> record{};
    std::uint16_t attributes = 0;
    in.read(reinterpret_cast<char*>(record.data()), sizeof record);
    in.read(reinterpret_cast<char*>(&attributes), 2);
    if (!in)
      throw Error("'" + path.string() + "' ends after " + std::to_string(i) + " of " + std::to_string(count) +
                  " triangles");
    for (int k = 3; k < 12; ++k)
      if (!std::isfinite(record[k])) throw Error(not_finite(path, i));
    mesh.add(
        {{{record[3], record[4], record[5]}, {record[6], record[7], record[8]}, {record[9], record[10], record[11]}}});
  }
  return mesh.take();
}

}  // namespace tpms::surface
