// ROS34PW2: a linearly implicit Rosenbrock-W method of order 3 with an embedded order-2 error
// estimate, 4 stages, L-stable and stiffly accurate.
//
// Reference: J. Rang and L. Angermann, "New Rosenbrock W-methods of order 3 for partial
// differential algebraic equations of index 1", BIT Numerical Mathematics 45 (2005) 761–787,
// Table "ROS34PW2". Method form (Hairer & Wanner, Solving ODEs II, 2nd ed., §IV.7, eq. 7.4b):
//
//   (I − h γ W) k_i = h f(t₀ + α_i h, x₀ + Σ_{j<i} α_ij k_j) + h W Σ_{j<i} γ_ij k_j,
//   x₁ = x₀ + Σ b_i k_i,   error estimate Σ (b_i − b̂_i) k_i,
//
// where W is any approximation of ∂f/∂x: a W-method keeps its order whatever W is (the W property),
// so W may be lagged over steps and the ∂f/∂t term is left out (t is a state whose W-column is
// taken as zero). W only sets how well the stiff modes are damped.
//
// Why it is here: under a parachute a vehicle relaxes to its terminal speed V_t at the rate
// λ = 2g/V_t (4 /s for Calisto's main parachute), and an explicit method's stability region caps
// its step near 3.3/λ whatever the tolerance: DOPRI5 spends most of a sounding-rocket flight there.
// An L-stable method's step is set by accuracy alone.
//
// Dense output: the cubic Hermite interpolant through (x₀, f₀) and (x₁, f₁), f₁ = f(t₁, x₁),
// which is O(h⁴) locally like the method, and f₁ is the next step's first stage (so it costs no
// extra evaluation).
//
// State: a fixed-size std::array; W and its LU factors are fixed-size Eigen matrices, so a step
// allocates nothing.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ascent/integration/step_control.hpp"

namespace ascent {

// LU factors with partial pivoting of a small fixed-size matrix (Golub & Van Loan, Matrix
// Computations, 4th ed., Alg. 3.4.1), and solves with them.
// NOTE: Eigen's PartialPivLU goes through its dynamic-size kernel and cost 12% of a whole flight
// at 7 × 7; the unrolled loops here cost a tenth of that. A zero pivot gives infinities, which the
// stepper's error norm rejects, so it is not checked.
template <int N>
class SmallLU {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Column = Eigen::Matrix<double, N, 1>;

  explicit SmallLU(const Matrix& a) : lu_(a) {
    for (int k = 0; k < N; ++k) {
      int p = k;
      for (int i = k + 1; i < N; ++i)
        if (std::abs(lu_(i, k)) > std::abs(lu_(p, k))) p = i;
      pivot_[k] = p;
      if (p != k) lu_.row(k).swap(lu_.row(p));
      const double inverse_pivot = 1.0 / lu_(k, k);
      for (int i = k + 1; i < N; ++i) {
        const double l = lu_(i, k) *= inverse_pivot;
        for (int j = k + 1; j < N; ++j) lu_(i, j) -= l * lu_(k, j);
      }
    }
  }

  /// x with A x = b.
  Column solve(Column b) const {
    for (int k = 0; k < N; ++k) std::swap(b(k), b(pivot_[k]));
    for (int i = 1; i < N; ++i)
      for (int j = 0; j < i; ++j) b(i) -= lu_(i, j) * b(j);
    for (int i = N - 1; i >= 0; --i) {
      for (int j = i + 1; j < N; ++j) b(i) -= lu_(i, j) * b(j);
      b(i) /= lu_(i, i);
    }
    return b;
  }

 private:
  Matrix lu_;
  std::array<int, N> pivot_{};
};

// Solves (I − g W) k = r where W = ∂f/∂x is that of a second-order system x = (q, v, p) with
// q, v ∈ ℝⁿ, q̇ = v and ṗ independent of x (a trajectory's position, velocity and mass):
//
//   W = [0 I 0; A B C; 0 0 0],   k_p = r_p,   S k_v = r_v + g (A r_q + C r_p),   k_q = r_q + g k_v,
//
// with S = I − g B − g² A, the Schur complement of the position block (Golub & Van Loan §3.2.11).
// NOTE: this is the elimination that the N × N factorization with partial pivoting performs when
// the position block's unit pivots are not swapped, i.e. where |g A| < 1: Calisto's largest entry
// of g A under either parachute at g = 13 s (30 s steps) is 1.2e-2. The stepper's work beyond the
// evaluations fell from 76 k to 29 k instructions in a Calisto flight (7 × 7 factorization and
// solves before).
template <int N, int n>
class SecondOrderSolve {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Column = Eigen::Matrix<double, N, 1>;
  static constexpr int kP = N - 2 * n;

  SecondOrderSolve(const Matrix& w, double g)
      : a_(w.template block<n, n>(n, 0)),
        c_(w.template block<n, kP>(n, 2 * n)),
        g_(g),
        schur_(Eigen::Matrix<double, n, n>::Identity() - g * w.template block<n, n>(n, n) -
               (g * g) * a_) {}

  Column solve(const Column& r) const {
    const Eigen::Matrix<double, n, 1> k_v = schur_.solve(
        r.template segment<n>(n) + g_ * (a_ * r.template head<n>() + c_ * r.template tail<kP>()));
    Column k;
    k.template head<n>() = r.template head<n>() + g_ * k_v;
    k.template segment<n>(n) = k_v;
    k.template tail<kP>() = r.template tail<kP>();
    return k;
  }

 private:
  Eigen::Matrix<double, n, n> a_;
  Eigen::Matrix<double, n, kP> c_;
  double g_;
  SmallLU<n> schur_;
};

template <std::size_t N>
class RosenbrockW34 : public StepEnds<N> {
  using Base = StepEnds<N>;
  using Base::control_, Base::dt_, Base::f0_, Base::f1_, Base::t0_, Base::t1_, Base::x0_, Base::x1_;

 public:
  using Vector = std::array<double, N>;

  struct Settings : StepControlSettings {
    /// Accepted steps after which a W formed by differences is formed again (it is also formed at
    /// every start and after every rejected step; a system's own W is formed at every step).
    /// NOTE: the stiff mode under a parachute moves slowly with the descent; forming W by
    /// differences costs N evaluations, more than the step itself.
    int jacobian_refresh_steps = 8;
  };

  explicit RosenbrockW34(const Settings& s)
      : Base(s), jacobian_refresh_steps_(s.jacobian_refresh_steps) {}

  /// Starts at (t, x) with a first step dt; evaluates f(t, x) unless given as `f`.
  template <class System>
  void initialize(System& system, const Vector& x, double t, double dt, const Vector* f = nullptr) {
    this->start(system, x, t, dt, f);
    steps_since_jacobian_ = -1;  // NOTE: -1 = W must be formed before the next step
  }

  // NOTE: a restart at a kink (StepEnds::continue_at_kink) keeps W too.

  /// One accepted step of at most t_limit − current_time() (> 0). Returns the number of rejected
  /// tries it took.
  template <class System>
  int do_step(System& system, double t_limit) {
    this->begin_step();
    int rejected = 0;
    for (;;) {
      if (steps_since_jacobian_ < 0 || steps_since_jacobian_ >= refresh_steps<System>())
        form_jacobian(system);
      const double remaining = t_limit - t0_;
      const bool landing = dt_ >= remaining;
      const double h = landing ? remaining : dt_;
      Vector x_new, err;
      attempt(system, h, x_new, err);
      const double e = error_norm(x_new, err);
      if (e <= 1.0) {
        t1_ = landing ? t_limit : t0_ + h;
        x1_ = x_new;
        evaluate_at_step_end(system, x1_, f1_, t1_);
        ++steps_since_jacobian_;
        // NOTE: h, not the landing-shortened step, sets the next one unless the step was cut.
        const double grow =
            e > 0.0 ? std::min(kMaxGrowth, kSafety * std::pow(e, -1.0 / 3.0)) : kMaxGrowth;
        const double basis = landing ? std::max(h, dt_) : h;
        dt_ = std::min(basis * std::max(1.0, grow), control_.max_step);
        if (rejected > 0) dt_ = std::min(dt_, h);
        return rejected;
      }
      require_step_possible("ros34pw2", ++rejected, 200, h, t0_);
      dt_ = h * std::max(kMinShrink, std::isfinite(e) ? kSafety * std::pow(e, -1.0 / 3.0) : 0.0);
      // NOTE: a W of the step's start is formed again only where it was an older one.
      if (!has_own_jacobian<System>) steps_since_jacobian_ = -1;
    }
  }

  /// The error norm (≤ 1: accepted) of one step of h from (t, x), W formed at (t, x); f(t, x) is
  /// evaluated unless given as `f`. The stepper is left initialized at (t, x) with first step h.
  /// For stiffness tests: is a step of h possible here?
  template <class System>
  double trial(System& system, const Vector& x, double t, double h, const Vector* f = nullptr) {
    initialize(system, x, t, h, f);
    form_jacobian(system);
    Vector x_new, err;
    attempt(system, h, x_new, err);
    return error_norm(x_new, err);
  }

  /// The state at t in [previous_time(), current_time()] (cubic Hermite).
  void calc_state(double t, Vector& out) const {
    const double h = t1_ - t0_;
    if (!(h > 0.0)) {
      out = x1_;
      return;
    }
    const double s = (t - t0_) / h, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = 3 * s2 - 2 * s3,
                 h11 = s3 - s2;
    for (std::size_t i = 0; i < N; ++i)
      out[i] = h00 * x0_[i] + h10 * h * f0_[i] + h01 * x1_[i] + h11 * h * f1_[i];
  }

 private:
  using Matrix = Eigen::Matrix<double, static_cast<int>(N), static_cast<int>(N)>;
  using Column = Eigen::Matrix<double, static_cast<int>(N), 1>;

  // Rang & Angermann (2005), ROS34PW2. α and γ strictly lower triangular.
  static constexpr double kGamma = 4.3586652150845900e-01;
  static constexpr double kA21 = 8.7173304301691801e-01, kA31 = 8.4457060015369423e-01,
                          kA32 = -1.1299064236484185e-01, kA43 = 1.0;
  static constexpr double kG21 = -8.7173304301691801e-01, kG31 = -9.0338057013044082e-01,
                          kG32 = 5.4180672388095326e-02, kG41 = 2.4212380706095346e-01,
                          kG42 = -1.2232505839045147e+00, kG43 = 5.4526025533510214e-01;
  static constexpr std::array<double, 4> kB = {2.4212380706095346e-01, -1.2232505839045147e+00,
                                               1.5452602553351020e+00, 4.3586652150845900e-01};
  static constexpr std::array<double, 4> kBHat = {3.7810903145819369e-01, -9.6042292212423178e-02,
                                                  5.0e-01, 2.1793326075422950e-01};
  static constexpr double kSafety = 0.9, kMaxGrowth = 5.0, kMinShrink = 0.2;

  static Eigen::Index ix(std::size_t i) { return static_cast<Eigen::Index>(i); }

  // NOTE: W formed by differences costs N evaluations, so it is kept for several steps; a
  // system's own approximation costs about one, and a W of the step's start keeps the error
  // estimate honest (Calisto's drogue descent: 10 s steps with it, 4 s and every other step
  // rejected with a W 8 steps old).
  template <class System>
  static constexpr bool has_own_jacobian = requires(System& s, const Vector& x, double t,
                                                    Matrix& w) {
    s.jacobian(x, t, w);
  };
  // NOTE: a system whose own W has the second-order structure (SecondOrderSolve) says so by its
  // `second_order_dimension`, n.
  template <class System>
  static constexpr bool has_second_order_jacobian = has_own_jacobian<System>&& requires {
    System::second_order_dimension;
  };

  template <class System>
  static auto factorize(const Matrix& w, double g) {
    if constexpr (has_second_order_jacobian<System>)
      return SecondOrderSolve<static_cast<int>(N), System::second_order_dimension>(w, g);
    else
      return SmallLU<static_cast<int>(N)>(Matrix::Identity() - g * w);
  }

  template <class System>
  int refresh_steps() const {
    return has_own_jacobian<System> ? 1 : jacobian_refresh_steps_;
  }

  // W = ∂f/∂x: the system's own approximation where it has one, else forward differences around
  // (t₀, x₀), reusing f₀.
  template <class System>
  void form_jacobian(System& system) {
    if constexpr (has_own_jacobian<System>) {
      system.jacobian(x0_, t0_, W_);
      steps_since_jacobian_ = 0;
      return;
    }
    Vector xp = x0_, fp;
    for (std::size_t j = 0; j < N; ++j) {
      // NOTE: √ε relative increments balance truncation against round-off.
      const double dx = 1.4901161193847656e-08 * std::max(std::abs(x0_[j]), 1e-5);
      xp[j] = x0_[j] + dx;
      const double actual = xp[j] - x0_[j];
      system(xp, fp, t0_);
      for (std::size_t i = 0; i < N; ++i) W_(ix(i), ix(j)) = (fp[i] - f0_[i]) / actual;
      xp[j] = x0_[j];
    }
    steps_since_jacobian_ = 0;
  }

  template <class System>
  void attempt(System& system, double h, Vector& x_new, Vector& err) {
    const auto lu = factorize<System>(W_, h * kGamma);
    auto col = [](const Vector& v) { return Eigen::Map<const Column>(v.data()); };
    std::array<Column, 4> k;
    Vector y, fy;
    // Stage i: solve M k_i = h f(Y_i) + h W Σ γ_ij k_j.
    k[0] = lu.solve(h * col(f0_));
    for (std::size_t i = 0; i < N; ++i) y[i] = x0_[i] + kA21 * k[0](ix(i));
    system(y, fy, t0_ + kA21 * h);
    k[1] = lu.solve(h * col(fy) + h * (W_ * (kG21 * k[0])));
    for (std::size_t i = 0; i < N; ++i) y[i] = x0_[i] + kA31 * k[0](ix(i)) + kA32 * k[1](ix(i));
    system(y, fy, t0_ + (kA31 + kA32) * h);
    k[2] = lu.solve(h * col(fy) + h * (W_ * (kG31 * k[0] + kG32 * k[1])));
    for (std::size_t i = 0; i < N; ++i) y[i] = x0_[i] + kA43 * k[2](ix(i));
    system(y, fy, t0_ + kA43 * h);
    k[3] = lu.solve(h * col(fy) + h * (W_ * (kG41 * k[0] + kG42 * k[1] + kG43 * k[2])));
    Column est = Column::Zero();
    for (std::size_t s = 0; s < 4; ++s) est += (kB[s] - kBHat[s]) * k[s];
    // NOTE: the embedded method damps stiff components poorly (its R̂(∞) = −0.48 against the
    // method's 0), so the raw estimate would measure the embedded solution's stiff error, not the
    // method's. Shampine's filter (Hairer & Wanner II, §IV.8, eq. 8.20) divides the stiff
    // components by about hγλ and leaves the others as they are.
    const Column filtered = lu.solve(est);
    for (std::size_t i = 0; i < N; ++i) {
      double sol = x0_[i];
      for (std::size_t s = 0; s < 4; ++s) sol += kB[s] * k[s](ix(i));
      x_new[i] = sol;
      err[i] = filtered(ix(i));
    }
  }

  // The largest |error| / (abs + rel |x|) over the components; NaN counts as a failure.
  double error_norm(const Vector& x_new, const Vector& err) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double scale =
          control_.absolute_tolerance +
          control_.relative_tolerance * std::max(std::abs(x0_[i]), std::abs(x_new[i]));
      worst = worse_error_ratio(worst, err[i], scale);
    }
    return worst;
  }

  int jacobian_refresh_steps_;
  Matrix W_ = Matrix::Zero();
  int steps_since_jacobian_ = -1;
};

}  // namespace ascent
