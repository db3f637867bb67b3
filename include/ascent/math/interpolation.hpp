// Piecewise-linear tables y(x) on strictly increasing abscissae.
//
// Outside [x_front, x_back] the table holds its end values (constant extrapolation, the convention
// of RocketPy drag curves and RASP thrust curves); callers that must not extrapolate check the
// range. Lookup: O(1) for tables whose nodes are spread evenly enough (a bucket index over a
// uniform grid, built once, narrows the search to a node or two), never worse than a binary
// search; no allocation; exact at the nodes. The interval found is always std::upper_bound's, so
// every value is bit-identical to the plain binary-search interpolation (tested).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ascent/math/types.hpp"

namespace ascent {

class LinearTable {
 public:
  LinearTable() = default;
  /// Throws DomainError unless x and y have the same size ≥ 1, all finite, x strictly increasing.
  LinearTable(std::vector<double> x, std::vector<double> y, const std::string& name = "table") {
    if (x.empty() || x.size() != y.size())
      throw DomainError(name + ": needs as many x as y values, at least one");
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
        throw DomainError(name + ": values must be finite");
      if (i > 0 && !(x[i] > x[i - 1]))
        throw DomainError(name + ": abscissae must be strictly increasing (row " +
                          std::to_string(i + 1) + ")");
    }
    if (x.size() > std::numeric_limits<std::uint32_t>::max())
      throw DomainError(name + ": too many rows");
    auto nodes = std::make_shared<Nodes>();
    nodes->x = std::move(x);
    nodes->y = std::move(y);
    build_buckets(*nodes);
    x_ = nodes->x.data();
    y_ = nodes->y.data();
    bucket_ = nodes->bucket.data();
    n_ = nodes->x.size();
    nodes_ = std::move(nodes);
  }
  // NOTE: the nodes are immutable and shared by copies: a copy is a reference count, not three
  // allocations and a copy of the nodes (a Monte Carlo sample copied its tables 14 times). No
  // move operations are declared, so a "moved-from" table is a copy and never left dangling.
  LinearTable(const LinearTable&) = default;
  LinearTable& operator=(const LinearTable&) = default;
  ~LinearTable() = default;

  /// y at x (linear between nodes, held constant outside); x and y in the table's units. x must be
  /// finite.
  double operator()(double x) const {
    if (x <= x_[0]) return y_[0];
    if (x >= x_[n_ - 1]) return y_[n_ - 1];
    const std::size_t i = upper_index(x);
    const double w = (x - x_[i - 1]) / (x_[i] - x_[i - 1]);
    return y_[i - 1] + w * (y_[i] - y_[i - 1]);
  }

  /// For x_front < x < x_back (x in the table's units): the index i of the first node with x_i > x,
  /// exactly what std::upper_bound gives (so 1 <= i < size() and x_{i-1} <= x < x_i).
  std::size_t upper_index(double x) const {
    // NOTE: the bucket of x is computed in floating point and may be off by one at its edges; the
    // answer is therefore checked against the nodes themselves, and an unexpected bucket falls
    // back to the full binary search. NaN-safe: a NaN u selects the last bucket.
    const double u = (x - x_[0]) * inv_bucket_width_;
    const std::size_t k = u < bucket_count_ ? static_cast<std::size_t>(u) : last_bucket_;
    std::size_t i = bucket_[k];
    const std::size_t end = bucket_[k + 1];
    // NOTE: an even table leaves 0 to 2 nodes in a bucket: a short linear scan; a crowded bucket
    // (clustered nodes) gets the binary search, so no table is slower than O(log n).
    if (end - i > 4) {
      i = static_cast<std::size_t>(std::upper_bound(x_ + i, x_ + end, x) - x_);
    } else {
      while (i < end && x_[i] <= x) ++i;
    }
    if (x_[i - 1] <= x && x < x_[i]) return i;
    return static_cast<std::size_t>(std::upper_bound(x_, x_ + n_, x) - x_);
  }

  bool empty() const { return n_ == 0; }
  std::size_t size() const { return n_; }
  std::span<const double> x() const { return {x_, n_}; }
  std::span<const double> y() const { return {y_, n_}; }
  double x_front() const { return x_[0]; }
  double x_back() const { return x_[n_ - 1]; }

  /// ∫ y dx over [x_front, x_back] by the trapezoidal rule (exact for a piecewise-linear y).
  double integral() const {
    double sum = 0.0;
    for (std::size_t i = 1; i < n_; ++i) sum += 0.5 * (y_[i] + y_[i - 1]) * (x_[i] - x_[i - 1]);
    return sum;
  }

 private:
  struct Nodes {
    std::vector<double> x;
    std::vector<double> y;
    std::vector<std::uint32_t> bucket;  ///< see build_buckets(); empty for a single node
  };

  // bucket[k] = std::upper_bound of the bucket edge x_front + k w (w = (x_back − x_front) / K, K
  // = bucket.size() − 1 buckets), clamped to [1, size() − 1]: the answer for an x in bucket k lies
  // in [bucket[k], bucket[k + 1]].
  void build_buckets(Nodes& nodes) {
    const std::vector<double>& x = nodes.x;
    const std::size_t n = x.size();
    if (n < 2) return;
    // NOTE: about two buckets per interval keeps the scan at a node or two for tables as even as
    // drag and thrust curves, at 8 bytes per node.
    std::size_t buckets = 2 * (n - 1);
    const double span = x.back() - x.front();
    double width = span / static_cast<double>(buckets);
    if (!std::isfinite(span) || !(width > 0.0) || !std::isfinite(1.0 / width)) {
      buckets = 1;  // a degenerate range: every look-up is the binary search
      width = span;
    }
    inv_bucket_width_ = buckets == 1 ? 0.0 : 1.0 / width;
    bucket_count_ = static_cast<double>(buckets);
    last_bucket_ = buckets - 1;
    nodes.bucket.resize(buckets + 1);
    for (std::size_t k = 0; k <= buckets; ++k) {
      const double edge = k == 0 ? x.front() : x.front() + static_cast<double>(k) * width;
      std::size_t i =
          static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), edge) - x.begin());
      if (k == buckets) i = n - 1;
      nodes.bucket[k] = static_cast<std::uint32_t>(std::clamp<std::size_t>(i, 1, n - 1));
    }
  }

  std::shared_ptr<const Nodes> nodes_;  ///< owns what x_, y_ and bucket_ point into
  const double* x_ = nullptr;
  const double* y_ = nullptr;
  const std::uint32_t* bucket_ = nullptr;
  std::size_t n_ = 0;
  double inv_bucket_width_ = 0.0;  ///< 1 / bucket width, 1 / (unit of x)
  double bucket_count_ = 0.0;      ///< bucket.size() − 1, as a double
  std::size_t last_bucket_ = 0;    ///< bucket.size() − 2
};

}  // namespace ascent
