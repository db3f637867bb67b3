// Tests of the atmosphere models.
//
// Reference: U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 (NOAA, NASA, USAF, 1976), Table I
// ("geometric altitude" and "geopotential altitude" parts: T, p, rho), Table III (speed of sound,
// viscosity), Table 8 (M/M0 from 80 to 86 km). The printed values are copied with their printed
// digits (T to 0.001 K below 86 km and 0.01 K above, p to 5, rho to 5 below and 4 above 86 km
// significant digits); cross-checked between the public transcriptions of Table I in the
// COESA.jl / Jacob Williams COESA Fortran module (pressure every 1-50 km from 86 to 1000 km), in
// S. Pietrobon's UASA2000 (16 levels 86-1000 km), and in the test suites of poliastro and
// rayference/ussa1976 (rows below 86 km).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "../support/scratch_directory.hpp"
#include "ascent/environment/atmosphere.hpp"
#include "ascent/io/atmosphere_table.hpp"
#include "ascent/io/input_error.hpp"

namespace ascent {
namespace {

constexpr double kR0 = 6356766.0;
double geometric_from_geopotential(double h) { return kR0 * h / (kR0 - h); }

// Molecular-scale temperature recovered from eq. 50 (a = sqrt(gamma R* T_M / M0)).
double molecular_temperature(const AtmosphereState& s) {
  return s.speed_of_sound_m_s * s.speed_of_sound_m_s / (kAirHeatCapacityRatio * kAirGasConstant);
}

struct Row {
  double height_m;  // geometric
  double T, p, rho;
};

void expect_rel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_LE(std::fabs(actual / expected - 1.0), rel)
      << what << ": " << actual << " vs " << expected << " (rel " << (actual / expected - 1.0)
      << ")";
}

// ------------------------------------------------------------------------------------------------
// US 1976 below 86 km: 0.01 % (1e-4 relative) against Table I.

TEST(AtmosphereUs1976, TableIGeometricBelow86km) {
  // Table I, geometric-altitude part (Z in m; T K; p Pa; rho kg/m^3).
  const std::vector<Row> rows = {
      {-5000.0, 320.676, 1.7776e5, 1.9311},  // first row of the table
      {0.0, 288.150, 1.01325e5, 1.2250},       {500.0, 284.900, 9.5461e4, 1.1673},
      {1000.0, 281.651, 8.9876e4, 1.1117},     {5000.0, 255.676, 5.4048e4, 7.3643e-1},
      {10000.0, 223.252, 2.6500e4, 4.1351e-1}, {11000.0, 216.774, 2.2700e4, 3.6480e-1},
      {15000.0, 216.650, 1.2111e4, 1.9476e-1}, {20000.0, 216.650, 5.5293e3, 8.8910e-2},
      {25000.0, 221.552, 2.5492e3, 4.0084e-2}, {30000.0, 226.509, 1.1970e3, 1.8410e-2},
      {77000.0, 204.493, 1.7286, 2.9448e-5},   {86000.0, 186.87, 3.7338e-1, 6.958e-6},
  };
  const Us1976Atmosphere atm;
  for (const Row& r : rows) {
    const AtmosphereState s = atm.at(r.height_m);
    const std::string at = " at z = " + std::to_string(r.height_m) + " m";
    expect_rel(s.temperature_K, r.T, 1e-4, "T" + at);
    expect_rel(s.pressure_Pa, r.p, 1e-4, "p" + at);
    expect_rel(s.density_kg_m3, r.rho, 1e-4, "rho" + at);
  }
}

TEST(AtmosphereUs1976, TableIGeopotentialBelow86km) {
  // Table I, geopotential-altitude part (H in m'), including the layer bases of Table 4.
  struct HRow {
    double H, T, p, rho;
  };
  const std::vector<HRow> rows = {
      {200.0, 286.850, 98945.0, 1.2017},        {1450.0, 278.725, 85076.0, 1.0633},
      {5250.0, 254.025, 52239.0, 0.71641},      {6500.0, 245.900, 44034.0, 0.62384},
      {9800.0, 224.450, 27255.0, 0.42304},      {11000.0, 216.650, 22632.0, 0.36392},
      {17900.0, 216.650, 7624.1, 0.12259},      {20000.0, 216.650, 5474.8, 0.088035},
      {24800.0, 221.450, 2589.6, 0.040739},     {27100.0, 223.750, 1819.4, 0.028328},
      {32000.0, 228.650, 868.01, 0.013225},     {37200.0, 243.210, 408.70, 0.0058542},
      {40000.0, 251.050, 277.52, 0.0038510},    {47000.0, 270.650, 110.90, 0.0014275},
      {49400.0, 270.650, 81.919, 0.0010544},    {51000.0, 270.650, 66.938, 0.00086160},
      {61500.0, 241.250, 16.456, 0.00023764},   {71000.0, 214.650, 3.9564, 0.0},
      {79500.0, 197.650, 0.96649, 0.000017035}, {84000.0, 188.650, 0.43598, 0.0000080510},
  };
  const Us1976Atmosphere atm;
  for (const HRow& r : rows) {
    const double z = geometric_from_geopotential(r.H);
    const AtmosphereState s = atm.at(z);
    const std::string at = " at H = " + std::to_string(r.H) + " m'";
    // NOTE: above 80 km geometric the transcribed temperature is the molecular-scale T_M (188.650 K
    // at 84 km' is 214.65 - 2 * 13 exactly); T_M is what eq. 50 puts into the speed of sound.
    const double T = z > 80000.0 ? molecular_temperature(s) : s.temperature_K;
    expect_rel(T, r.T, 1e-4, "T" + at);
    expect_rel(s.pressure_Pa, r.p, 1e-4, "p" + at);
    // The transcription's rho at 71 km' (6.4261e-5) is a typo for the standard's 6.4211e-5
    // (3.9564 Pa * M0 / (R* 214.65 K)); that entry is not used.
    if (r.rho > 0.0) expect_rel(s.density_kg_m3, r.rho, 1e-4, "rho" + at);
  }
}

TEST(AtmosphereUs1976, NescSim05TemperatureAt30000ft) {
  // NESC check cases (NASA/TM-2015-218675), SIM 05, t = 0 at 30 000 ft geometric (9144 m), as in
  // reference/nesc/Atmos_01 and Atmos_04 (first data row): T = 411.8388730822483 degR,
  // p = 629.6672472120785 lbf/ft^2, rho = 8.906867503799385e-4 slug/ft^3, a = 994.8487845641213
  // ft/s. NOTE: the task text quoted 411.83924 degR (228.79958 K); the data file and the reference
  // README give 411.8388731 degR = 228.7993739 K, which is what geopotential conversion with r0 =
  // 6356766 m yields (H = 9130.86555 m', T = 288.15 - 6.5e-3 H). This test follows the data.
  const Us1976Atmosphere atm;
  const AtmosphereState s = atm.at(30000.0 * 0.3048);
  EXPECT_NEAR(s.temperature_K, 411.8388730822483 / 1.8, 1e-6);
  const double lbf_ft2 = 4.4482216152605 / (0.3048 * 0.3048);
  const double slug_ft3 = 14.5939029 / (0.3048 * 0.3048 * 0.3048);
  // SIM 05's own constants differ in the 7th digit: agreement to 2e-6 relative.
  expect_rel(s.pressure_Pa, 629.6672472120785 * lbf_ft2, 2e-6, "p");
  expect_rel(s.density_kg_m3, 8.906867503799385e-4 * slug_ft3, 2e-6, "rho");
  expect_rel(s.speed_of_sound_m_s, 994.8487845641213 * 0.3048, 2e-6, "a");
}

TEST(AtmosphereUs1976, SeaLevelSpeedOfSoundAndViscosity) {
  // Table III at sea level: C_s = 340.294 m/s, mu = 1.7894e-5 N s/m^2.
  const AtmosphereState s = Us1976Atmosphere{}.at(0.0);
  EXPECT_NEAR(s.speed_of_sound_m_s, 340.294, 0.0005);
  EXPECT_NEAR(s.dynamic_viscosity_Pa_s(), 1.7894e-5, 0.00005e-5);
  EXPECT_DOUBLE_EQ(s.temperature_K, 288.15);
  EXPECT_DOUBLE_EQ(s.pressure_Pa, 101325.0);
}

TEST(AtmosphereUs1976, TableIIISpeedOfSoundAndViscosityAloft) {
  // Table III (geometric altitude): C_s (m/s) and mu (N s/m^2).
  struct R3 {
    double z, a, mu;
  };
  const std::vector<R3> rows = {{500.0, 338.37, 1.7737e-5},   {10000.0, 299.53, 1.4577e-5},
                                {24000.0, 297.72, 1.4430e-5}, {41000.0, 318.94, 1.6151e-5},
                                {50000.0, 329.80, 1.7037e-5}, {67000.0, 302.57, 1.4823e-5},
                                {85000.0, 275.52, 1.2647e-5}};
  const Us1976Atmosphere atm;
  for (const R3& r : rows) {
    const AtmosphereState s = atm.at(r.z);
    expect_rel(s.speed_of_sound_m_s, r.a, 1e-4, "a at " + std::to_string(r.z));
    // NOTE: Table III's 85 km entry was computed with T_M (1.26469e-5 from T_M = 188.893 K); eq. 51
    // as written, and this model, use the kinetic T (0.999694 T_M there), 2.7e-4 lower. Below
    // 80 km the two temperatures coincide and 1e-4 holds.
    expect_rel(s.dynamic_viscosity_Pa_s(), r.mu, r.z > 80000.0 ? 3e-4 : 1e-4,
               "mu at " + std::to_string(r.z));
    if (r.z > 80000.0) {
      expect_rel(sutherland_viscosity(molecular_temperature(s)), r.mu, 1e-5, "mu(T_M) at 85 km");
    }
  }
}

TEST(AtmosphereUs1976, MolecularWeightRatioTable8) {
  // Between 80 and 86 km T = T_M * (M/M0), Table 8; at the 0.5 km nodes the ratio is exact.
  const std::vector<double> ratio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                     0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                     0.999694, 0.999641, 0.999579};
  const Us1976Atmosphere atm;
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    const AtmosphereState s = atm.at(80000.0 + 500.0 * static_cast<double>(i));
    EXPECT_NEAR(s.temperature_K / molecular_temperature(s), ratio[i], 1e-12) << i;
  }
  // Below 80 km kinetic and molecular-scale temperatures coincide.
  const AtmosphereState s = atm.at(79999.0);
  EXPECT_NEAR(s.temperature_K, molecular_temperature(s), 1e-9);
}

// ------------------------------------------------------------------------------------------------
// US 1976 above 86 km: the standard's model against its Table I.

TEST(AtmosphereUs1976, TableIAbove86kmTemperaturePressureDensity) {
  // Table I, 86-1000 km: (Z km, T K, p Pa, rho kg/m^3).
  const std::vector<Row> rows = {
      {86, 186.87, 3.7338e-1, 6.958e-6},     {90, 186.87, 1.8359e-1, 3.416e-6},
      {95, 188.42, 7.5966e-2, 1.393e-6},     {100, 195.08, 3.2011e-2, 5.604e-7},
      {105, 208.84, 1.4477e-2, 2.325e-7},    {110, 240.00, 7.1042e-3, 9.708e-8},
      {115, 300.00, 4.0096e-3, 4.289e-8},    {120, 360.00, 2.5382e-3, 2.222e-8},
      {130, 469.27, 1.2505e-3, 8.152e-9},    {140, 559.63, 7.2028e-4, 3.831e-9},
      {150, 634.39, 4.5422e-4, 2.076e-9},    {160, 696.29, 3.0395e-4, 1.233e-9},
      {170, 747.57, 2.1210e-4, 7.815e-10},   {180, 790.07, 1.5271e-4, 5.194e-10},
      {190, 825.31, 1.1266e-4, 3.581e-10},   {200, 854.56, 8.4736e-5, 2.541e-10},
      {250, 941.33, 2.4767e-5, 6.073e-11},   {300, 976.01, 8.7704e-6, 1.916e-11},
      {350, 990.06, 3.4498e-6, 7.014e-12},   {400, 995.83, 1.4518e-6, 2.803e-12},
      {450, 998.22, 6.4468e-7, 1.184e-12},   {500, 999.24, 3.0236e-7, 5.215e-13},
      {600, 999.85, 8.2130e-8, 1.137e-13},   {700, 999.97, 3.1908e-8, 3.070e-14},
      {800, 999.99, 1.7036e-8, 1.136e-14},   {900, 1000.00, 1.0873e-8, 5.759e-15},
      {1000, 1000.00, 7.5138e-9, 3.561e-15},
  };
  const Us1976Atmosphere atm;
  double worst_T = 0.0, worst_p = 0.0, worst_rho = 0.0;
  for (const Row& r : rows) {
    // Just above 86 km, so that the upper model is the one tested.
    const double z = r.height_m * 1000.0 + (r.height_m == 86 ? 1e-6 : 0.0);
    const AtmosphereState s = atm.at(z);
    const std::string at = " at " + std::to_string(r.height_m) + " km";
    // Stated accuracy: T to the table's printing (0.005 K), p 1.5e-4, rho 3e-4 relative.
    EXPECT_NEAR(s.temperature_K, r.T, 0.005 + 1e-9) << "T" << at;
    expect_rel(s.pressure_Pa, r.p, 1.5e-4, "p" + at);
    expect_rel(s.density_kg_m3, r.rho, 3e-4, "rho" + at);
    worst_T = std::max(worst_T, std::fabs(s.temperature_K - r.T));
    worst_p = std::max(worst_p, std::fabs(s.pressure_Pa / r.p - 1.0));
    worst_rho = std::max(worst_rho, std::fabs(s.density_kg_m3 / r.rho - 1.0));
  }
  RecordProperty("worst_T_K", std::to_string(worst_T));
  RecordProperty("worst_p_rel", std::to_string(worst_p));
  RecordProperty("worst_rho_rel", std::to_string(worst_rho));
}

TEST(AtmosphereUs1976, TableIAbove86kmPressureEveryFewKm) {
  // Table I pressures, 86-1000 km at the spacing of the COESA.jl transcription (87 heights).
  const std::vector<std::pair<double, double>> rows = {
      {86, 3.7338E-1},  {87, 3.1259E-1},   {88, 2.6173E-1},  {89, 2.1919E-1},  {90, 1.8359E-1},
      {91, 1.5381E-1},  {93, 1.0801E-1},   {95, 7.5966E-2},  {97, 5.3571E-2},  {99, 3.7948E-2},
      {101, 2.7192E-2}, {103, 1.9742E-2},  {105, 1.4477E-2}, {107, 1.0751E-2}, {109, 8.1142E-3},
      {110, 7.1042E-3}, {111, 6.2614E-3},  {112, 5.5547E-3}, {113, 4.9570E-3}, {114, 4.4473E-3},
      {115, 4.0096E-3}, {116, 3.6312E-3},  {117, 3.3022E-3}, {118, 3.0144E-3}, {119, 2.7615E-3},
      {120, 2.5382E-3}, {125, 1.7354E-3},  {130, 1.2505E-3}, {135, 9.3568E-4}, {140, 7.2028E-4},
      {145, 5.6691E-4}, {150, 4.5422E-4},  {160, 3.0395E-4}, {170, 2.1210E-4}, {180, 1.5271E-4},
      {190, 1.1266E-4}, {200, 8.4736E-5},  {210, 6.4756E-5}, {220, 5.0149E-5}, {230, 3.9276E-5},
      {240, 3.1059E-5}, {250, 2.4767E-5},  {260, 1.9894E-5}, {270, 1.6083E-5}, {280, 1.3076E-5},
      {290, 1.0683E-5}, {300, 8.7704E-6},  {310, 7.2285E-6}, {320, 5.9796E-6}, {330, 4.9630E-6},
      {340, 4.1320E-6}, {350, 3.4498E-6},  {360, 2.8878E-6}, {370, 2.4234E-6}, {380, 2.0384E-6},
      {390, 1.7184E-6}, {400, 1.4518E-6},  {410, 1.2291E-6}, {420, 1.0427E-6}, {430, 8.8645E-7},
      {440, 7.5517E-7}, {450, 6.4468E-7},  {460, 5.5155E-7}, {470, 4.7292E-7}, {480, 4.0642E-7},
      {490, 3.5011E-7}, {500, 3.0236E-7},  {525, 2.1200E-7}, {550, 1.5137E-7}, {575, 1.1028E-7},
      {600, 8.2130E-8}, {625, 6.2601E-8},  {650, 4.8865E-8}, {675, 3.9048E-8}, {700, 3.1908E-8},
      {725, 2.6611E-8}, {750, 2.2599E-8},  {775, 1.9493E-8}, {800, 1.7036E-8}, {825, 1.5051E-8},
      {850, 1.3415E-8}, {875, 1.2043E-8},  {900, 1.0873E-8}, {925, 9.8635E-9}, {950, 8.9816E-9},
      {975, 8.2043E-9}, {1000, 7.5138E-9},
  };
  ASSERT_EQ(rows.size(), 87u);
  const Us1976Atmosphere atm;
  int above_8e5 = 0;
  for (const auto& [km, p] : rows) {
    const double rel = atm.at(km * 1000.0 + 1e-6).pressure_Pa / p - 1.0;
    EXPECT_LE(std::fabs(rel), 1.5e-4) << km << " km: " << rel;
    if (std::fabs(rel) > 8e-5) ++above_8e5;
  }
  EXPECT_LE(above_8e5, 1);  // only 290 km (1.44e-4), as stated in the header
}

TEST(AtmosphereUs1976, SpeedOfSoundAbove86kmIsSqrtGammaPOverRho) {
  const Us1976Atmosphere atm;
  for (double z = 86100.0; z <= 1.0e6; z += 9900.0) {
    const AtmosphereState s = atm.at(z);
    EXPECT_NEAR(s.speed_of_sound_m_s, std::sqrt(1.4 * s.pressure_Pa / s.density_kg_m3),
                1e-9 * s.speed_of_sound_m_s);
    EXPECT_DOUBLE_EQ(s.dynamic_viscosity_Pa_s(), sutherland_viscosity(s.temperature_K));
  }
}

// ------------------------------------------------------------------------------------------------
// Continuity, monotonicity, range.

TEST(AtmosphereUs1976, ContinuousAcrossLayerBoundaries) {
  const Us1976Atmosphere atm;
  // The layer bases (geometric) and the start of the M/M0 correction at 80 km.
  std::vector<double> boundaries;
  for (double H : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0})
    boundaries.push_back(geometric_from_geopotential(H));
  boundaries.push_back(80000.0);
  for (double zb : boundaries) {
    // NOTE: +-1e-7 m moves p by at most 2e-7 / 5900 m ~ 3e-11 through its gradient.
    const AtmosphereState lo = atm.at(zb - 1e-7), hi = atm.at(zb + 1e-7);
    const std::string at = " at " + std::to_string(zb);
    EXPECT_LT(std::fabs(hi.temperature_K / lo.temperature_K - 1.0), 1e-10) << "T" << at;
    EXPECT_LT(std::fabs(hi.pressure_Pa / lo.pressure_Pa - 1.0), 1e-10) << "p" << at;
    EXPECT_LT(std::fabs(hi.density_kg_m3 / lo.density_kg_m3 - 1.0), 1e-10) << "rho" << at;
    EXPECT_LT(std::fabs(hi.speed_of_sound_m_s / lo.speed_of_sound_m_s - 1.0), 1e-10) << "a" << at;
  }
}

TEST(AtmosphereUs1976, SmallStatedStepAt86km) {
  // The header states the standard's own mismatch between its halves at 86 km.
  const Us1976Atmosphere atm;
  const AtmosphereState lo = atm.at(86000.0);
  const AtmosphereState hi = atm.at(std::nextafter(86000.0, 1e6));
  EXPECT_LT(std::fabs(hi.pressure_Pa / lo.pressure_Pa - 1.0), 1.2e-5);
  EXPECT_LT(std::fabs(hi.density_kg_m3 / lo.density_kg_m3 - 1.0), 1e-5);
  EXPECT_LT(std::fabs(hi.temperature_K / lo.temperature_K - 1.0), 1e-6);
  EXPECT_LT(std::fabs(hi.speed_of_sound_m_s / lo.speed_of_sound_m_s - 1.0), 2e-6);
  // And the upper model's own segment boundaries: T is continuous to the standard's constants
  // (2.7e-4 K at 110 km), p and rho to rounding.
  for (double zb : {91000.0, 110000.0, 120000.0, 150000.0, 500000.0}) {
    const AtmosphereState a = atm.at(zb - 1e-6), b = atm.at(zb + 1e-6);
    EXPECT_NEAR(a.temperature_K, b.temperature_K, 3e-4) << zb;
    EXPECT_LT(std::fabs(a.pressure_Pa / b.pressure_Pa - 1.0), 1e-9) << zb;
    EXPECT_LT(std::fabs(a.density_kg_m3 / b.density_kg_m3 - 1.0), 1e-9) << zb;
  }
}

TEST(AtmosphereUs1976, DensityAndPressureDecreaseMonotonicallyTo1000km) {
  const Us1976Atmosphere atm;
  AtmosphereState prev = atm.at(0.0);
  for (double z = 50.0; z <= 1.0e6; z += 50.0) {
    const AtmosphereState s = atm.at(z);
    ASSERT_LT(s.density_kg_m3, prev.density_kg_m3) << z;
    ASSERT_LT(s.pressure_Pa, prev.pressure_Pa) << z;
    ASSERT_GT(s.density_kg_m3, 0.0) << z;
    prev = s;
  }
}

TEST(AtmosphereUs1976, Above1000kmExponentialContinuation) {
  const Us1976Atmosphere atm;
  const AtmosphereState top = atm.at(1.0e6);
  const AtmosphereState s1 = atm.at(1.1e6), s2 = atm.at(1.2e6);
  EXPECT_DOUBLE_EQ(s1.temperature_K, top.temperature_K);
  EXPECT_NEAR(top.temperature_K, 1000.0, 1e-3);
  // Exponential: equal ratios over equal steps, with the local scale heights stated in the header.
  EXPECT_NEAR(s1.density_kg_m3 / top.density_kg_m3, s2.density_kg_m3 / s1.density_kg_m3, 1e-12);
  const double H_rho = -1.0e5 / std::log(s1.density_kg_m3 / top.density_kg_m3);
  const double H_p = -1.0e5 / std::log(s1.pressure_Pa / top.pressure_Pa);
  EXPECT_NEAR(H_rho, 237e3, 2e3);
  EXPECT_NEAR(H_p, 288e3, 2e3);
  // Continuous at 1000 km and smoothly decaying: the same slope as the last 100 m below.
  const AtmosphereState below = atm.at(1.0e6 - 100.0), above = atm.at(1.0e6 + 100.0);
  EXPECT_NEAR(std::log(below.density_kg_m3 / top.density_kg_m3),
              std::log(top.density_kg_m3 / above.density_kg_m3), 1e-6);
  // Far out: positive, then 0, never NaN.
  double prev = top.density_kg_m3;
  for (double z : {2e6, 1e7, 3.6e7, 1e8, 1e9, 1e15}) {
    const AtmosphereState s = atm.at(z);
    EXPECT_TRUE(std::isfinite(s.temperature_K) && std::isfinite(s.pressure_Pa) &&
                std::isfinite(s.density_kg_m3) && std::isfinite(s.speed_of_sound_m_s) &&
                std::isfinite(s.dynamic_viscosity_Pa_s()))
        << z;
    EXPECT_GE(s.density_kg_m3, 0.0);
    EXPECT_LE(s.density_kg_m3, prev);
    prev = s.density_kg_m3;
  }
  EXPECT_GT(atm.at(3.6e7).density_kg_m3, 0.0);  // geostationary: tiny but positive
  EXPECT_EQ(atm.at(1e9).density_kg_m3, 0.0);    // underflowed
}

TEST(AtmosphereUs1976, BelowMinus5kmClampsToMinus5km) {
  const Us1976Atmosphere atm;
  const AtmosphereState floor = atm.at(-5000.0);
  for (double z : {-5000.001, -6000.0, -1e5, -1e7, -1e300}) {
    const AtmosphereState s = atm.at(z);
    EXPECT_EQ(s.temperature_K, floor.temperature_K) << z;
    EXPECT_EQ(s.pressure_Pa, floor.pressure_Pa) << z;
    EXPECT_EQ(s.density_kg_m3, floor.density_kg_m3) << z;
    EXPECT_EQ(s.speed_of_sound_m_s, floor.speed_of_sound_m_s) << z;
  }
  // Between -5 km and 0 the first layer's equations hold: T = 288.15 - 6.5e-3 H.
  const double z = -3000.0;
  EXPECT_NEAR(atm.at(z).temperature_K, 288.15 - 6.5e-3 * geopotential_height(z), 1e-12);
}

TEST(AtmosphereUs1976, NonFiniteInputThrows) {
  const Us1976Atmosphere atm;
  EXPECT_THROW(atm.at(std::numeric_limits<double>::quiet_NaN()), DomainError);
  EXPECT_THROW(atm.at(std::numeric_limits<double>::infinity()), DomainError);
  EXPECT_THROW(atm.at(-std::numeric_limits<double>::infinity()), DomainError);
}

TEST(AtmosphereUs1976, NeverReturnsNaNOverAWideSweep) {
  const Us1976Atmosphere atm;
  for (double z = -20000.0; z <= 2.0e6; z += 777.7) {
    const AtmosphereState s = atm.at(z);
    ASSERT_TRUE(std::isfinite(s.temperature_K) && s.temperature_K > 0.0) << z;
    ASSERT_TRUE(std::isfinite(s.pressure_Pa) && s.pressure_Pa > 0.0) << z;
    ASSERT_TRUE(std::isfinite(s.density_kg_m3) && s.density_kg_m3 > 0.0) << z;
    ASSERT_TRUE(std::isfinite(s.speed_of_sound_m_s) && s.speed_of_sound_m_s > 0.0) << z;
    ASSERT_TRUE(std::isfinite(s.dynamic_viscosity_Pa_s()) && s.dynamic_viscosity_Pa_s() > 0.0) << z;
  }
}

TEST(AtmosphereUs1976, GeopotentialHeightAndSutherlandHelpers) {
  EXPECT_DOUBLE_EQ(geopotential_height(0.0), 0.0);
  EXPECT_NEAR(geopotential_height(9144.0), 9130.86555, 1e-5);
  EXPECT_NEAR(geometric_from_geopotential(geopotential_height(123456.0)), 123456.0, 1e-8);
  EXPECT_NEAR(sutherland_viscosity(288.15), 1.7894e-5, 0.00005e-5);
  EXPECT_DOUBLE_EQ(sutherland_viscosity(0.0), 0.0);
}

// ------------------------------------------------------------------------------------------------
// Vacuum and exponential.

TEST(AtmosphereVacuum, AllZeroNeverNaN) {
  const VacuumAtmosphere v;
  for (double h : {-1e6, 0.0, 1e5, 1e9}) {
    const AtmosphereState s = v.at(h);
    EXPECT_EQ(s.temperature_K, 0.0);
    EXPECT_EQ(s.pressure_Pa, 0.0);
    EXPECT_EQ(s.density_kg_m3, 0.0);
    EXPECT_EQ(s.speed_of_sound_m_s, 0.0);
    EXPECT_EQ(s.dynamic_viscosity_Pa_s(), 0.0);
  }
  EXPECT_THROW(v.at(std::numeric_limits<double>::quiet_NaN()), DomainError);
}

TEST(AtmosphereExponential, ClosedForm) {
  const ExponentialAtmosphere e{1.2, 7000.0, 250.0};
  for (double h : {-5000.0, 0.0, 7000.0, 12345.0, 1e5}) {
    const AtmosphereState s = e.at(h);
    EXPECT_DOUBLE_EQ(s.density_kg_m3, 1.2 * std::exp(-h / 7000.0)) << h;
    EXPECT_DOUBLE_EQ(s.temperature_K, 250.0);
    EXPECT_DOUBLE_EQ(s.pressure_Pa, s.density_kg_m3 * kAirGasConstant * 250.0);
    EXPECT_DOUBLE_EQ(s.speed_of_sound_m_s, std::sqrt(1.4 * kAirGasConstant * 250.0));
    EXPECT_DOUBLE_EQ(s.dynamic_viscosity_Pa_s(), 1.458e-6 * std::pow(250.0, 1.5) / (250.0 + 110.4));
  }
  EXPECT_NEAR(e.at(7000.0).density_kg_m3 * std::exp(1.0), 1.2, 1e-15);
  // Defaults: 1.225 kg/m^3, 8500 m, 288.15 K (sea-level p = 101 325 Pa to 2e-5).
  const ExponentialAtmosphere d;
  EXPECT_NEAR(d.at(0.0).pressure_Pa, 101325.0, 2.0);
  EXPECT_DOUBLE_EQ(d.at(8500.0).density_kg_m3, 1.225 / std::exp(1.0));
}

TEST(AtmosphereExponential, InvalidParametersAndInputThrow) {
  EXPECT_THROW((ExponentialAtmosphere{1.2, 0.0, 250.0}.at(0.0)), DomainError);
  EXPECT_THROW((ExponentialAtmosphere{1.2, -1.0, 250.0}.at(0.0)), DomainError);
  EXPECT_THROW((ExponentialAtmosphere{-1.0, 7000.0, 250.0}.at(0.0)), DomainError);
  EXPECT_THROW((ExponentialAtmosphere{1.2, 7000.0, 0.0}.at(0.0)), DomainError);
  EXPECT_THROW((ExponentialAtmosphere{std::nan(""), 7000.0, 250.0}.at(0.0)), DomainError);
  EXPECT_THROW((ExponentialAtmosphere{1.2, std::numeric_limits<double>::infinity(), 250.0}.at(0.0)),
               DomainError);
  const ExponentialAtmosphere e;
  EXPECT_THROW(e.at(std::nan("")), DomainError);
  EXPECT_THROW(e.at(-std::numeric_limits<double>::infinity()), DomainError);
  EXPECT_THROW(e.at(-1e7), DomainError);    // exp(1176) overflows: refused, not inf
  EXPECT_EQ(e.at(1e9).density_kg_m3, 0.0);  // underflow to 0 is fine
  EXPECT_THROW((void)Atmosphere(ExponentialAtmosphere{1.2, 0.0, 250.0}), DomainError);
}

// ------------------------------------------------------------------------------------------------
// Tabulated.

TabulatedAtmosphere small_table() {
  return TabulatedAtmosphere({0.0, 1000.0, 3000.0}, {288.0, 280.0, 270.0}, {1.0e5, 9.0e4, 7.0e4},
                             {1.2, 1.1, 0.9});
}

TEST(AtmosphereTabulated, ReproducesItsRowsExactly) {
  const TabulatedAtmosphere t = small_table();
  const std::vector<double> z = {0.0, 1000.0, 3000.0}, T = {288.0, 280.0, 270.0},
                            p = {1.0e5, 9.0e4, 7.0e4}, rho = {1.2, 1.1, 0.9};
  for (std::size_t i = 0; i < z.size(); ++i) {
    const AtmosphereState s = t.at(z[i]);
    EXPECT_EQ(s.temperature_K, T[i]);
    EXPECT_EQ(s.pressure_Pa, p[i]);
    EXPECT_EQ(s.density_kg_m3, rho[i]);
    EXPECT_DOUBLE_EQ(s.speed_of_sound_m_s, std::sqrt(1.4 * kAirGasConstant * T[i]));
    EXPECT_DOUBLE_EQ(s.dynamic_viscosity_Pa_s(), sutherland_viscosity(T[i]));
  }
}

TEST(AtmosphereTabulated, LinearInTemperatureLogLinearInPressureAndDensity) {
  const TabulatedAtmosphere t = small_table();
  const AtmosphereState mid = t.at(2000.0);  // halfway between rows 2 and 3
  EXPECT_NEAR(mid.temperature_K, 275.0, 1e-12);
  EXPECT_NEAR(mid.pressure_Pa, std::sqrt(9.0e4 * 7.0e4), 1e-9);
  EXPECT_NEAR(mid.density_kg_m3, std::sqrt(1.1 * 0.9), 1e-14);
  const AtmosphereState q = t.at(250.0);  // a quarter of the way in the first interval
  EXPECT_NEAR(q.temperature_K, 286.0, 1e-12);
  EXPECT_NEAR(q.pressure_Pa, 1.0e5 * std::pow(0.9, 0.25), 1e-9);
  EXPECT_NEAR(q.density_kg_m3, 1.2 * std::pow(1.1 / 1.2, 0.25), 1e-14);
}

TEST(AtmosphereTabulated, OutOfRangeHoldsBelowAndDecaysAbove) {
  const TabulatedAtmosphere t = small_table();
  const AtmosphereState below = t.at(-500.0);
  EXPECT_EQ(below.temperature_K, 288.0);
  EXPECT_EQ(below.pressure_Pa, 1.0e5);
  EXPECT_EQ(below.density_kg_m3, 1.2);
  // Above: T held, p and rho continue with the last interval's logarithmic slope.
  const AtmosphereState above = t.at(5000.0);
  EXPECT_EQ(above.temperature_K, 270.0);
  EXPECT_NEAR(above.pressure_Pa, 7.0e4 * (7.0 / 9.0), 1e-8);
  EXPECT_NEAR(above.density_kg_m3, 0.9 * (0.9 / 1.1), 1e-14);
  // A last interval that does not decrease is held instead of growing without bound.
  const TabulatedAtmosphere flat({0.0, 100.0}, {250.0, 250.0}, {100.0, 100.0}, {0.5, 0.6});
  EXPECT_EQ(flat.at(1e6).pressure_Pa, 100.0);
  EXPECT_EQ(flat.at(1e6).density_kg_m3, 0.6);
  EXPECT_THROW(t.at(std::nan("")), DomainError);
  EXPECT_THROW(t.at(std::numeric_limits<double>::infinity()), DomainError);
}

TEST(AtmosphereTabulated, RejectsBadData) {
  using V = std::vector<double>;
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, 1.0}, V{1.0}, V{1.0, 1.0}, V{1.0, 1.0}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0}, V{1.0}, V{1.0}, V{1.0}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, 0.0}, V{1, 1}, V{1, 1}, V{1, 1}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{1.0, 0.0}, V{1, 1}, V{1, 1}, V{1, 1}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, 1.0}, V{1, 0}, V{1, 1}, V{1, 1}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, 1.0}, V{1, 1}, V{1, -1}, V{1, 1}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, 1.0}, V{1, 1}, V{1, 1}, V{0, 1}), DomainError);
  EXPECT_THROW(TabulatedAtmosphere(V{0.0, std::nan("")}, V{1, 1}, V{1, 1}, V{1, 1}), DomainError);
  try {
    TabulatedAtmosphere(V{0.0, 1.0, 1.0}, V{1, 1, 1}, V{1, 1, 1}, V{1, 1, 1});
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_STREQ(e.what(), "TabulatedAtmosphere: altitude must be strictly increasing (row 3)");
  }
}

TEST(AtmosphereTabulated, FromCsvMatchesUs1976) {
  // tests/data/atmosphere/us76_0_30km.csv: US 1976 every 1 km, 0-30 km, 6 significant digits.
  const auto t = io::read_tabulated_atmosphere(std::filesystem::path(ASCENT_TEST_DATA_DIR) /
                                               "atmosphere" / "us76_0_30km.csv");
  ASSERT_EQ(t.altitude_m().size(), 31u);
  const Us1976Atmosphere us;
  for (double z = 0.0; z <= 30000.0; z += 250.0) {
    const AtmosphereState a = t.at(z), b = us.at(z);
    // Rows: the file's 6 digits (5e-6). Between rows, T is linear (exact in a lapse layer up to
    // the geometric/geopotential difference) and ln p log-linear: exact in the isothermal layer
    // (rows 12-20 km), elsewhere off by up to h^2/8 |d2 ln p/dz2| = (1 km)^2/8 * g0 |L| / (R T^2),
    // at most 5.9e-4 (troposphere, T = 216.65 K).
    const bool isothermal = z >= 12000.0 && z <= 20000.0;
    const double tol = isothermal ? 1e-5 : 6.0e-4;
    // The two intervals that contain a layer base (at 11.019 and 20.063 km) cut the corner of T.
    const bool kink = (z > 11000.0 && z < 12000.0) || (z > 20000.0 && z < 21000.0);
    EXPECT_LT(std::fabs(a.temperature_K / b.temperature_K - 1.0), kink ? 5e-4 : 1e-5) << z;
    EXPECT_LT(std::fabs(a.pressure_Pa / b.pressure_Pa - 1.0), tol) << z;
    EXPECT_LT(std::fabs(a.density_kg_m3 / b.density_kg_m3 - 1.0), tol) << z;
  }
  EXPECT_EQ(t.at(15000.0).temperature_K, 216.65);  // a row: the file's value exactly
}

class AtmosphereTabulatedCsv : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    return scratch_.write("profile.csv", text);
  }
  std::string error_of(const std::filesystem::path& p) {
    try {
      (void)io::read_tabulated_atmosphere(p);
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "no error";
  }
  test_support::ScratchDirectory scratch_{"atm"};
};

TEST_F(AtmosphereTabulatedCsv, ErrorsNameLineAndColumn) {
  auto p =
      write("altitude_m,temperature_K,pressure_Pa,density_kg_m3\n0,288,1e5,1.2\n0,280,9e4,1.1\n");
  EXPECT_EQ(error_of(p), p.string() +
                             ":3:1: error: column 'altitude_m' must be strictly increasing: 0 is "
                             "not greater than 0 on line 2");
  p = write(
      "altitude_m, temperature_K, pressure_Pa, density_kg_m3\n0, 288, 1e5, 1.2\n"
      "1000, 280, 9e4, -1.1\n");
  EXPECT_EQ(error_of(p), p.string() + ":3:17: error: density_kg_m3 must be > 0, found -1.1");
  p = write("altitude_m,temperature_K,pressure_Pa\n0,288,1e5\n");
  EXPECT_EQ(error_of(p), p.string() +
                             ":1: error: missing required column 'density_kg_m3' (found: "
                             "altitude_m, temperature_K, pressure_Pa)");
  p = write("altitude_m,temperature_K,pressure_Pa,density_kg_m3\n0,288,1e5,1.2\n");
  EXPECT_EQ(error_of(p),
            p.string() + ":2: error: a tabulated atmosphere needs at least 2 data rows, found 1");
}

TEST_F(AtmosphereTabulatedCsv, ColumnOrderIsFreeAndExtraColumnsIgnored) {
  const auto p = write(
      "density_kg_m3,note_id,altitude_m,pressure_Pa,temperature_K\n"
      "1.2,7,0,100000,288\n1.0,8,2000,80000,276\n");
  const auto t = io::read_tabulated_atmosphere(p);
  EXPECT_EQ(t.at(2000.0).density_kg_m3, 1.0);
  EXPECT_EQ(t.at(0.0).temperature_K, 288.0);
  EXPECT_NEAR(t.at(1000.0).pressure_Pa, std::sqrt(1e5 * 8e4), 1e-8);
}

// ------------------------------------------------------------------------------------------------
// The engine's Atmosphere wrapper.

TEST(AtmosphereWrapper, DefaultIsUs1976Unscaled) {
  const Atmosphere a;
  EXPECT_TRUE(std::holds_alternative<Us1976Atmosphere>(a.model()));
  EXPECT_EQ(a.density_scale(), 1.0);
  const AtmosphereState s = a.at(12345.0), r = Us1976Atmosphere{}.at(12345.0);
  EXPECT_EQ(s.density_kg_m3, r.density_kg_m3);
  EXPECT_EQ(s.pressure_Pa, r.pressure_Pa);
}

TEST(AtmosphereWrapper, DensityScaleScalesDensityOnly) {
  const Atmosphere a(Us1976Atmosphere{}, 1.1);
  const AtmosphereState s = a.at(20000.0), r = Us1976Atmosphere{}.at(20000.0);
  EXPECT_DOUBLE_EQ(s.density_kg_m3, 1.1 * r.density_kg_m3);
  EXPECT_EQ(s.pressure_Pa, r.pressure_Pa);
  EXPECT_EQ(s.temperature_K, r.temperature_K);
  EXPECT_EQ(s.speed_of_sound_m_s, r.speed_of_sound_m_s);
  EXPECT_EQ(s.dynamic_viscosity_Pa_s(), r.dynamic_viscosity_Pa_s());
  const Atmosphere e(ExponentialAtmosphere{}, 0.5);
  EXPECT_DOUBLE_EQ(e.at(0.0).density_kg_m3, 0.6125);
  EXPECT_EQ(Atmosphere(VacuumAtmosphere{}, 2.0).at(100.0).density_kg_m3, 0.0);
  EXPECT_EQ(Atmosphere(small_table(), 2.0).at(0.0).density_kg_m3, 2.4);
}

TEST(AtmosphereWrapper, RejectsBadScaleAndBadInput) {
  EXPECT_THROW(Atmosphere(Us1976Atmosphere{}, -0.1), DomainError);
  EXPECT_THROW(Atmosphere(Us1976Atmosphere{}, std::nan("")), DomainError);
  EXPECT_THROW(Atmosphere(Us1976Atmosphere{}, std::numeric_limits<double>::infinity()),
               DomainError);
  EXPECT_NO_THROW(Atmosphere(Us1976Atmosphere{}, 0.0));
  const Atmosphere a;
  EXPECT_THROW(a.at(std::nan("")), DomainError);
  EXPECT_THROW(Atmosphere(VacuumAtmosphere{}).at(std::numeric_limits<double>::infinity()),
               DomainError);
}

}  // namespace
}  // namespace ascent

// ------------------------------------------------------------------------------------------------
// US 1976 below 86 km: the run-time formulation against the defining formula as printed.

namespace ascent {
namespace {

// Eqs. 33a/33b as printed, with pow of the temperature ratio, in long double (64-bit significand
// on x86-64): the closed form at() evaluated before its pressure became a polynomial per 50 m'.
// NOTE: the layers' constants are the library's doubles (lapse rates, base temperatures formed in
// double), so that only the evaluation differs: the exact decimal 216.65 K against its double
// would move p by 34 ulp of T times k, several 1e-15.
AtmosphereState us1976_lower_direct(double z) {
  using L = long double;
  const L hydrostatic = static_cast<L>(kUs1976Gravity) * static_cast<L>(kUs1976SeaLevelMolarMass) /
                        static_cast<L>(kUs1976GasConstant);
  const double base_h[7] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
  const double lapse[7] = {-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};
  double base_t[7];
  L base_p[7];
  auto pressure = [&](int b, L pb, L h) {
    const L tb = base_t[b], lb = lapse[b];
    if (lapse[b] == 0.0) return pb * std::exp(-hydrostatic * (h - base_h[b]) / tb);
    return pb * std::pow(tb / (tb + lb * (h - base_h[b])), hydrostatic / lb);
  };
  base_t[0] = 288.15;
  base_p[0] = 101325.0L;
  for (int b = 1; b < 7; ++b) {
    base_t[b] = base_t[b - 1] + lapse[b - 1] * (base_h[b] - base_h[b - 1]);
    base_p[b] = pressure(b - 1, base_p[b - 1], base_h[b]);
  }
  const double h = geopotential_height(z);
  int b = 6;
  while (b > 0 && h < base_h[b]) --b;
  const L tm = base_t[b] + static_cast<L>(lapse[b]) * (h - base_h[b]);
  const L p = pressure(b, base_p[b], h);
  AtmosphereState s;
  s.pressure_Pa = static_cast<double>(p);
  s.density_kg_m3 = static_cast<double>(p * static_cast<L>(kUs1976SeaLevelMolarMass) /
                                        (static_cast<L>(kUs1976GasConstant) * tm));
  s.temperature_K = static_cast<double>(tm);  // molecular-scale; M/M0 above 80 km not tested here
  return s;
}

}  // namespace

// NOTE: the bound is a few ulp: the polynomials' truncation is below 1e-18 (atmosphere.cpp), their
// nodes are the long-double formula rounded once, and their evaluation and the density's
// M0 / (R* T_M) round a few times more; 1e-15 (3.1e-16 in p, measured). The closed form this
// replaced, p_b exp(k ln(T_M / T_b)) in double, was 7.1e-15 off (ln's rounding times |k| ≤ 34.2).
TEST(AtmosphereUs1976, PressureFormulationMatchesThePrintedFormulaToRounding) {
  const Us1976Atmosphere atm;
  // NOTE: where long double is double (not on Debian's x86-64 or arm64), both the tables and the
  // reference carry the double logarithm's 4e-15.
  const double bound = std::numeric_limits<long double>::digits > 53 ? 1e-15 : 2e-14;
  std::vector<double> heights;
  for (double z = -5000.0; z <= 86000.0; z += 7.3) heights.push_back(z);
  // Layer bases (geometric) and their floating-point neighbours, on both sides.
  for (double H : {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    const double zb = geometric_from_geopotential(H);
    for (double z : {zb, std::nextafter(zb, -1e300), std::nextafter(zb, 1e300), zb - 1e-3,
                     zb + 1e-3, zb - 0.5, zb + 0.5})
      heights.push_back(z);
  }
  // The polynomials' interval edges (every 50 m') and their neighbours: the index may round to
  // either interval there (atmosphere.cpp), and both must agree with the formula.
  for (double H = -5000.0; H <= 84850.0; H += 50.0) {
    const double zb = geometric_from_geopotential(H);
    for (double z : {zb, std::nextafter(zb, -1e300), std::nextafter(zb, 1e300)})
      if (z >= -5000.0 && z <= 86000.0) heights.push_back(z);
  }
  heights.push_back(-5000.0);
  heights.push_back(86000.0);
  double worst_p = 0.0, worst_rho = 0.0;
  for (double z : heights) {
    const AtmosphereState got = atm.at(z), want = us1976_lower_direct(z);
    const double ep = std::fabs(got.pressure_Pa / want.pressure_Pa - 1.0);
    const double er = std::fabs(got.density_kg_m3 / want.density_kg_m3 - 1.0);
    worst_p = std::max(worst_p, ep);
    worst_rho = std::max(worst_rho, er);
    EXPECT_LE(ep, bound) << "p at z = " << z;
    EXPECT_LE(er, bound) << "rho at z = " << z;
    // The molecular-scale temperature (through the speed of sound) is formed exactly as before:
    // only the square root of a and its square back round (a few ulp).
    EXPECT_NEAR(molecular_temperature(got), want.temperature_K, 2e-15 * want.temperature_K)
        << "T_M at z = " << z;
  }
  std::printf(
      "US 1976 < 86 km, polynomials vs the printed formula: worst rel. p %.2e, rho %.2e "
      "(%zu heights)\n",
      worst_p, worst_rho, heights.size());
}

}  // namespace ascent

namespace ascent {
namespace {

// The closed-form dρ/dz of US 1976 below 86 km against a central difference of the densities,
// away from the layer bases where the derivative jumps. Step δ = 0.05 m: truncation (δ/H)²/6 ≈
// 1e-11 relative (H ≈ 6 km the density scale height); the densities' rounding (a few 1e-16) over
// 2δ/H ≈ 1.7e-5, a few 1e-11; and, largest, the heights' own: z ± δ and its geopotential height
// round to an ulp of z (1.5e-11 m near 86 km), an error of the step 2δ = 0.1 m of 1.5e-10 at each
// end. Hence 2e-9 (3.6e-10 measured, at 83 km; 7.3e-10 with the closed-form pressure this
// replaced, whose own rounding was 7e-15).
TEST(AtmosphereUs1976, DensityGradientAgreesWithADifferenceOfDensities) {
  const Us1976Atmosphere us76;
  const double r0 = kUs1976EarthRadius;
  const double bases_m[] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
  for (double z = -4900.0; z < 85900.0; z += 37.0) {
    const double H = r0 * z / (r0 + z);
    bool near_base = false;
    for (double b : bases_m) near_base = near_base || std::abs(H - b) < 1.0;
    if (near_base) continue;
    const double d = 0.05;
    const double numeric = (us76.at(z + d).density_kg_m3 - us76.at(z - d).density_kg_m3) / (2 * d);
    const double closed = us76.at(z).density_gradient_kg_m4;
    EXPECT_NEAR(closed, numeric, 2e-9 * std::abs(numeric)) << z;
  }
  // Below the model's floor the state is held, so the density does not change.
  EXPECT_EQ(us76.at(-6000.0).density_gradient_kg_m4, 0.0);
}

// Above 86 km the density is exp of a function linear between the 100 m grid's nodes: the closed
// form is that interpolant's derivative, so inside an interval it agrees with a central difference
// of at() (δ = 1 m about each interval's middle) to the difference's truncation, (δ/H)²/6 ≤ 7e-9
// relative for density scale heights H ≥ 5 km, and its rounding, 1e-16 / (δ/H) ≈ 5e-13. Hence
// 2e-8. Above 1000 km the density decays at the top interval's rate, and the same holds.
TEST(AtmosphereUs1976, DensityGradientAbove86kmIsTheInterpolantsDerivative) {
  const Us1976Atmosphere us76;
  for (double z = 86050.0; z < 1.0e6; z += 1700.0) {
    const double d = 1.0;
    const double numeric = (us76.at(z + d).density_kg_m3 - us76.at(z - d).density_kg_m3) / (2 * d);
    const double closed = us76.at(z).density_gradient_kg_m4;
    ASSERT_LT(closed, 0.0) << z;
    EXPECT_NEAR(closed, numeric, 2e-8 * std::abs(numeric)) << z;
  }
  for (const double z : {1.0e6 + 500.0, 1.2e6}) {
    const double numeric = (us76.at(z + 1.0).density_kg_m3 - us76.at(z - 1.0).density_kg_m3) / 2.0;
    EXPECT_NEAR(us76.at(z).density_gradient_kg_m4, numeric, 2e-8 * std::abs(numeric)) << z;
  }
}

TEST(AtmosphereModels, ExponentialAndScaledDensityGradients) {
  const ExponentialAtmosphere e{1.2, 8000.0, 280.0};
  const AtmosphereState s = e.at(3000.0);
  EXPECT_DOUBLE_EQ(s.density_gradient_kg_m4, -s.density_kg_m3 / 8000.0);
  const Atmosphere scaled(Us1976Atmosphere{}, 1.1);
  const AtmosphereState a = scaled.at(2000.0), b = Us1976Atmosphere{}.at(2000.0);
  EXPECT_DOUBLE_EQ(a.density_gradient_kg_m4, 1.1 * b.density_gradient_kg_m4);
}

}  // namespace
}  // namespace ascent
