#pragma once
// The six TPMS types of PHYSICS.md §4 and their command-line names.
#include <array>
#include <string>
#include <string_view>

namespace tpms::surface {

enum class TpmsType { SchwarzP, Gyroid, Diamond, IWP, FRD, I2Y };

inline constexpr std::array<TpmsType, 6> kAllTypes = {TpmsType::SchwarzP, TpmsType::Gyroid, TpmsType::Diamond,
                                                      TpmsType::IWP,      TpmsType::FRD,    TpmsType::I2Y};

// Canonical command-line name: schwarz_p, gyroid, diamond, iwp, frd, i2y.
std::string_view type_name(TpmsType type);

// Human name as in the paper: Schwarz-P, Gyroid, Diamond, I-WP, F-RD, I2-Y**.
std::string_view type_label(TpmsType type);

// Accepts the canonical names and the alias "p"; throws Error listing the valid names.
TpmsType parse_type(const std::string& name);

}  // namespace tpms::surface
