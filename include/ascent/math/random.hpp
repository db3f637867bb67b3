// Random numbers for Monte Carlo samples, reproducible bit for bit.
//
// Sample i of a study with seed S draws from its own generator, std::mt19937_64 seeded with
// sample_seed(S, i) = SplitMix64(SplitMix64(S) xor i) (Steele, Lea & Flood 2014; Vigna's
// constants): it depends on (S, i) alone, never on the thread that flies the sample or on the
// samples flown before. std::mt19937_64 and its seeding are specified exactly by the C++ standard
// ([rand.eng.mers]); the distributions of <random> are not (std::normal_distribution differs
// between standard libraries), so none is used: each dispersed parameter, in the order of the
// sorted parameter paths, takes exactly one 64-bit output, turned into u ∈ (0, 1) by
// uniform_open01 and into the law's value by its quantile function (inverse CDF). The normal
// quantile is Acklam's rational approximation refined by one Halley step on std::erfc (relative
// error < 1e-15 over (1e-300, 1 − 1e-16)); the only platform dependence left is that of libm's
// erfc, exp and log (one compiler and C library here: bitwise reproducible on this platform).
#pragma once

#include <cstdint>
#include <random>

namespace ascent::montecarlo {

/// SplitMix64's output function on x + golden gamma: a bijection of 64-bit words that mixes well.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The seed of sample `index` in a study seeded with `seed`.
constexpr std::uint64_t sample_seed(std::uint64_t seed, std::uint64_t index) noexcept {
  return splitmix64(splitmix64(seed) ^ index);
}

/// The generator of sample `index`.
inline std::mt19937_64 sample_generator(std::uint64_t seed, std::uint64_t index) {
  return std::mt19937_64(sample_seed(seed, index));
}

/// A double in the open interval (0, 1) from the 52 high bits k of a 64-bit word: (k + ½) 2⁻⁵²,
/// exact, in [2⁻⁵³, 1 − 2⁻⁵³].
constexpr double uniform_open01(std::uint64_t word) noexcept {
  return (static_cast<double>(word >> 12) + 0.5) * 0x1p-52;
}

/// Φ(x), the standard normal cumulative distribution function, as ½ erfc(−x/√2).
double normal_cdf(double x);
/// φ(x), the standard normal density.
double normal_pdf(double x);
/// Φ⁻¹(p) for p ∈ (0, 1); −inf at 0, +inf at 1, NaN outside.
double normal_quantile(double p);

}  // namespace ascent::montecarlo
