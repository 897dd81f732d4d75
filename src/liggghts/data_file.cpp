#include "liggghts/data_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/output_file.hpp"

namespace tpms::liggghts {

using dem::ParticleInit;

std::string lammps_units_name(LammpsUnits units) { return units == LammpsUnits::Micro ? "micro" : "si"; }

LammpsUnits parse_lammps_units(const std::string& name) {
  if (name == "si") return LammpsUnits::Si;
  if (name == "micro") return LammpsUnits::Micro;
  throw Error("units '" + name + "' are not supported (allowed: si, micro)");
}

void write_lammps_data(const std::filesystem::path& path, const LammpsData& data, const std::string& description,
                       const LammpsWriteTypes& types) {
  if (types.mobile < 1 || types.frozen < 1 || types.mobile == types.frozen)
    throw Error("data file atom types: mobile " + std::to_string(types.mobile) + " and frozen " +
                std::to_string(types.frozen) + " must be two different types >= 1");
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "LIGGGHTS data file: %s\n\n%zu atoms\n%d atom types\n\n", description.c_str(),
                 data.particles.size(), std::max(types.mobile, types.frozen));
    std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", data.box_lo.x(),
                 data.box_hi.x(), data.box_lo.y(), data.box_hi.y(), data.box_lo.z(), data.box_hi.z());
    for (const ParticleInit& p : data.particles)
      std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id),
                   p.frozen ? types.frozen : types.mobile, 2.0 * p.radius, data.density, p.x.x(), p.x.y(), p.x.z());
    std::fprintf(f, "\nVelocities\n\n");
    for (const ParticleInit& p : data.particles) {
      const Vec3 v = p.frozen ? Vec3::Zero() : p.v, w = p.frozen ? Vec3::Zero() : p.omega;
      std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id), v.x(), v.y(), v.z(),
                   w.x(), w.y(), w.z());
    }
  });
}

namespace {

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream s(text);
  for (std::string w; s >> w;) words.push_back(w);
  return words;
}

std::string joined(const std::vector<std::string>& words, std::size_t from = 0) {
  std::string s;
  for (std::size_t i = from; i < words.size(); ++i) s += (i > from ? " " : "") + words[i];
  return s;
}

// The whole word must be the number ('+' allowed in front, as C's strtod allows).
bool parse_number(const std::string& word, double& value) {
  const char* begin = word.data() + (word.size() > 1 && word[0] == '+');
  const char* end = word.data() + word.size();
  const auto [rest, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && rest == end && std::isfinite(value);
}

bool parse_integer(const std::string& word, long long& value) {
  const char* begin = word.data() + (word.size() > 1 && word[0] == '+');
  const char* end = word.data() + word.size();
  const auto [rest, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && rest == end;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string type_list(const std::vector<int>& types) {
  std::string s;
  for (int t : types) s += (s.empty() ? "" : ",") + std::to_string(t);
  return s;
}

// The section names LAMMPS/LIGGGHTS know besides Atoms and Velocities.
bool other_lammps_section(const std::string& name) {
  // clang-format off
  static const std::set<std::string> names = {
      "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies", "Bonds", "Angles", "Dihedrals", "Impropers",
      "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs", "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs",
      "BondBond Coeffs", "BondAngle Coeffs", "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs",
      "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs", "BondBond13 Coeffs", "AngleAngle Coeffs"};
  // clang-format on
  return names.count(name) > 0;
}

class Reader {
 public:
  Reader(const std::filesystem::path& path, const LammpsReadOptions& o) : path_(path), o_(o) {
    for (int t : o.frozen_types)
      if (t < 1) throw Error("frozen atom type " + std::to_string(t) + " must be >= 1");
    for (int t : o.mobile_types) {
      if (t < 1) throw Error("mobile atom type " + std::to_string(t) + " must be >= 1");
      if (std::count(o.frozen_types.begin(), o.frozen_types.end(), t))
        throw Error("atom type " + std::to_string(t) + " cannot be both frozen and mobile");
    }
    const bool micro = o.units == LammpsUnits::Micro;
    length_divisor_ = micro ? 1e6 : 1.0;  // µm -> m, an exact integer as in common/units
    density_factor_ = micro ? 1e3 : 1.0;  // pg/µm³ -> kg/m³
    omega_factor_ = micro ? 1e6 : 1.0;    // rad/µs -> rad/s; µm/µs is m/s already
  }

  LammpsData read() {
    std::ifstream in(path_);
    if (!in) throw Error("cannot open the data file '" + path_.string() + "'");
    std::string line;
    if (!std::getline(in, line)) fail("the file is empty (the first line is a title)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    data_.title = line;
    while (std::getline(in, line)) {
      ++number_;
      std::string comment;
      if (const auto hash = line.find('#'); hash != std::string::npos) {
        comment = line.substr(hash + 1);
        line.erase(hash);
      }
      const std::vector<std::string> words = words_of(line);
      if (words.empty()) continue;
      // A section name starts with a letter; anything that starts like a number is a data line.
      if (std::isalpha(static_cast<unsigned char>(words[0][0]))) {
        start_section(joined(words), comment);
        continue;
      }
      if (section_ == Section::Header) header_line(words);
      else if (section_ == Section::Atoms) atom_line(words);
      else velocity_line(words);
    }
    if (section_ == Section::Header) end_header();
    end_section();
    if (!atoms_seen_) fail("no Atoms section");
    return std::move(data_);
  }

 private:
  enum class Section { Header, Atoms, Velocities };

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("data file '" + path_.string() + "' line " + std::to_string(number_) + ": " + why);
  }

  void header_line(const std::vector<std::string>& w) {
    const std::string side = w.size() == 4 ? w[2] + " " + w[3] : "";
    const bool box_side = side == "xlo xhi" || side == "ylo yhi" || side == "zlo zhi";
    const std::string key = box_side ? side : joined(w, 1);
    if (!seen_keys_.insert(key).second) fail("a second '" + key + "' line in the header");
    long long n;
    if (key == "atoms") {
      if (!parse_integer(w[0], n) || n < 0) fail("'" + w[0] + " atoms': the atom count must be an integer >= 0");
      n_atoms_ = n;
    } else if (key == "atom types") {
      if (!parse_integer(w[0], n) || n < 1 || n > 1000000)
        fail("'" + w[0] + " atom types': the type count must be an integer >= 1");
      n_types_ = static_cast<int>(n);
    } else if (box_side) {
      const int axis = w[2][0] - 'x';
      double lo, hi;
      if (!parse_number(w[0], lo) || !parse_number(w[1], hi) || !(lo < hi))
        fail("'" + joined(w) + "': expected two numbers lo < hi");
      box_lo_[axis] = lo, box_hi_[axis] = hi;
      box_set_[axis] = true;
    } else if (key.find("xy xz yz") != std::string::npos) {
      fail("a triclinic box ('xy xz yz') cannot hold a TPMS cell: the box must be orthogonal");
    } else {
      fail("unknown header line '" + joined(w) +
           "' (an atom_style granular header has 'N atoms', 'N atom types' and 'lo hi xlo xhi', 'ylo yhi', "
           "'zlo zhi')");
    }
  }

  void end_header() {
    if (n_atoms_ < 0) fail("the header has no 'N atoms' line");
    if (n_types_ < 0) fail("the header has no 'N atom types' line");
    for (int a = 0; a < 3; ++a)
      if (!box_set_[a])
        fail(std::string("the header has no 'lo hi ") + char('x' + a) + "lo " + char('x' + a) + "hi' line");
    data_.atom_types = n_types_;
    data_.box_lo = Vec3(box_lo_[0], box_lo_[1], box_lo_[2]) / length_divisor_;
    data_.box_hi = Vec3(box_hi_[0], box_hi_[1], box_hi_[2]) / length_divisor_;
  }

  void end_section() {
    if (section_ == Section::Atoms && lines_ != n_atoms_)
      fail("the Atoms section holds " + std::to_string(lines_) + " atoms, the header announces " +
           std::to_string(n_atoms_));
    if (section_ == Section::Velocities && lines_ != n_atoms_)
      fail("the Velocities section holds " + std::to_string(lines_) + " lines, the header announces " +
           std::to_string(n_atoms_) + " atoms");
  }

  void start_section(const std::string& name, const std::string& comment) {
    if (section_ == Section::Header) end_header();
    else end_section();
    if (name == "Atoms") {
      if (atoms_seen_) fail("a second Atoms section");
      const std::vector<std::string> style = words_of(comment);  // "Atoms # granular"
      if (!style.empty() && style[0] != "granular" && style[0] != "sphere")
        fail("'Atoms # " + style[0] + "': the atom style must be granular (or sphere)");
      section_ = Section::Atoms;
      atoms_seen_ = true;
    } else if (name == "Velocities") {
      if (!atoms_seen_) fail("a Velocities section before the Atoms section");
      if (data_.has_velocities) fail("a second Velocities section");
      section_ = Section::Velocities;
      data_.has_velocities = true;
      has_velocity_.assign(data_.particles.size(), false);
    } else if (other_lammps_section(name)) {
      fail("section '" + name + "' is not read: an atom_style granular data file holds Atoms and Velocities only");
    } else {
      fail("unknown section '" + name + "' (expected Atoms or Velocities)");
    }
    lines_ = 0;
  }

  long long atom_id(const std::string& word) const {
    long long id;
    if (!parse_integer(word, id) || id < 1) fail("atom id '" + word + "' is not an integer >= 1");
    return id;
  }

  double column(const std::vector<std::string>& w, std::size_t k, const char* name) const {
    double v;
    if (!parse_number(w[k], v))
      fail("column " + std::to_string(k + 1) + " (" + name + ") '" + w[k] + "' is not a number");
    return v;
  }

  void atom_line(const std::vector<std::string>& w) {
    if (lines_ == n_atoms_)
      fail("more lines in the Atoms section than the " + std::to_string(n_atoms_) + " atoms the header announces");
    if (w.size() != 7 && w.size() != 10)
      fail("expected 7 columns 'id type diameter density x y z' (10 with image flags), found " +
           std::to_string(w.size()));
    const long long id = atom_id(w[0]);
    long long type;
    if (!parse_integer(w[1], type)) fail("atom type '" + w[1] + "' is not an integer");
    if (type < 1 || type > n_types_)
      fail("atom type " + w[1] + " is not one of the header's " + std::to_string(n_types_) + " atom types");
    const double diameter = column(w, 2, "diameter"), density = column(w, 3, "density");
    const double x[3] = {column(w, 4, "x"), column(w, 5, "y"), column(w, 6, "z")};
    for (std::size_t k = 7; k < w.size(); ++k) {
      long long image;
      if (!parse_integer(w[k], image)) fail("image flag '" + w[k] + "' is not an integer");
    }
    if (!(diameter > 0)) fail("diameter " + w[2] + " must be > 0");
    if (!(density > 0)) fail("density " + w[3] + " must be > 0");
    if (lines_ > 0 && density != density_)
      fail("density " + w[3] + " differs from the first atom's " + number_text(density_) +
           ": all atoms must share one density");
    density_ = density;
    for (int a = 0; a < 3; ++a)
      if (x[a] < box_lo_[a] || x[a] > box_hi_[a])
        fail("atom " + w[0] + " at (" + w[4] + ", " + w[5] + ", " + w[6] + ") lies outside the box (" + char('x' + a) +
             " in [" + number_text(box_lo_[a]) + ", " + number_text(box_hi_[a]) + "])");
    const auto has = [](const std::vector<int>& list, long long t) {
      return std::count(list.begin(), list.end(), t) > 0;
    };
    const bool frozen = has(o_.frozen_types, type);
    const bool mobile = o_.mobile_types.empty() ? !frozen : has(o_.mobile_types, type);
    if (!frozen && !mobile)
      fail("atom type " + w[1] + " is neither frozen (types " + type_list(o_.frozen_types) + ") nor mobile (types " +
           (o_.mobile_types.empty() ? std::string("all others") : type_list(o_.mobile_types)) + ")");
    const auto [it, fresh] = index_.emplace(id, data_.particles.size());
    if (!fresh)
      fail("atom id " + w[0] + " appears twice (first on line " + std::to_string(data_.line[it->second]) + ")");
    ParticleInit p{id, Vec3(x[0], x[1], x[2]) / length_divisor_, 0.5 * (diameter / length_divisor_), frozen};
    data_.particles.push_back(p);
    data_.type.push_back(static_cast<int>(type));
    data_.line.push_back(number_);
    data_.density = density * density_factor_;
    ++lines_;
  }

  void velocity_line(const std::vector<std::string>& w) {
    if (lines_ == n_atoms_)
      fail("more lines in the Velocities section than the " + std::to_string(n_atoms_) + " atoms the header announces");
    if (w.size() != 7) fail("expected 7 columns 'id vx vy vz wx wy wz', found " + std::to_string(w.size()));
    const long long id = atom_id(w[0]);
    const auto it = index_.find(id);
    if (it == index_.end()) fail("a velocity for atom id " + w[0] + ", which the Atoms section does not hold");
    if (has_velocity_[it->second]) fail("a second velocity for atom id " + w[0]);
    has_velocity_[it->second] = true;
    static const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    double v[6];
    for (int k = 0; k < 6; ++k) v[k] = column(w, k + 1, names[k]);
    ParticleInit& p = data_.particles[it->second];
    p.v = Vec3(v[0], v[1], v[2]);
    p.omega = Vec3(v[3], v[4], v[5]) * omega_factor_;
    ++lines_;
  }

  std::filesystem::path path_;
  LammpsReadOptions o_;
  double length_divisor_, density_factor_, omega_factor_;
  LammpsData data_;
  int number_ = 1;  // the title is line 1
  long long n_atoms_ = -1;
  int n_types_ = -1;
  double box_lo_[3] = {}, box_hi_[3] = {};
  bool box_set_[3] = {};
  std::set<std::string> seen_keys_;
  Section section_ = Section::Header;
  bool atoms_seen_ = false;
  long long lines_ = 0;
  double density_ = 0.0;  // as written
  std::map<long long, std::size_t> index_;
  std::vector<bool> has_velocity_;
};

}  // namespace

LammpsData read_lammps_data(const std::filesystem::path& path, const LammpsReadOptions& options) {
  return Reader(path, options).read();
}

}  // namespace tpms::liggghts
