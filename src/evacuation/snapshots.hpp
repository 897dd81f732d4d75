#pragma once
// Snapshots a viewer opens: one HDF5 file per output time with the mobile particles
// present (id, x, v, ω, radius), and an XDMF file listing them as a temporal collection of
// point clouds, which ParaView reads. The wall particles, fixed, are written once (wall.h5,
// wall.xdmf).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "dem/simulation.hpp"

namespace tpms::evacuation {

struct SnapshotEntry {
  std::int64_t step;
  double time;        // s
  std::size_t count;  // particles in the file
};

// Writes snapshots/step_<step>.h5 (atomically) with the mobile particles of s, the state at
// step (time t), and returns its entry.
SnapshotEntry write_snapshot(const std::filesystem::path& run_dir, const dem::Snapshot& s, std::int64_t step,
                             double time);
// Removes snapshots/step_<step>.h5 if it is there.
void remove_snapshot(const std::filesystem::path& run_dir, std::int64_t step);
// Writes wall.h5 and wall.xdmf with the frozen particles of s (nothing when there are none).
void write_wall(const std::filesystem::path& run_dir, const dem::Snapshot& s);
// Rewrites snapshots.xdmf (atomically) for the given entries, in order.
void write_snapshot_index(const std::filesystem::path& run_dir, const std::vector<SnapshotEntry>& entries);

}  // namespace tpms::evacuation
