// Verification against NASA's NESC atmospheric check cases 1, 4, 6 and 9 (NASA/TM-2015-218675,
// Murri, Jackson and Shelton, 2015; reference data in tests/data/nesc/, see the README there).
//
// Criterion: at every 0.1 s up to 30 s, height, latitude/longitude (as a horizontal distance) and
// North-East-Down velocity lie within the spread of SIMs 04-06 of their median, plus 0.01 ft
// (0.001 ft/s for velocity). At each reference time t:
//  - median and spread (max - min) of the three simulations' values;
//  - height and each NED velocity component: |ours - median| <= spread + 0.01 ft (0.001 ft/s);
//  - horizontal position: the distance from our (latitude, longitude) to the (median latitude,
//    median longitude) <= the largest pairwise distance between the three simulations + 0.01 ft.
//    Distances in the local tangent plane at the median point and median height,
//    dn = dlat (M + h), de = dlon (N + h) cos(lat), with the meridian and prime-vertical radii M, N
//    of the case's planet. The distances involved are below a foot, where this approximation's
//    error (of order d^2/R) is far below 1e-9 ft.
// SIM 05 writes every 0.01 s with float32 time stamps; every simulation's row is taken at the
// nearest time stamp (|dt| < 0.002 s). Our samples are matched the same way.
//
// Sanity check of the US 1976 atmosphere along the way: temperature and density at t = 0 and 30 s
// within the spread of SIMs 04-06 of their median plus 1e-4 K and 5e-6 relative. The temperature
// allowance covers what the height allowance lets move (6.5 K/km x a few mm = 3e-5 K). The density
// allowance covers the reference simulations' English-unit constants: their sea-level density is
// 0.0023769 slug/ft^3 (SIMs 05, 06; 1.2250033-1.2250039 kg/m^3) against the SI standard's
// p0 M0 / (R* T0) = 1.2249992 kg/m^3 that we use, 3.4e-6 relative. Mistakes in the model are far
// larger (geometric height taken as geopotential: 1.6e-3 at 9144 m).
//
// Reading the references: SIMs 04 and 06 are read with io::read_numeric_csv. SIM 05 repeats its
// last column name (feVelocity_ft_s_Z), which that reader refuses on purpose ("duplicate column
// name"); for such a file the header is split here instead and every name kept, so that index_of
// finds the first occurrence, and the numbers are parsed with io::parse_finite_double, as the
// reader does.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "ascent/io/csv.hpp"
#include "ascent/io/input_error.hpp"
#include "ascent/io/mission_file.hpp"
#include "ascent/io/text_file.hpp"
#include "ascent/simulation/simulation.hpp"
#include "ascent/verification/suite.hpp"

namespace ascent::verification {

namespace {

constexpr double kFt = 0.3048;                                  // m per ft, exact
constexpr double kSlugPerFt3 = 14.5939029 / (kFt * kFt * kFt);  // kg/m³ per slug/ft³
constexpr double kRankinePerKelvin = 1.8;
constexpr int kGridPoints = 301;  // t = 0, 0.1, …, 30 s
constexpr double kGridStep_s = 0.1;
constexpr double kMatch_s = 0.002;  // nearest row or sample within this of a grid time

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view f = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r'))
      f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// Minimal reader for a plain numeric CSV whose header may repeat a name. Throws io::InputError.
io::NumericTable read_csv_allowing_duplicate_names(const std::filesystem::path& file) {
  std::ifstream in = io::open_input(file);
  io::NumericTable t;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::vector<std::string_view> fields = split_commas(raw);
    if (fields.size() == 1 && fields.front().empty()) continue;
    if (t.columns.empty()) {
      for (std::string_view f : fields) t.columns.emplace_back(f);
      t.header_line = line_no;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw io::InputError(file, line_no, 0,
                           "expected " + std::to_string(t.columns.size()) + " fields, found " +
                               std::to_string(fields.size()));
    std::vector<double> row(fields.size(), 0.0);
    for (std::size_t j = 0; j < fields.size(); ++j)
      if (!io::parse_finite_double(fields[j], row[j]))
        throw io::InputError(file, line_no, 0,
                             "expected a number, found '" + std::string(fields[j]) + "'");
    t.rows.push_back(std::move(row));
    t.line_of_row.push_back(line_no);
  }
  if (t.rows.empty()) throw io::InputError(file, 0, 0, "no data rows");
  return t;
}

// One reference simulation's time history.
struct SimHistory {
  std::filesystem::path file;
  io::NumericTable table;
  std::size_t time_column = 0;

  std::size_t column(std::string_view name) const {
    const std::size_t j = table.index_of(name);
    if (j == io::NumericTable::npos)
      throw io::InputError(file, table.header_line, 0, "no column '" + std::string(name) + "'");
    return j;
  }

  // Value of column j on the row nearest in time to t_s; throws when no row lies within kMatch_s.
  double at(std::size_t j, double t_s) const {
    const auto& rows = table.rows;
    const auto it = std::lower_bound(
        rows.begin(), rows.end(), t_s,
        [this](const std::vector<double>& r, double t) { return r[time_column] < t; });
    std::size_t i = static_cast<std::size_t>(it - rows.begin());
    if (i == rows.size() ||
        (i > 0 && std::abs(rows[i - 1][time_column] - t_s) < std::abs(rows[i][time_column] - t_s)))
      --i;
    if (!(std::abs(rows[i][time_column] - t_s) < kMatch_s))
      throw io::InputError(file, 0, 0,
                           "no row within 0.002 s of t = " + format_number(t_s) + " s");
    return rows[i][j];
  }
};

SimHistory read_sim(const std::filesystem::path& file) {
  SimHistory h;
  h.file = file;
  try {
    h.table = io::read_numeric_csv(file, {"time"});
  } catch (const io::InputError& e) {
    if (e.message().find("duplicate column name") == std::string::npos) throw;
    h.table = read_csv_allowing_duplicate_names(file);
  }
  h.time_column = h.column("time");
  return h;
}

double median3(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

// The one entry of `dir` whose name starts with `prefix` (and ends with `suffix`).
std::filesystem::path find_entry(const std::filesystem::path& dir, const std::string& prefix,
                                 const std::string& suffix) {
  std::error_code ec;
  std::vector<std::filesystem::path> found;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      found.push_back(e.path());
  }
  if (ec) throw io::InputError(dir, 0, 0, "cannot read the folder: " + ec.message());
  if (found.size() != 1)
    throw io::InputError(dir, 0, 0,
                         "expected one entry named " + prefix + "*" + suffix + ", found " +
                             std::to_string(found.size()));
  return found.front();
}

// Horizontal distance (m) between two nearby points, local tangent plane at lat0 and height h.
double horizontal_distance_m(const Planet& p, double lat0_rad, double h_m, double dlat_rad,
                             double dlon_rad) {
  const double e2 = p.eccentricity_squared();
  const double s = std::sin(lat0_rad);
  const double w = std::sqrt(1.0 - e2 * s * s);
  const double meridian = p.equatorial_radius_m * (1.0 - e2) / (w * w * w);
  const double prime_vertical = p.equatorial_radius_m / w;
  return std::hypot(dlat_rad * (meridian + h_m),
                    dlon_rad * (prime_vertical + h_m) * std::cos(lat0_rad));
}

// The worst point is the one that uses most of its allowance (largest |error| / allowed); the
// difference |error| − allowed would always pick t = 0, where the three simulations agree exactly
// and the allowance is smallest.
void add_point(NescWorstPoint& w, double t, double our_value, double med, double spr, double err,
               double allow) {
  const double ratio = err / allow;
  ++w.points;
  if (!(err <= allow)) ++w.failures;
  if (w.points == 1 || ratio > w.used_fraction || std::isnan(ratio)) {
    w.used_fraction = ratio;
    w.margin = err - allow;
    w.time_s = t;
    w.ours = our_value;
    w.median = med;
    w.spread = spr;
    w.error = err;
    w.allowed = allow;
  }
  if (err > w.max_error || std::isnan(err)) {
    w.max_error = err;
    w.max_error_time_s = t;
  }
}

const Sample* nearest_sample(const std::vector<Sample>& trajectory, double t_s) {
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t_s,
                                   [](const Sample& s, double t) { return s.time_s < t; });
  const Sample* best = nullptr;
  if (it != trajectory.end()) best = &*it;
  if (it != trajectory.begin()) {
    const Sample* before = &*(it - 1);
    if (best == nullptr || std::abs(before->time_s - t_s) < std::abs(best->time_s - t_s))
      best = before;
  }
  return (best != nullptr && std::abs(best->time_s - t_s) < kMatch_s) ? best : nullptr;
}

// NOTE: snprintf, not operator+ on a literal, which trips GCC 12's false -Wrestrict.
std::string two_digits(int n) {
  char b[16];
  std::snprintf(b, sizeof b, "%02d", n);
  return b;
}

}  // namespace

bool NescComparison::pass() const {
  if (missing_samples != 0 || std::abs(final_time_s - 30.0) > 1e-9 || quantities.empty())
    return false;
  for (const NescWorstPoint& q : quantities)
    if (q.failures != 0 || !(q.margin <= 0.0)) return false;
  return true;
}

NescComparison compare_nesc_case(int case_number, const SuiteOptions& options) {
  NescComparison c;
  c.case_number = case_number;
  const std::string id = two_digits(case_number);
  c.mission = find_entry(options.examples_dir, "nesc_case" + id + "_", ".toml");
  const std::filesystem::path folder = find_entry(options.nesc_data_dir, "Atmos_" + id + "_", "");
  c.data_folder = folder.filename().string();

  std::array<SimHistory, 3> sims;
  for (std::size_t k = 0; k < 3; ++k)
    sims[k] = read_sim(folder / ("Atmos_" + id + "_sim_0" + std::to_string(4 + k) + ".csv"));

  const MissionSettings mission = io::read_mission(c.mission);
  const auto start = std::chrono::steady_clock::now();
  const FlightResult r = simulate(mission);
  c.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<Sample>& trajectory = r.trajectory;
  c.samples = trajectory.size();
  c.steps = r.statistics.steps;
  c.termination = r.summary.termination;
  c.final_time_s = r.summary.final_time_s;

  NescWorstPoint height{"height", "ft"}, horizontal{"horizontal position", "ft"};
  NescWorstPoint v_north{"V north", "ft/s"}, v_east{"V east", "ft/s"}, v_down{"V down", "ft/s"};
  NescWorstPoint temperature{"temperature", "K"}, density{"density", "kg/m3"};

  // Column indices, per simulation (SIM 05's column order differs).
  struct Columns {
    std::size_t h, lat, lon, v[3], temp, rho;
  };
  std::array<Columns, 3> col{};
  for (std::size_t k = 0; k < 3; ++k) {
    const SimHistory& s = sims[k];
    col[k] = {s.column("altitudeMsl_ft"),
              s.column("latitude_deg"),
              s.column("longitude_deg"),
              {s.column("feVelocity_ft_s_X"), s.column("feVelocity_ft_s_Y"),
               s.column("feVelocity_ft_s_Z")},
              s.column("ambientTemperature_dgR"),
              s.column("airDensity_slug_ft3")};
  }
  NescWorstPoint* velocity_worst[3] = {&v_north, &v_east, &v_down};
  const Planet& planet = mission.planet;

  for (int k = 0; k < kGridPoints; ++k) {
    const double t = k * kGridStep_s;
    const Sample* ours = nearest_sample(trajectory, t);
    if (ours == nullptr) {
      ++c.missing_samples;
      continue;
    }
    auto values = [&](std::size_t Columns::*member) {
      return std::array<double, 3>{sims[0].at(col[0].*member, t), sims[1].at(col[1].*member, t),
                                   sims[2].at(col[2].*member, t)};
    };
    auto median_of = [](const std::array<double, 3>& v) { return median3(v[0], v[1], v[2]); };
    auto spread_of = [](const std::array<double, 3>& v) {
      return std::max({v[0], v[1], v[2]}) - std::min({v[0], v[1], v[2]});
    };

    // Height above the ellipsoid (the sphere in case 4).
    const std::array<double, 3> h = values(&Columns::h);
    const double h_ours = ours->height_m / kFt;
    add_point(height, t, h_ours, median_of(h), spread_of(h), std::abs(h_ours - median_of(h)),
              spread_of(h) + kNescPositionAllowanceFt);

    // Horizontal position.
    const std::array<double, 3> lat = values(&Columns::lat), lon = values(&Columns::lon);
    const double lat_med = median_of(lat) * kDegToRad, lon_med = median_of(lon) * kDegToRad;
    const double h_med_m = median_of(h) * kFt;
    double pair_max_m = 0.0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i + 1; j < 3; ++j)
        pair_max_m = std::max(pair_max_m, horizontal_distance_m(planet, lat_med, h_med_m,
                                                                (lat[i] - lat[j]) * kDegToRad,
                                                                (lon[i] - lon[j]) * kDegToRad));
    const double d_ours_ft =
        horizontal_distance_m(planet, lat_med, h_med_m, ours->geodetic_latitude_rad - lat_med,
                              ours->longitude_rad - lon_med) /
        kFt;
    add_point(horizontal, t, d_ours_ft, 0.0, pair_max_m / kFt, d_ours_ft,
              pair_max_m / kFt + kNescPositionAllowanceFt);

    // Earth-relative velocity, North-East-Down.
    for (int i = 0; i < 3; ++i) {
      std::array<double, 3> v{};
      for (std::size_t s = 0; s < 3; ++s) v[s] = sims[s].at(col[s].v[i], t);
      const double v_ours = ours->v_rel_ned_m_s[i] / kFt;
      add_point(*velocity_worst[i], t, v_ours, median_of(v), spread_of(v),
                std::abs(v_ours - median_of(v)), spread_of(v) + kNescVelocityAllowanceFtS);
    }

    // Atmosphere sanity check at the ends.
    if (k == 0 || k == kGridPoints - 1) {
      std::array<double, 3> temp = values(&Columns::temp);
      std::array<double, 3> rho = values(&Columns::rho);
      for (double& x : temp) x /= kRankinePerKelvin;
      for (double& x : rho) x *= kSlugPerFt3;
      add_point(temperature, t, ours->temperature_K, median_of(temp), spread_of(temp),
                std::abs(ours->temperature_K - median_of(temp)),
                spread_of(temp) + kNescTemperatureAllowanceK);
      add_point(density, t, ours->density_kg_m3, median_of(rho), spread_of(rho),
                std::abs(ours->density_kg_m3 - median_of(rho)),
                spread_of(rho) + kNescDensityAllowanceRelative * median_of(rho));
    }
  }
  c.quantities = {height, horizontal, v_north, v_east, v_down, temperature, density};
  return c;
}

std::vector<CheckRow> nesc_case_rows(const NescComparison& c) {
  std::vector<CheckRow> rows;
  const std::string name = "NESC " + two_digits(c.case_number);
  const bool flight_ok = c.missing_samples == 0 && std::abs(c.final_time_s - 30.0) <= 1e-9;
  for (const NescWorstPoint& q : c.quantities) {
    const bool atmosphere = q.unit == "K" || q.unit == "kg/m3";
    char quantity[96];
    std::snprintf(quantity, sizeof quantity, "%s [%s], worst at t = %.1f s", q.quantity.c_str(),
                  q.unit.c_str(), q.time_s);
    char source[160];
    if (atmosphere)
      std::snprintf(source, sizeof source, "SIM 04-06 spread %.2g + %s, t = 0, 30 s", q.spread,
                    q.unit == "K" ? "1e-4 K" : "5e-6 rel.");
    else
      std::snprintf(source, sizeof source, "SIM 04-06 spread %.2g + %s, %d points", q.spread,
                    q.unit == "ft" ? "0.01 ft" : "0.001 ft/s", q.points);
    CheckRow row;
    row.case_name = name;
    row.quantity = quantity;
    // Horizontal position: our distance from the median point (the reference is that point).
    row.reference = q.median;
    row.value = q.ours;
    row.error = q.error;
    row.tolerance = q.allowed;
    row.tolerance_source = source;
    row.pass = flight_ok && q.failures == 0 && q.margin <= 0.0;
    rows.push_back(row);
  }
  if (!flight_ok) {
    CheckRow row;
    row.case_name = name;
    row.quantity = "flight to 30 s (" + c.termination + "), grid times missing";
    row.reference = 30.0;
    row.value = c.final_time_s;
    row.error = c.missing_samples;
    row.tolerance = 0.0;
    row.tolerance_source = "every 0.1 s grid time needs a sample";
    row.pass = false;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace ascent::verification
