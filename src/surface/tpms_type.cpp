#include "surface/tpms_type.hpp"

#include "common/error.hpp"

namespace tpms::surface {

std::string_view type_name(TpmsType type) {
  switch (type) {
    case TpmsType::SchwarzP: return "schwarz_p";
    case TpmsType::Gyroid: return "gyroid";
    case TpmsType::Diamond: return "diamond";
    case TpmsType::IWP: return "iwp";
    case TpmsType::FRD: return "frd";
    case TpmsType::I2Y: return "i2y";
  }
  return "?";
}

std::string_view type_label(TpmsType type) {
  switch (type) {
    case TpmsType::SchwarzP: return "Schwarz-P";
    case TpmsType::Gyroid: return "Gyroid";
    case TpmsType::Diamond: return "Diamond";
    case TpmsType::IWP: return "I-WP";
    case TpmsType::FRD: return "F-RD";
    case TpmsType::I2Y: return "I2-Y**";
  }
  return "?";
}

TpmsType parse_type(const std::string& name) {
  if (name == "p") return TpmsType::SchwarzP;
  for (TpmsType type : kAllTypes) {
    if (name == type_name(type)) return type;
  }
  throw Error("unknown TPMS type '" + name + "' (valid: schwarz_p (alias p), gyroid, diamond, iwp, frd, i2y)");
}

}  // namespace tpms::surface
