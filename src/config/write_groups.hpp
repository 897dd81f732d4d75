#pragma once
// The keys to_toml writes its own way (config/keys.cpp names them): the lines each writes.
#include <string>
#include <vector>

#include "config/scene_config.hpp"

namespace tpms::config {

std::string write_part_keys(const SceneConfig& c);  // cell.stl and cell.stl_fingerprint
std::string write_bed_sizes(const SceneConfig& c);  // the bed's size: diameter, or the distribution
// A vibration given by its peak acceleration: a comment that says so (the amplitude follows).
std::string write_peak_acceleration_note(const SceneConfig& c);
std::string write_tilt(const SceneConfig& c);  // protocol.tilt as [[t, degrees], ...]

}  // namespace tpms::config
