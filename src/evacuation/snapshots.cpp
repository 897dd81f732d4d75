#include "evacuation/snapshots.hpp"

#include <cstdio>
#include <string>

#include "common/hdf5_file.hpp"
#include "common/output_file.hpp"

namespace tpms::evacuation {
namespace {

std::string snapshot_name(std::int64_t step) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "step_%09lld.h5", static_cast<long long>(step));
  return buf;
}

void write_particles(const std::filesystem::path& path, const dem::Snapshot& s, bool frozen, std::int64_t step,
                     double time) {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, omega;
  std::vector<double> radius;
  for (std::size_t i = 0; i < s.id.size(); ++i) {
    if (static_cast<bool>(s.frozen[i]) != frozen) continue;
    id.push_back(s.id[i]);
    x.push_back(s.x[i]);
    v.push_back(s.v[i]);
    omega.push_back(s.omega[i]);
    radius.push_back(s.radius[i]);
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    Hdf5File f = Hdf5File::create(tmp);
    f.set("step", step);
    f.set("time", time);
    f.set("count", static_cast<std::int64_t>(id.size()));
    f.write("id", id);
    f.write("x", x);
    f.write("v", v);
    f.write("omega", omega);
    f.write("radius", radius);
  });
}

// One XDMF grid: a Polyvertex point cloud with the file's datasets as point attributes.
std::string xdmf_grid(const std::string& file, std::size_t n, const std::string& name, const std::string& time) {
  const std::string N = std::to_string(n);
  const auto item = [&](const std::string& set, int columns) {
    return "<DataItem Dimensions=\"" + N + (columns > 1 ? " " + std::to_string(columns) : "") + "\" NumberType=\"" +
           (set == "id" ? "Int\" Precision=\"8" : "Float\" Precision=\"8") + "\" Format=\"HDF\">" + file + ":/" + set +
           "</DataItem>";
  };
  std::string g = "      <Grid Name=\"" + name + "\" GridType=\"Uniform\">\n";
  if (!time.empty()) g += "        <Time Value=\"" + time + "\"/>\n";
  g += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + N + "\" NodesPerElement=\"1\"/>\n";
  g += "        <Geometry GeometryType=\"XYZ\">" + item("x", 3) + "</Geometry>\n";
  for (const auto& [set, columns, type] :
       {std::tuple{"id", 1, "Scalar"}, {"radius", 1, "Scalar"}, {"v", 3, "Vector"}, {"omega", 3, "Vector"}})
    g += "        <Attribute Name=\"" + std::string(set) + "\" AttributeType=\"" + type + "\" Center=\"Node\">" +
         item(set, columns) + "</Attribute>\n";
  return g + "      </Grid>\n";
}

const char* kXdmfHead = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
const char* kXdmfTail = "  </Domain>\n</Xdmf>\n";

}  // namespace

void remove_snapshot(const std::filesystem::path& run_dir, std::int64_t step) {
  std::filesystem::remove(run_dir / "snapshots" / snapshot_name(step));
}

SnapshotEntry write_snapshot(const std::filesystem::path& run_dir, const dem::Snapshot& s, std::int64_t step,
                             double time) {
  std::filesystem::create_directories(run_dir / "snapshots");
  write_particles(run_dir / "snapshots" / snapshot_name(step), s, false, step, time);
  std::size_t mobile = 0;
  for (std::uint8_t f : s.frozen) mobile += !f;
  return {step, time, mobile};
}

void write_wall(const std::filesystem::path& run_dir, const dem::Snapshot& s) {
  std::size_t n = 0;
  for (std::uint8_t f : s.frozen) n += f;
  if (n == 0) return;
  write_particles(run_dir / "wall.h5", s, true, 0, 0.0);
  write_text_atomically(run_dir / "wall.xdmf",
                        std::string(kXdmfHead) + xdmf_grid("wall.h5", n, "wall", "") + kXdmfTail);
}

void write_snapshot_index(const std::filesystem::path& run_dir, const std::vector<SnapshotEntry>& entries) {
  std::string text =
      std::string(kXdmfHead) + "    <Grid Name=\"trapped\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const SnapshotEntry& e : entries) {
    char t[40];
    std::snprintf(t, sizeof t, "%.9g", e.time);
    text += xdmf_grid("snapshots/" + snapshot_name(e.step), e.count, "step " + std::to_string(e.step), t);
  }
  text += "    </Grid>\n";
  write_text_atomically(run_dir / "snapshots.xdmf", text + kXdmfTail);
}

}  // namespace tpms::evacuation
