#pragma once
// What the run observes at the paper's six times (PHYSICS.md §6), never changing the state: the
// velocities in the central slice y = 0 with the peak |v|, and histograms of δ/d_p and F/F_g
// over all touching contacts, with the count of them and of those with a wall.
#include <filesystem>
#include <vector>

#include "dem/simulation.hpp"
#include "evacuation/scales.hpp"

namespace tpms::evacuation {

struct Histogram {
  double lo, hi;  // bin range; log10 of the quantity when logarithmic
  bool logarithmic;
  std::vector<std::int64_t> counts;  // counts[0] underflow, counts.back() overflow
  void add(double value);
};

struct PaperTimeRecord {
  int index;      // 1..6
  double t_norm;  // t/√(2L/g) of the step it was taken at
  std::int64_t step;
  double peak_speed;  // max |v|/√(2gL) over mobile particles present
  std::size_t slice_count;
  std::size_t contacts;
};

// The state observed: the particles present and their touching contacts, at a step and time.
struct ObservedState {
  const dem::Snapshot& particles;
  const std::vector<dem::Contact>& contacts;
  std::int64_t step;
  double time;  // s
};

// Writes slice_<index>.csv and histogram_<index>.csv into dir (atomically) and returns the
// record. diameter and density are those of the monodisperse powder (F_g = ρ π d_p³/6 · g).
PaperTimeRecord observe_paper_time(const ObservedState& state, int index, const Scales& scales, double diameter,
                                   double density, const std::filesystem::path& dir);

// The record back from a slice file written earlier (resuming a run).
PaperTimeRecord read_paper_time(const std::filesystem::path& dir, int index);

}  // namespace tpms::evacuation
