#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ascent/io/csv.hpp"
#include "ascent/io/rasp_eng.hpp"
#include "ascent/math/interpolation.hpp"

using namespace ascent;

TEST(LinearTable, ExactAtNodesLinearBetweenConstantOutside) {
  const LinearTable t({0.0, 1.0, 3.0}, {2.0, 4.0, 0.0});
  EXPECT_EQ(t(0.0), 2.0);
  EXPECT_EQ(t(1.0), 4.0);
  EXPECT_EQ(t(3.0), 0.0);
  EXPECT_DOUBLE_EQ(t(2.0), 2.0);
  EXPECT_EQ(t(-5.0), 2.0);
  EXPECT_EQ(t(7.0), 0.0);
  EXPECT_DOUBLE_EQ(t.integral(), 0.5 * (2 + 4) * 1 + 0.5 * 4 * 2);
}

TEST(LinearTable, RejectsNonMonotonicOrMismatched) {
  EXPECT_THROW(LinearTable({0.0, 2.0, 1.0}, {1, 2, 3}), DomainError);
  EXPECT_THROW(LinearTable({0.0, 1.0}, {1.0}), DomainError);
  EXPECT_THROW(LinearTable({}, {}), DomainError);
  EXPECT_THROW(LinearTable({0.0, NAN}, {1, 2}), DomainError);
}

// Copies share the nodes: each must stay whole when the others go, and a table moved from (a copy,
// since no move is declared) must still answer as before.
TEST(LinearTable, CopiesOutliveTheOriginalAndMovedFromTablesStayWhole) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(0.1 * i);
    y.push_back(std::sin(0.1 * i));
  }
  auto original = std::make_unique<LinearTable>(x, y);
  const double at = (*original)(1.234);
  LinearTable copy = *original;
  LinearTable assigned;
  EXPECT_TRUE(assigned.empty());
  assigned = *original;
  original.reset();
  EXPECT_EQ(copy(1.234), at);
  EXPECT_EQ(assigned(1.234), at);
  EXPECT_EQ(copy.size(), 50u);
  LinearTable moved_to = std::move(copy);
  EXPECT_EQ(moved_to(1.234), at);
  EXPECT_EQ(copy(1.234), at);            // NOLINT(bugprone-use-after-move): the point of the test
  const LinearTable& itself = assigned;  // (a reference: clang refuses `a = a` written out)
  assigned = itself;                     // self-assignment
  EXPECT_EQ(assigned(1.234), at);
  EXPECT_EQ(assigned.x().size(), 50u);
  EXPECT_EQ(assigned.y()[10], y[10]);
}

namespace {

// The interpolation as it was before the bucket index: a binary search over all nodes. The table's
// own look-up must reproduce it bit for bit.
double binary_search_reference(const std::vector<double>& x, const std::vector<double>& y,
                               double q) {
  if (q <= x.front()) return y.front();
  if (q >= x.back()) return y.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
  const double w = (q - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

// Every node, its floating-point neighbours, midpoints, thirds, random points and points outside.
std::vector<double> queries(const std::vector<double>& x, std::mt19937_64& rng) {
  std::vector<double> q;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    q.push_back(x[i]);
    q.push_back(std::nextafter(x[i], -inf));
    q.push_back(std::nextafter(x[i], inf));
    if (i + 1 < x.size()) {
      q.push_back(0.5 * (x[i] + x[i + 1]));
      q.push_back(x[i] + (x[i + 1] - x[i]) / 3.0);
    }
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double span = x.back() - x.front();
  for (int k = 0; k < 2000 && std::isfinite(span); ++k) q.push_back(x.front() + u(rng) * span);
  q.push_back(x.front() - 1.0);
  q.push_back(x.back() + 1.0);
  return q;
}

void expect_bit_identical(const std::vector<double>& x, const std::vector<double>& y,
                          const std::string& name) {
  const LinearTable t(x, y, name);
  std::mt19937_64 rng(12345);
  long checked = 0;
  for (double q : queries(x, rng)) {
    const double got = t(q), want = binary_search_reference(x, y, q);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
        << name << " at x = " << q << ": " << got << " vs " << want;
    if (q > x.front() && q < x.back()) {
      ASSERT_EQ(t.upper_index(q),
                static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin()))
          << name << " at x = " << q;
    }
    ++checked;
  }
  EXPECT_GE(checked, 5 * static_cast<long>(x.size()) - 2) << name;
}

}  // namespace

TEST(LinearTable, BucketLookUpIsBitIdenticalToTheBinarySearch) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto values = [&](std::size_t n) {
    std::vector<double> y(n);
    for (double& v : y) v = u(rng) - 0.3;
    return y;
  };
  // RocketPy's drag curve: Mach 0.01 to 2.00 every 0.01, decimal (so not exactly uniform).
  {
    std::vector<double> x;
    for (int k = 1; k <= 200; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%d.%02d", k / 100, k % 100);
      x.push_back(std::strtod(buf, nullptr));
    }
    expect_bit_identical(x, values(x.size()), "decimal Mach grid");
  }
  // The example missions' own curves: Calisto's drag and the Cesaroni M1670's thrust.
  {
    const io::NumericTable d =
        io::read_numeric_csv(std::string(ASCENT_EXAMPLES_DIR) + "/data/calisto_drag_curve.csv",
                             {"mach", "cd"}, io::HeaderMode::optional);
    expect_bit_identical(d.column(std::size_t{0}), d.column(std::size_t{1}), "Calisto drag curve");
    const io::RaspMotor m =
        io::read_rasp_eng(std::string(ASCENT_EXAMPLES_DIR) + "/data/Cesaroni_M1670.eng");
    expect_bit_identical(m.time_s, m.thrust_N, "M1670 thrust curve");
  }
  // Uneven times, as a thrust curve's.
  expect_bit_identical(
      {0.0, 0.055, 0.092, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.3, 3.6, 3.8, 3.9},
      values(17), "uneven");
  // Two nodes; three; an exactly uniform grid.
  expect_bit_identical({-1.0, 2.0}, {3.0, -4.0}, "two nodes");
  expect_bit_identical({0.0, 40.0, 60.0}, {1.0, 1.0, 0.8}, "throttle");
  {
    std::vector<double> x;
    for (int k = 0; k <= 64; ++k) x.push_back(0.25 * k);
    expect_bit_identical(x, values(x.size()), "binary uniform grid");
  }
  // Clustered: geometric spacing over 30 octaves (most nodes crowd one bucket).
  {
    std::vector<double> x = {0.0};
    for (int k = 0; k <= 30; ++k) x.push_back(std::ldexp(1.0, k - 20));
    expect_bit_identical(x, values(x.size()), "geometric");
  }
  // Random abscissae; a tiny spacing on a large offset; a span too wide for a bucket width.
  {
    std::vector<double> x(500);
    for (double& v : x) v = 1e3 * u(rng);
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    expect_bit_identical(x, values(x.size()), "random");
  }
  {
    std::vector<double> x;
    for (int k = 0; k < 100; ++k) x.push_back(1e6 + 1e-9 * k);
    expect_bit_identical(x, values(x.size()), "offset");
  }
  expect_bit_identical({-1e308, -1.0, 0.0, 1.0, 1e308}, values(5), "huge span");
}
