// tpms_dem calibrate: the powder tests run in the engine. --test heap (the default): the
// fixed-base heap at every k_c and seed (PHYSICS.md §8), the table of angles and the CSV.
// --test orifice and --test hall: the discharge of a flat-bottomed container or of ASTM B213's
// funnel through a round orifice at every orifice width, k_c and seed (§9), its mass flow rate or
// its clog, Beverloo's fit per k_c and, for the funnel, the Hall time on it. --test
// apparent-density: the poured packing fraction per k_c and seed (§10). --angle, --hall and
// --apparent-density: a measured angle of repose, a datasheet's Hall time or apparent density
// read as k_c on the curve of this call's runs or of an earlier call's CSV (--results), and with
// the angle and the Hall time both, whether they agree on one k_c.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "calibration/beverloo_fit.hpp"
#include "calibration/heap_test.hpp"
#include "calibration/kc_match.hpp"
#include "calibration/kc_results.hpp"
#include "calibration/orifice_test.hpp"
#include "calibration/poured_test.hpp"
#include "commands.hpp"
#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/number_list.hpp"
#include "common/number_text.hpp"
#include "common/output_file.hpp"
#include "common/units.hpp"
#include "config_options.hpp"
#include "dem/simulation_config.hpp"
#include "evacuation/progress_bar.hpp"

namespace tpms::cli {
namespace {

// A comma list of distinct values, sorted; `what` names the option.
std::vector<double> distinct_sorted(const std::string& text, const std::string& what, const std::string& noun) {
  std::vector<double> values = number_list(text, what + " list", {.noun = noun});
  std::sort(values.begin(), values.end());
  if (values.empty() || std::adjacent_find(values.begin(), values.end()) != values.end())
    throw Error(what + " list '" + text + "' must name each value once");
  return values;
}

// The config of each k_c's (outer) and seed's (inner) bed: c itself, or where c's bed is poured
// the bed poured at that k_c from that seed (PHYSICS.md §10), all poured before any run, so that
// no pour fails once a run is made.
std::vector<std::vector<config::SceneConfig>> beds(const config::SceneConfig& c, const std::vector<double>& kc_values,
                                                   const std::vector<std::uint64_t>& seed_values, int threads) {
  std::vector<std::vector<config::SceneConfig>> out;
  for (const double kc : kc_values) {
    out.emplace_back();
    for (const std::uint64_t seed : seed_values)
      out.back().push_back(with_poured_packing(c, joules_per_m3(kc), seed, threads));
  }
  return out;
}

std::vector<calibration::SeedsAtKc> heaps(const config::SceneConfig& c, const std::string& config_path,
                                          const std::vector<double>& kc_values,
                                          const std::vector<std::uint64_t>& seed_values,
                                          const calibration::HeapTestOptions& o, const std::string& out, int threads) {
  const auto bed = beds(c, kc_values, seed_values, threads);
  std::printf("heap test (PHYSICS.md §8): base radius %g d_p, column %g base radii high, material and bed of %s\n",
              o.base_radius_dp, o.column_height, config_path.c_str());
  std::printf("kc_kJ_per_m3 seed angle_deg apex_over_d heap_spheres column_spheres t_end_s at_rest stands wall_s\n");
  std::string csv =
      "kc_kJ_per_m3,seed,angle_deg,apex_over_d,heap_spheres,column_spheres,t_end_s,at_rest,stands,wall_s\n";
  std::vector<calibration::SeedsAtKc> curve;
  for (std::size_t i = 0; i < kc_values.size(); ++i) {
    const double kc = kc_values[i];
    calibration::SeedsAtKc at{joules_per_m3(kc), {}};
    for (std::size_t s = 0; s < seed_values.size(); ++s) {
      const std::uint64_t seed = seed_values[s];
      evacuation::ProgressBar bar("heap k_c " + exact(kc) + " seed " + std::to_string(seed));
      const calibration::HeapTestResult r = calibration::run_heap_test(
          bed[i][s], joules_per_m3(kc), seed, o, threads,
          [&](double t, double end) { bar.update(t / end, "t = " + exact(std::round(t * 1e4) / 1e4) + " s"); });
      bar.finish();
      char row[256];
      std::snprintf(row, sizeof row, "%g,%llu,%.4f,%.4f,%zu,%zu,%.4f,%s,%s,%.1f", kc,
                    static_cast<unsigned long long>(seed), r.angle.degrees, r.angle.apex / c.diameter, r.angle.spheres,
                    r.column, r.time, r.at_rest ? "true" : "false", r.stands ? "true" : "false", r.seconds);
      csv += std::string(row) + "\n";
      std::string line = row;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::printf("%s%s%s\n", line.c_str(),
                  r.stands ? "   (the column stands: cohesion holds a steep face, reported as 90 deg)" : "",
                  r.at_rest ? "" : "   (not at rest by the end: the angle is that of a moving heap)");
      std::fflush(stdout);
      at.values.push_back(r.angle.degrees);
    }
    curve.push_back(at);
  }
  write_text_atomically(out, csv);
  std::printf("\nk_c (kJ/m^3)  angle of repose (deg), mean +- sd over %zu packing(s)\n", seed_values.size());
  for (const calibration::SeedsAtKc& a : curve)
    std::printf("%12g  %.2f +- %.2f\n", kilojoules_per_m3(a.kc), a.mean(), a.sd());
  std::printf("wrote %s\n", out.c_str());
  return curve;
}

std::string number_or_empty(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The poured beds' rows, and per k_c the mean and sample standard deviation of their packing
// fractions over the seeds.
std::vector<calibration::SeedsAtKc> poured(const config::SceneConfig& c, const std::string& config_path,
                                           const std::vector<double>& kc_values,
                                           const std::vector<std::uint64_t>& seed_values,
                                           const calibration::PouredTestOptions& o, const std::string& out,
                                           int threads) {
  calibration::check_poured_options(o);
  std::printf(
      "poured test (PHYSICS.md §10): a cloud at phi %g, %g container diameters high, settles in a container %g d_p "
      "wide; material and bed of %s\n",
      o.cloud_fraction, o.cloud_height, o.container_dp, config_path.c_str());
  const std::string header =
      "kc_kJ_per_m3,seed,container_over_d,spheres,packing_fraction,apparent_density_g_per_cm3,bed_height_dp,t_end_s,"
      "at_rest,wall_s";
  std::printf("%s\n", header.c_str());
  std::string csv = header + "\n";
  const double solid = c.material.density / 1e3;  // g/cm³
  std::vector<calibration::SeedsAtKc> curve;
  for (const double kc : kc_values) {
    calibration::SeedsAtKc at{joules_per_m3(kc), {}};
    for (const std::uint64_t seed : seed_values) {
      evacuation::ProgressBar bar("poured k_c " + exact(kc) + " seed " + std::to_string(seed));
      const calibration::PouredTestResult r = calibration::run_poured_test(
          c, joules_per_m3(kc), seed, o, threads,
          [&](std::size_t spheres, std::int64_t steps) {
            std::fprintf(stderr, "poured k_c %g kJ/m^3, seed %llu: %zu spheres, at most %lld steps\n", kc,
                         static_cast<unsigned long long>(seed), spheres, static_cast<long long>(steps));
          },
          [&](double f) { bar.update(f, ""); });
      bar.finish();
      char row[256];
      std::snprintf(row, sizeof row, "%g,%llu,%g,%zu,%.4f,%.4f,%.2f,%.4f,%s,%.1f", kc,
                    static_cast<unsigned long long>(seed), o.container_dp, r.spheres, r.packing_fraction,
                    r.packing_fraction * solid, r.bed_height_dp, r.time, r.at_rest ? "true" : "false", r.seconds);
      csv += std::string(row) + "\n";
      std::string line = row;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::printf("%s%s\n", line.c_str(), r.at_rest ? "" : "   (not at rest by the end: a bed still settling)");
      std::fflush(stdout);
      at.values.push_back(r.packing_fraction);
    }
    curve.push_back(at);
  }
  write_text_atomically(out, csv);
  std::printf("\nk_c (kJ/m^3)  poured packing fraction, mean +- sd over %zu packing(s)  apparent density (g/cm^3)\n",
              seed_values.size());
  for (const calibration::SeedsAtKc& a : curve)
    std::printf("%12g  %.4f +- %.4f  %.3f\n", kilojoules_per_m3(a.kc), a.mean(), a.sd(), a.mean() * solid);
  std::printf("wrote %s\n", out.c_str());
  return curve;
}

// The runs' rows, and per k_c with three flowing runs at two widths or more, Beverloo's fit and,
// for the Hall funnel, the time for 50 g through ASTM B213's orifice on that fit: the Hall times
// returned, one per k_c with a fit or with no run that flowed.
std::vector<calibration::HallAtKc> orifices(const config::SceneConfig& c, const std::string& config_path,
                                            const std::vector<double>& kc_values,
                                            const std::vector<std::uint64_t>& seed_values,
                                            const std::vector<double>& widths, const calibration::OrificeTestOptions& o,
                                            bool hall, const std::string& out, const std::string& fit_out,
                                            int threads) {
  for (const double width : widths) {  // every width's options are checked before the first run
    calibration::OrificeTestOptions one = o;
    one.orifice_dp = width;
    calibration::container_width(one, c.largest_diameter() / c.diameter);
  }
  const auto bed = beds(c, kc_values, seed_values, threads);
  std::printf(
      "%s (PHYSICS.md §9): fill %g container diameters, material and bed of %s; W over %g-%g of the "
      "column's mass discharged\n",
      hall ? "Hall funnel (ASTM B213's 60 degree cone and stem, orifices scaled)" : "flat-bottomed container",
      o.fill_height, config_path.c_str(), calibration::kWindowStart, calibration::kWindowEnd);
  const std::string header =
      "D_over_d,container_over_d,kc_kJ_per_m3,seed,d_p_m,column_spheres,packing_fraction,bulk_density_kg_per_m3,"
      "column_mass_kg,W_kg_per_s,W_early_kg_per_s,W_late_kg_per_s,discharged_spheres,discharged_mass_kg,clogged,"
      "clog_time_s,t_end_s,wall_s";
  std::printf("%s\n", header.c_str());
  std::string csv = header + "\n";
  std::string fits =
      "kc_kJ_per_m3,runs,flowing,C,C_se,k,k_se,a,b,bulk_density_kg_per_m3,hall_orifice_over_d,hall_s_per_50g,"
      "hall_s_low,hall_s_high\n";
  std::vector<calibration::HallAtKc> hall_curve;
  const double no_flow = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kc_values.size(); ++i) {
    const double kc = kc_values[i];
    std::vector<calibration::Discharge> flowing;
    double bulk = 0.0;
    std::size_t runs = 0;
    for (const double width : widths)
      for (std::size_t s = 0; s < seed_values.size(); ++s) {
        const std::uint64_t seed = seed_values[s];
        calibration::OrificeTestOptions one = o;
        one.orifice_dp = width;
        evacuation::ProgressBar bar("orifice " + exact(width) + " d_p k_c " + exact(kc) + " seed " +
                                    std::to_string(seed));
        const calibration::OrificeTestResult r = calibration::run_orifice_test(
            bed[i][s], joules_per_m3(kc), seed, one, threads,
            [&](std::size_t spheres, std::int64_t steps) {
              std::fprintf(stderr, "orifice %g d_p, k_c %g kJ/m^3, seed %llu: %zu spheres, at most %lld steps\n", width,
                           kc, static_cast<unsigned long long>(seed), spheres, static_cast<long long>(steps));
            },
            [&](double f) { bar.update(f, ""); });
        bar.finish();
        ++runs;
        if (std::isfinite(r.rate) && !r.clogged) {
          flowing.push_back({width, r.rate});
          bulk += r.packing_fraction * c.material.density;
        }
        char row[512];
        std::snprintf(row, sizeof row, "%g,%g,%g,%llu,%g,%zu,%.4f,%.1f,%.6g,%s,%s,%s,%zu,%.6g,%s,%s,%.4f,%.1f", width,
                      r.container_dp, kc, static_cast<unsigned long long>(seed), c.diameter, r.column,
                      r.packing_fraction, r.packing_fraction * c.material.density, r.column_mass,
                      number_or_empty(r.rate).c_str(), number_or_empty(r.rate_early).c_str(),
                      number_or_empty(r.rate_late).c_str(), r.discharged, r.discharged_mass,
                      r.clogged ? "true" : "false", r.clogged ? number_or_empty(r.clog_time).c_str() : "", r.time,
                      r.seconds);
        csv += std::string(row) + "\n";
        std::string line = row;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::printf(
            "%s%s\n", line.c_str(),
            r.clogged ? (std::isfinite(r.rate) ? "   (clogged after a steady flow)" : "   (no flow: clogged)") : "");
        std::fflush(stdout);
      }
    const double hall_dp = calibration::kHallOrifice / c.diameter;
    char row[512];
    std::set<double> flowing_widths;
    for (const calibration::Discharge& f : flowing) flowing_widths.insert(f.orifice_dp);
    if (flowing.size() < 3 || flowing_widths.size() < 2) {
      const std::string stuck = widths.back() < hall_dp
                                    ? "; Hall test: no flow through the simulated orifices, up to " +
                                          exact(widths.back()) + " d_p (ASTM's is " +
                                          exact(std::round(hall_dp * 10) / 10) +
                                          " d_p: the funnel itself is not measured)"
                                    : "; Hall test: no flow";
      std::printf("k_c = %g kJ/m^3: %zu of %zu runs flowed at %zu width(s): no Beverloo fit%s\n", kc, flowing.size(),
                  runs, flowing_widths.size(), hall && flowing.empty() ? stuck.c_str() : "");
      std::snprintf(row, sizeof row, "%g,%zu,%zu,,,,,,,,%.4g,%s,,", kc, runs, flowing.size(), hall_dp,
                    hall && flowing.empty() ? "no flow" : "");
      fits += std::string(row) + "\n";
      if (hall && flowing.empty()) hall_curve.push_back({joules_per_m3(kc), no_flow, no_flow, no_flow});
      continue;
    }
    bulk /= static_cast<double>(flowing.size());
    calibration::BeverlooFit f;
    try {
      f = calibration::fit_beverloo(flowing, c.diameter, bulk, dem::kGravity);
    } catch (const Error& e) {  // the runs' rows are kept
      std::printf("k_c = %g kJ/m^3: no Beverloo fit: %s\n", kc, e.what());
      std::snprintf(row, sizeof row, "%g,%zu,%zu,,,,,,,,%.4g,,,", kc, runs, flowing.size(), hall_dp);
      fits += std::string(row) + "\n";
      continue;
    }
    std::printf(
        "k_c = %g kJ/m^3: Beverloo fit over %zu flowing runs of %zu (rho_b = %.0f kg/m^3): C = %.3f +- %.3f, "
        "k = %.2f +- %.2f\n",
        kc, flowing.size(), runs, bulk, f.c, f.c_se, f.k, f.k_se);
    std::string hall_cells = ",,";
    if (hall) {
      const double t = calibration::kHallMass / f.rate(hall_dp), lo = calibration::kHallMass / f.rate(hall_dp, 1.0);
      const double hi_rate = f.rate(hall_dp, -1.0);
      const std::string hi = hi_rate > 0.0 ? number_or_empty(calibration::kHallMass / hi_rate) : "no flow";
      char shown[32];  // the upper end as the printed time's digits
      std::snprintf(shown, sizeof shown, "%.3g", hi_rate > 0.0 ? calibration::kHallMass / hi_rate : 0.0);
      const bool beyond = hall_dp > *flowing_widths.rbegin();
      std::printf("  Hall time for 50 g through ASTM B213's %.2f mm orifice (%.1f d_p): %.3g s (%.3g s to %s)%s\n",
                  calibration::kHallOrifice * 1e3, hall_dp, t, lo,
                  (hi_rate > 0.0 ? std::string(shown) + " s" : hi).c_str(),
                  beyond ? (", extrapolated along the fitted Beverloo law from the " + exact(*flowing_widths.begin()) +
                            "-" + exact(*flowing_widths.rbegin()) + " d_p orifices simulated")
                               .c_str()
                         : "");
      hall_cells = number_or_empty(t) + "," + number_or_empty(lo) + "," + hi;
      hall_curve.push_back({joules_per_m3(kc), t, lo, hi_rate > 0.0 ? calibration::kHallMass / hi_rate : no_flow});
    }
    std::snprintf(row, sizeof row, "%g,%zu,%zu,%.6g,%.3g,%.6g,%.3g,%.8g,%.8g,%.1f,%.4g,", kc, runs, flowing.size(), f.c,
                  f.c_se, f.k, f.k_se, f.a, f.b, bulk, hall_dp);
    fits += std::string(row) + hall_cells + "\n";
  }
  write_text_atomically(out, csv);
  write_text_atomically(fit_out, fits);
  std::printf("wrote %s and %s\n", out.c_str(), fit_out.c_str());
  return hall_curve;
}

// A k_c in kJ/m³ to two decimals, or where a band's edge does not reach the measured value.
std::string kj(const std::optional<double>& v) {
  if (!v) return "beyond the range";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", kilojoules_per_m3(*v));
  return text;
}

std::vector<calibration::KcPoint> points_of(const auto& curve) {
  std::vector<calibration::KcPoint> points;
  for (const auto& a : curve) points.push_back(a.point());
  return points;
}

// A reading's line: "<what>: k_c = X kJ/m^3 (<how>; A to B kJ/m^3 from <band>)".
void print_match(const std::string& what, const calibration::KcMatch& m, const char* how, const char* band) {
  std::printf("%s: k_c = %.2f kJ/m^3 (%s; %s to %s kJ/m^3 from %s)\n", what.c_str(), kilojoules_per_m3(m.kc), how,
              kj(m.kc_low).c_str(), kj(m.kc_high).c_str(), band);
}

// `beyond` ends the error of a value off the curve: how to get a longer one.
calibration::KcRange read_angle(const std::vector<calibration::SeedsAtKc>& curve, double angle,
                                const std::string& beyond) {
  const std::vector<calibration::KcPoint> points = points_of(curve);
  const std::optional<calibration::KcMatch> m = calibration::match_kc(points, angle);
  if (!m) {
    double lo = points.front().value, hi = lo;
    for (const calibration::KcPoint& p : points) lo = std::min(lo, p.value), hi = std::max(hi, p.value);
    throw Error("measured angle " + exact(angle) + " deg is outside the heap test's range, " +
                exact(std::round(lo * 100) / 100) + " to " + exact(std::round(hi * 100) / 100) + " deg over k_c " +
                exact(kilojoules_per_m3(curve.front().kc)) + " to " + exact(kilojoules_per_m3(curve.back().kc)) +
                " kJ/m^3: " + beyond);
  }
  print_match("measured angle " + exact(angle) + " deg", *m, "mean curve", "mean +- sd");
  return calibration::reading_range(points, *m);
}

// On the flow rate of 50 g, a clogged funnel flowing at zero (kc_match.hpp).
calibration::KcRange read_hall(const std::vector<calibration::HallAtKc>& curve, double seconds,
                               const std::string& beyond) {
  const std::vector<calibration::KcPoint> points = points_of(curve);
  const std::optional<calibration::KcMatch> m = calibration::match_kc(points, calibration::kHallMass / seconds);
  if (!m) {
    std::string times;
    for (const calibration::HallAtKc& h : curve)
      times += (times.empty() ? "" : ", ") +
               (h.flows() ? exact(std::round(h.seconds * 10) / 10) + " s" : std::string("no flow")) + " at " +
               exact(kilojoules_per_m3(h.kc));
    throw Error("Hall time " + exact(seconds) + " s is outside the Hall test's range (" + times +
                " kJ/m^3): " + beyond);
  }
  print_match("Hall time " + exact(seconds) + " s per 50 g", *m, "on the Hall times", "the fits' standard errors");
  const calibration::KcRange r = calibration::reading_range(points, *m, true);
  const calibration::KcRange band = calibration::reading_range(points, *m);
  if (r.low != band.low || r.high != band.high)
    std::printf(
        "  its range reaches the straight line from the last k_c that flows to the first where the funnel "
        "clogs, which no run measured: the powder's k_c lies from %.2f to %.2f kJ/m^3\n",
        kilojoules_per_m3(r.low), kilojoules_per_m3(r.high));
  return r;
}

// A datasheet's apparent density as the poured packing fraction φ = ρ_a / ρ_s, read as k_c on the
// poured test's curve, beside the scene's bed.
void read_density(const std::vector<calibration::SeedsAtKc>& curve, double g_per_cm3, const config::SceneConfig& c,
                  const std::string& beyond) {
  const double solid = c.material.density / 1e3, phi = g_per_cm3 / solid;
  std::printf("apparent density %g g/cm^3 of a %g g/cm^3 solid: poured phi = %.4f", g_per_cm3, solid, phi);
  if (c.poured_packing) std::printf("; the scene's bed is poured (bed.packing_fraction = \"poured\")\n");
  else
    std::printf("; the scene's bed is packed at phi = %.4f (%+.1f %% against it)\n", c.packing_fraction,
                100.0 * (c.packing_fraction / phi - 1.0));
  std::fflush(stdout);  // before an error of the reading
  const std::optional<calibration::KcMatch> m = calibration::match_kc(points_of(curve), phi);
  if (!m) {
    std::string values;
    for (const calibration::SeedsAtKc& a : curve)
      values += (values.empty() ? "" : ", ") + exact(std::round(a.mean() * 1e4) / 1e4) + " at " +
                exact(kilojoules_per_m3(a.kc));
    throw Error("apparent density " + exact(g_per_cm3) + " g/cm^3 (phi " + exact(std::round(phi * 1e4) / 1e4) +
                ") is outside the poured test's range (phi " + values + " kJ/m^3): " + beyond);
  }
  print_match("apparent density " + exact(g_per_cm3) + " g/cm^3", *m, "mean curve", "mean +- sd");
}

// Whether an angle and a Hall time of one powder give one k_c: their ranges overlap.
void compare_readings(const calibration::KcRange& angle, const calibration::KcRange& hall) {
  if (const std::optional<calibration::KcRange> both = calibration::overlap(angle, hall))
    std::printf("the angle and the Hall time agree on one k_c: %.2f to %.2f kJ/m^3 is inside both ranges\n",
                kilojoules_per_m3(both->low), kilojoules_per_m3(both->high));
  else
    std::printf(
        "the angle and the Hall time do not agree on one k_c: the angle gives %.2f to %.2f kJ/m^3, the Hall time "
        "%.2f to %.2f kJ/m^3 (this material model does not give the powder both; another rolling_friction or "
        "friction in [material] may)\n",
        kilojoules_per_m3(angle.low), kilojoules_per_m3(angle.high), kilojoules_per_m3(hall.low),
        kilojoules_per_m3(hall.high));
}

}  // namespace

Command add_calibrate(CLI::App& app, const Context&) {
  struct Options {
    std::string config = default_scene(), test = "heap", seeds = "1,2,3";
    std::optional<std::string> kcs, out, widths, results;
    std::optional<double> angle, hall, density;
    calibration::HeapTestOptions heap;
    calibration::OrificeTestOptions orifice;
    calibration::PouredTestOptions poured;
    int threads = 0;
    ConfigOptions settings;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "the powder tests in the engine: k_c from an angle of repose (--test heap, PHYSICS.md §8), orifice discharge "
      "and the Hall funnel (--test orifice, --test hall, §9), the poured packing fraction (--test apparent-density, "
      "§10), and a datasheet's angle, Hall time or apparent density read as k_c");
  auto* config_file =
      cmd->add_option("--config", o->config, "scene config whose [material], [bed] and [run] time step the tests use")
          ->capture_default_str();
  auto* test = cmd->add_option("--test", o->test, "heap, orifice, hall or apparent-density")->capture_default_str();
  auto* kcs =
      cmd->add_option("--kc", o->kcs, "comma-separated k_c list (kJ/m^3; default 0,10,20,35,45 for heap, 0 otherwise)");
  auto* seeds = cmd->add_option("--seeds", o->seeds, "comma-separated packing seeds (the spread is the uncertainty)")
                    ->capture_default_str();
  cmd->add_option("--angle", o->angle,
                  "a measured angle of repose (deg): the k_c that matches it, on --test heap's runs or a heap CSV in "
                  "--results");
  cmd->add_option("--hall", o->hall,
                  "a datasheet's Hall flow time (s per 50 g, ASTM B213): the k_c that matches it, on --test hall's "
                  "runs or a Hall fit CSV in --results; with --angle, whether both agree");
  cmd->add_option("--apparent-density", o->density,
                  "a datasheet's apparent density (g/cm^3, ASTM B212): its poured packing fraction against the "
                  "scene's bed, and the k_c that matches it on --test apparent-density's runs or its CSV in --results");
  cmd->add_option("--results", o->results,
                  "comma-separated CSV files calibrate wrote before (a heap test's, a Hall test's _fit.csv, an "
                  "apparent-density test's): the curves --angle, --hall and --apparent-density are read on; no test "
                  "runs unless --test is given");
  auto* base =
      cmd->add_option("--base-radius", o->heap.base_radius_dp, "heap: base radius in d_p")->capture_default_str();
  auto* column = cmd->add_option("--column-height", o->heap.column_height, "heap: column height in base radii")
                     ->capture_default_str();
  auto* widths =
      cmd->add_option("--orifice", o->widths,
                      "orifice, hall: comma-separated orifice diameters D (d_p; default 10, and 8,11,14 for hall)");
  auto* container = cmd->add_option("--container", o->orifice.container_dp,
                                    "orifice, hall, apparent-density: container diameter (d_p; 0: max(2.5 D, D + 12) "
                                    "for orifice and hall, 20 for apparent-density)")
                        ->capture_default_str();
  auto* fill =
      cmd->add_option("--fill-height", o->orifice.fill_height, "orifice, hall: fill height in container diameters")
          ->capture_default_str();
  auto* run_time = cmd->add_option("--max-time", o->orifice.max_time,
                                   "orifice, hall, apparent-density: simulated time (s) before a run stops")
                       ->capture_default_str();
  auto* clog =
      cmd->add_option("--clog-time", o->orifice.clog_time, "orifice, hall: seconds with no sphere out: clogged")
          ->capture_default_str();
  auto* cloud_fraction = cmd->add_option("--cloud-fraction", o->poured.cloud_fraction,
                                         "apparent-density: packing fraction of the released cloud")
                             ->capture_default_str();
  auto* cloud_height = cmd->add_option("--cloud-height", o->poured.cloud_height,
                                       "apparent-density: the cloud's height in container diameters")
                           ->capture_default_str();
  auto* out = cmd->add_option("--out", o->out,
                              "CSV file to write, one row per run (default repose.csv, orifice.csv, hall.csv, "
                              "apparent-density.csv); orifice and hall also write its name with _fit before .csv, one "
                              "row per k_c");
  auto* threads = cmd->add_option("--threads", o->threads, "threads (default: all cores)");
  o->settings.add(*cmd, [](const config::Key&) { return false; });
  // The options each test takes beside the common ones.
  const std::map<std::string, std::vector<CLI::Option*>> test_options{
      {"heap", {base, column}},
      {"orifice", {widths, container, fill, run_time, clog}},
      {"hall", {widths, container, fill, run_time, clog}},
      {"apparent-density", {container, run_time, cloud_fraction, cloud_height}}};
  std::vector<CLI::Option*> run_only{kcs, seeds, out, threads};  // the options of any run
  for (const auto& [name, mine] : test_options)
    for (CLI::Option* x : mine)
      if (std::find(run_only.begin(), run_only.end(), x) == run_only.end()) run_only.push_back(x);
  return {
      cmd, [o, test, config_file, run_time, test_options, run_only] {
        if (o->threads < 0) throw Error("--threads " + std::to_string(o->threads) + " must be >= 0");
        if (!test_options.contains(o->test))
          throw Error("--test " + o->test + " is not allowed (allowed: heap, orifice, hall, apparent-density)");
        if (o->angle && !(*o->angle > 0.0 && *o->angle < 90.0))
          throw Error("--angle " + exact(*o->angle) + " deg is not allowed (allowed: 0 < angle < 90)");
        if (o->hall && !(*o->hall > 0.0 && std::isfinite(*o->hall)))
          throw Error("--hall " + exact(*o->hall) + " s is not allowed (allowed: a Hall flow time > 0 s per 50 g)");
        if (!(o->orifice.container_dp >= 0.0))
          throw Error("--container " + exact(o->orifice.container_dp) +
                      " d_p is not allowed (allowed: 0 for the test's own, or a diameter in d_p)");
        const bool run = !o->results || test->count() > 0;
        const bool heap = o->test == "heap", hall = o->test == "hall", density = o->test == "apparent-density";
        if (!run) {
          for (const CLI::Option* x : run_only)
            if (x->count() > 0)
              throw Error(x->get_name() + " is an option of a test run: with --results, give --test too");
        } else {
          const std::vector<CLI::Option*>& mine = test_options.at(o->test);
          for (const CLI::Option* x : run_only)
            if (x->count() > 0 && std::find(mine.begin(), mine.end(), x) == mine.end() &&
                std::any_of(test_options.begin(), test_options.end(), [&](const auto& t) {
                  return std::find(t.second.begin(), t.second.end(), x) != t.second.end();
                }))
              throw Error(x->get_name() + " is not an option of --test " + o->test);
          if (o->results && !((heap && o->angle) || (hall && o->hall) || (density && o->density)))
            throw Error("--test " + o->test +
                        " with --results: its runs would be read by no reading (it gives the curve of --angle for "
                        "heap, --hall for hall, --apparent-density for apparent-density)");
        }
        std::optional<config::SceneConfig> scene;  // read once, where a run or the density needs it
        const auto scene_config = [&]() -> const config::SceneConfig& {
          if (!scene) scene = config::read_scene_config(o->config, o->settings.settings());
          return *scene;
        };
        if (o->density) {
          const double solid = scene_config().material.density / 1e3;
          if (!(*o->density > 0.0 && *o->density < solid))
            throw Error("--apparent-density " + exact(*o->density) +
                        " g/cm^3 is not allowed (allowed: above 0, below the solid's " + exact(solid) +
                        " g/cm^3, [material] density)");
        }
        // The earlier results, one file of each kind at most, each read by a reading.
        std::optional<std::vector<calibration::SeedsAtKc>> heap_curve, poured_curve;
        std::optional<std::vector<calibration::HallAtKc>> hall_curve;
        std::string heap_file, hall_file, poured_file;
        double poured_solid = 0.0;  // g/cm³
        if (o->results) {
          const std::vector<std::string> files = split_list(*o->results);
          if (files.empty()) throw Error("--results '" + *o->results + "' names no file");
          for (const std::string& f : files) {
            const CsvTable t = CsvTable::read(f);
            const calibration::ResultsKind kind = calibration::results_kind(t);
            const auto unread = [&](const char* reading) {
              throw Error("--results " + f + " is read by " + reading + ", which is not given");
            };
            if (kind == calibration::ResultsKind::heap) {
              if (heap_curve) throw Error("--results names two heap tests' CSVs (allowed: one)");
              if (!o->angle) unread("--angle");
              heap_curve = calibration::heap_curve(t), heap_file = f;
            } else if (kind == calibration::ResultsKind::hall) {
              if (hall_curve) throw Error("--results names two Hall tests' fit CSVs (allowed: one)");
              if (!o->hall) unread("--hall");
              hall_curve = calibration::hall_curve(t), hall_file = f;
            } else {
              if (poured_curve) throw Error("--results names two apparent-density tests' CSVs (allowed: one)");
              if (!o->density) unread("--apparent-density");
              poured_curve = calibration::poured_curve(t), poured_file = f;
              poured_solid = calibration::poured_solid_density(t);
            }
          }
          if ((heap && heap_curve && run) || (hall && hall_curve && run) || (density && poured_curve && run))
            throw Error("--test " + o->test + " runs the curve --results also gives: give one of them");
        }
        // With --results alone only the apparent density is read against the scene (its solid, its bed).
        if (!run && !o->density && (config_file->count() > 0 || !o->settings.settings().empty()))
          throw Error(std::string(config_file->count() > 0 ? "--config" : "a config key") +
                      " is read by a test run or by --apparent-density: with --results alone it would be ignored");
        if (poured_curve) {
          const double solid = scene_config().material.density / 1e3;
          if (!(std::abs(poured_solid / solid - 1.0) < 1e-3))
            throw Error("--results " + poured_file + " was poured with a solid of " +
                        exact(std::round(poured_solid * 1e4) / 1e4) + " g/cm^3, the config's [material] density is " +
                        exact(solid) + " g/cm^3: give the config it was measured with");
        }
        const bool heap_runs = run && heap, hall_runs = run && hall, density_runs = run && density;
        if (o->angle && !heap_runs && !heap_curve)
          throw Error("--angle needs the heap test's curve: run --test heap, or give its CSV in --results");
        if (o->hall && !hall_runs && !hall_curve)
          throw Error("--hall needs the Hall test's curve: run --test hall, or give its _fit.csv in --results");
        if (o->density && !density_runs && !poured_curve)
          throw Error(
              "--apparent-density needs the apparent-density test's curve: run --test apparent-density, or give its "
              "CSV in --results");
        // The readings on the files come first: a value off their curves stops before any run.
        const auto on_file = [](const auto& curve, const std::string& file, const char* what) {
          if (curve.size() < 2)
            throw Error(std::string(what) + " needs a curve of at least two k_c values to read it on (" + file +
                        " has " + std::to_string(curve.size()) + ")");
          return "the curve of " + file + " ends there";
        };
        const std::string widen = "widen --kc";
        std::optional<calibration::KcRange> by_angle, by_hall;
        if (o->angle && heap_curve)
          by_angle = read_angle(*heap_curve, *o->angle, on_file(*heap_curve, heap_file, "--angle"));
        if (o->hall && hall_curve)
          by_hall = read_hall(*hall_curve, *o->hall, on_file(*hall_curve, hall_file, "--hall"));
        if (o->density && poured_curve)
          read_density(*poured_curve, *o->density, scene_config(),
                       on_file(*poured_curve, poured_file, "--apparent-density"));
        if (run) {
          const std::string out = o->out.value_or(heap ? "repose.csv" : o->test + ".csv");
          const std::string kcs = o->kcs.value_or(heap ? "0,10,20,35,45" : "0");
          const std::vector<double> kc_values = distinct_sorted(kcs, "--kc", "a cohesion energy density >= 0 (kJ/m^3)");
          const char* reading = heap   ? (o->angle ? "--angle" : nullptr)
                                : hall ? (o->hall ? "--hall" : nullptr)
                                       : (density && o->density ? "--apparent-density" : nullptr);
          if (reading && kc_values.size() < 2)
            throw Error(std::string(reading) + " needs at least two k_c values in --kc to match it");
          std::vector<std::uint64_t> seed_values;
          for (const std::int64_t v : integer_list(o->seeds, "--seeds list", {.noun = "a seed (an integer >= 0)"}))
            seed_values.push_back(static_cast<std::uint64_t>(v));
          if (std::filesystem::exists(out)) throw Error("'" + out + "' exists: give a new file for --out");
          const config::SceneConfig& c = scene_config();
          if (heap) {
            const std::vector<calibration::SeedsAtKc> curve =
                heaps(c, o->config, kc_values, seed_values, o->heap, out, o->threads);
            if (o->angle) by_angle = read_angle(curve, *o->angle, widen);
          } else if (density) {
            calibration::PouredTestOptions p = o->poured;
            if (o->orifice.container_dp > 0.0) p.container_dp = o->orifice.container_dp;  // 0: the test's own
            if (run_time->count() > 0) p.max_time = o->orifice.max_time;
            const std::vector<calibration::SeedsAtKc> curve =
                poured(c, o->config, kc_values, seed_values, p, out, o->threads);
            if (o->density) read_density(curve, *o->density, c, widen);
          } else {
            const std::vector<double> width_values =
                distinct_sorted(o->widths.value_or(hall ? "8,11,14" : "10"), "--orifice", "an orifice diameter (d_p)");
            const std::string stem = out.size() > 4 && out.ends_with(".csv") ? out.substr(0, out.size() - 4) : out;
            const std::string fit_out = stem + "_fit.csv";
            if (std::filesystem::exists(fit_out))
              throw Error("'" + fit_out + "' exists: give a new file for --out (its fit goes to " + fit_out + ")");
            calibration::OrificeTestOptions orifice = o->orifice;
            if (hall) {  // ASTM B213's cone and stem, the stem as long against its orifice as the standard's
              orifice.half_angle = calibration::kHallHalfAngle;
              orifice.stem = calibration::kHallStem / calibration::kHallOrifice;
            }
            const std::vector<calibration::HallAtKc> times =
                orifices(c, o->config, kc_values, seed_values, width_values, orifice, hall, out, fit_out, o->threads);
            if (hall && o->hall) {
              if (times.size() < 2)
                throw Error("--hall: only " + std::to_string(times.size()) +
                            " k_c value(s) gave a Hall time or no flow: no curve to read it on");
              by_hall = read_hall(times, *o->hall, widen);
            }
          }
        }
        if (by_angle && by_hall) compare_readings(*by_angle, *by_hall);
        return 0;
      }};
}

}  // namespace tpms::cli
