// Dormand–Prince 8(5,3) with its 7th-order dense output, controlled, on a fixed-size state.
//
// Reference: E. Hairer, S. P. Nørsett and G. Wanner, Solving Ordinary Differential Equations I
// (2nd ed., Springer 1993): §II.5 (the 8th-order method of Dormand and Prince with the error
// estimator built from embedded 5th- and 3rd-order solutions), §II.6 (dense output) and §II.10
// (the code DOP853, whose dense output of order 7 takes three more stages). The coefficients are
// those of Hairer's published DOP853 code, to 30 digits.
//
// Contract:
//  - the step is of order 8: a local error O(h⁹), a global one O(h⁸) on a smooth problem;
//  - calc_state is of order 7 inside the last step (a local error O(h⁸)), and costs 3 evaluations
//    once per step, on its first call there; at the step's ends it gives the step's states;
//  - the error control bounds Hairer's estimate of the 8th-order solution's local error: with E₅
//    and E₃ the largest over the components of |e₅| and |e₃| (the differences from the embedded
//    5th- and 3rd-order solutions), each divided by abs + rel (|x| + h |ẋ|), e = E₅² / √(E₅² +
//    0.01 E₃²) ≤ 1 (it behaves as O(h⁸)). NOTE: the largest component and the scale of
//    dormand_prince.hpp, where Hairer's code takes a root mean square and abs + rel max(|x₀|,
//    |x₁|), so that one tolerance means the same to both steppers. Combined per component instead,
//    e jumped to |e₅| wherever a component's e₃ passed through 0 (the smooth pendulum of
//    tests/support over 200 s at 1e-10: 74 rejections, 7 439 evaluations; so: 66 and 7 291);
//  - a step costs 12 evaluations (11 when rejected: the first stage is the last step's last, FSAL).
//
// Step-size control as Hairer's DOP853 code: rejected: h × max(0.9 e^(−1/8), 1/3); accepted:
// h × min(0.9 e^(−1/8), 6), not longer right after a rejection in the same step; never above the
// largest step. NOTE: unlike dormand_prince.hpp (Odeint's rule), an accepted step with e > 0.9⁸
// = 0.43 is shortened, as in Hairer's code: keeping it made the next step fail (the smooth
// pendulum of tests/support over 200 s at 1e-10: 66 rejections, 7 291 evaluations; shortened:
// 16 and 6 729).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ascent/integration/step_control.hpp"

namespace ascent {

// NOTE: the stages k₀…k₁₅ are those of Hairer's DOP853 numbered from 0 in the order of their
// nodes' table kC: k₀ is f at the step's start and k₁₂ f at its end (the FSAL stage, evaluated once
// the step is accepted); k₁₃…k₁₅ are the dense output's. StepEnds' f0_ and f1_ are k₀ and k₁₂.
template <std::size_t N>
class Dop853 : public StepEnds<N> {
  using Base = StepEnds<N>;
  using Base::control_, Base::dt_, Base::f0_, Base::f1_, Base::t0_, Base::t1_, Base::x0_, Base::x1_;

 public:
  using Vector = std::array<double, N>;
  using Settings = StepControlSettings;

  explicit Dop853(const Settings& s) : Base(s) {}

  // NOTE: initialize, continue_at_kink, set_tolerances and the current_… accessors are StepEnds';
  // after the first two the last step is empty (t₀ = t₁), where calc_state gives x₁.

  /// One accepted step, of at most t_limit − current_time() (> 0). Returns the rejected tries.
  template <class System>
  int do_step(System& system, double t_limit) {
    dense_ready_ = false;  // the three stages are the step's
    return this->controlled_step(
        "dop853", t_limit, [&](double h, double) { return attempt(system, h); },
        [&](double e, double h, int rejected) {
          // NOTE: f₁ once the step is accepted (the error estimate does not need it), at the time
          // the step ends at: t_limit when it lands there (t₀ + h may round off it).
          evaluate_at_step_end(system, x1_, f1_, t1_);
          const double factor = 0.9 * std::pow(std::max(e, kMinError), -1.0 / 8.0);
          return h * (rejected == 0 ? factor : std::min(factor, 1.0));
        },
        [](double e, double h) {
          return h * std::max(std::isfinite(e) ? 0.9 * std::pow(e, -1.0 / 8.0) : 0.0, kMinShrink);
        });
  }

  /// The state at t in [previous_time(), current_time()], 7th order. The first call after a step
  /// evaluates the dense output's three stages there (`system` is the one the step was taken with).
  template <class System>
  void calc_state(System& system, double t, Vector& out) {
    const double h = t1_ - t0_;
    if (!(h > 0.0)) {
      out = x1_;
      return;
    }
    if (!dense_ready_) prepare_dense_output(system, h);
    // x₀ + θ (r₀ + θ' (r₁ + θ (r₂ + θ' (r₃ + θ (r₄ + θ' (r₅ + θ r₆)))))), θ' = 1 − θ.
    const double theta = (t - t0_) / h, theta1 = 1.0 - theta;
    for (std::size_t i = 0; i < N; ++i) {
      double p = r_[6][i];
      for (std::size_t m = 6; m-- > 0;) p = r_[m][i] + (m % 2 == 0 ? theta1 : theta) * p;
      out[i] = x0_[i] + theta * p;
    }
  }

 private:
  static constexpr std::size_t kStages = 16;
  // The nodes c and the matrix a (row i: the weights of k₀…k_{i−1} in stage i's state); row 12 is
  // the 8th-order solution's weights b (and stage 12, at c = 1, is f there: FSAL).
  static constexpr double kC[kStages] = {0.0,
                                         0.526001519587677318785587544488e-01,
                                         0.789002279381515978178381316732e-01,
                                         0.118350341907227396726757197510,
                                         0.281649658092772603273242802490,
                                         0.333333333333333333333333333333,
                                         0.25,
                                         0.307692307692307692307692307692,
                                         0.651282051282051282051282051282,
                                         0.6,
                                         0.857142857142857142857142857142,
                                         1.0,
                                         1.0,
                                         0.1,
                                         0.2,
                                         0.777777777777777777777777777778};
  static constexpr double kA[kStages][kStages] = {
      {},
      {5.26001519587677318785587544488e-2},
      {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
      {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
      {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1,
       9.24834003261792003115737966543e-1},
      {3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
       1.25467687566822425016691814123e-1},
      {3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1,
       6.02165389804559606850219397283e-2, -1.7578125e-2},
      {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
       1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
       8.27378916381402288758473766002e-3},
      {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825,
       -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
       2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1},
      {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468,
       -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
       1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
       -2.03312017085086261358222928593e-2},
      {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209,
       1.09143734899672957818500254654, -8.14978701074692612513997267357,
       -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
       2.49360555267965238987089396762, -3.0467644718982195003823669022},
      {2.27331014751653820792359768449, 0.0, 0.0, -1.05344954667372501984066689879e1,
       -2.00087205822486249909675718444, -1.79589318631187989172765950534e1,
       2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
       -8.87285693353062954433549289258, 1.23605671757943030647266201528e1,
       6.43392746015763530355970484046e-1},
      {5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0, 4.45031289275240888144113950566,
       1.89151789931450038304281599044, -5.8012039600105847814672114227,
       3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
       2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2},
      {5.61675022830479523392909219681e-2, 0.0, 0.0, 0.0, 0.0, 0.0,
       2.53500210216624811088794765333e-1, -2.46239037470802489917441475441e-1,
       -1.24191423263816360469010140626e-1, 1.5329179827876569731206322685e-1,
       8.20105229563468988491666602057e-3, 7.56789766054569976138603589584e-3, -8.298e-3},
      {3.18346481635021405060768473261e-2, 0.0, 0.0, 0.0, 0.0, 2.83009096723667755288322961402e-2,
       5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2, 0.0, 0.0,
       -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
       -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1},
      {-4.28896301583791923408573538692e-1, 0.0, 0.0, 0.0, 0.0, -4.69762141536116384314449447206,
       7.68342119606259904184240953878, 4.06898981839711007970213554331,
       3.56727187455281109270669543021e-1, 0.0, 0.0, 0.0, -1.39902416515901462129418009734e-3,
       2.9475147891527723389556272149, -9.15095847217987001081870187138}};
  static constexpr std::size_t kSolution = 12;  // the row of kA that holds b
  // The 8th-order solution minus the 5th-order one (e₅), per stage k₀…k₁₁, and the 3rd-order
  // solution's weights b̂ of k₀, k₈ and k₁₁ (the others are 0): e₃ = Σ b_j k_j − Σ b̂_j k_j.
  static constexpr double kE5[12] = {0.1312004499419488073250102996e-1,
                                     0.0,
                                     0.0,
                                     0.0,
                                     0.0,
                                     -0.1225156446376204440720569753e1,
                                     -0.4957589496572501915214079952,
                                     0.1664377182454986536961530415e1,
                                     -0.3503288487499736816886487290,
                                     0.3341791187130174790297318841,
                                     0.8192320648511571246570742613e-1,
                                     -0.2235530786388629525884427845e-1};
  static constexpr double kB3[3] = {0.244094488188976377952755905512,
                                    0.733846688281611857341361741547,
                                    0.220588235294117647058823529412e-1};
  // The dense output's coefficients r₃…r₆ = h Σⱼ d_{m j} k_j (Hairer's d₄…d₇), per stage k₀…k₁₅.
  static constexpr double kD[4][kStages] = {
      {-0.84289382761090128651353491142e1, 0.0, 0.0, 0.0, 0.0, 0.56671495351937776962531783590,
       -0.30689499459498916912797304727e1, 0.23846676565120698287728149680e1,
       0.21170345824450282767155149946e1, -0.87139158377797299206789907490,
       0.22404374302607882758541771650e1, 0.63157877876946881815570249290,
       -0.88990336451333310820698117400e-1, 0.18148505520854727256656404962e2,
       -0.91946323924783554000451984436e1, -0.44360363875948939664310572000e1},
      {0.10427508642579134603413151009e2, 0.0, 0.0, 0.0, 0.0, 0.24228349177525818288430175319e3,
       0.16520045171727028198505394887e3, -0.37454675472269020279518312152e3,
       -0.22113666853125306036270938578e2, 0.77334326684722638389603898808e1,
       -0.30674084731089398182061213626e2, -0.93321305264302278729567221706e1,
       0.15697238121770843886131091075e2, -0.31139403219565177677282850411e2,
       -0.93529243588444783865713862664e1, 0.35816841486394083752465898540e2},
      {0.19985053242002433820987653617e2, 0.0, 0.0, 0.0, 0.0, -0.38703730874935176555105901742e3,
       -0.18917813819516756882830838328e3, 0.52780815920542364900561016686e3,
       -0.11573902539959630126141871134e2, 0.68812326946963000169666922661e1,
       -0.10006050966910838403183860980e1, 0.77771377980534432092869265740,
       -0.27782057523535084065932004339e1, -0.60196695231264120758267380846e2,
       0.84320405506677161018159903784e2, 0.11992291136182789328035130030e2},
      {-0.25693933462703749003312586129e2, 0.0, 0.0, 0.0, 0.0, -0.15418974869023643374053993627e3,
       -0.23152937917604549567536039109e3, 0.35763911791061412378285349910e3,
       0.93405324183624310003907691704e2, -0.37458323136451633156875139351e2,
       0.10409964950896230045147246184e3, 0.29840293426660503123344363579e2,
       -0.43533456590011143754432175058e2, 0.96324553959188282948394950600e2,
       -0.39177261675615439165231486172e2, -0.14972683625798562581422125276e3}};
  static constexpr double kMinError = 3.90625e-7;  // (0.9 / 6)⁸ = 0.15⁸: growth at most 6
  static constexpr double kMinShrink = 1.0 / 3.0;  // Hairer's fac1 = 0.333

  // The state of stage i, x₀ + h Σ_{j<i} a_ij k_j, into y.
  void stage_state(std::size_t i, double h, Vector& y) const {
    y = x0_;
    for (std::size_t j = 0; j < i; ++j) {
      const double w = h * kA[i][j];
      if (w == 0.0) continue;
      for (std::size_t n = 0; n < N; ++n) y[n] += w * k_[j][n];
    }
  }

  // One step of h from (t₀, x₀, k₀): fills k₁…k₁₁ and x₁ and returns the error ratio.
  template <class System>
  double attempt(System& system, double h) {
    k_[0] = f0_;
    Vector y;
    for (std::size_t i = 1; i < kSolution; ++i) {
      stage_state(i, h, y);
      system(y, k_[i], t0_ + kC[i] * h);
    }
    stage_state(kSolution, h, x1_);
    double worst5 = 0.0, worst3 = 0.0;
    for (std::size_t n = 0; n < N; ++n) {
      double e5 = 0.0, b8 = 0.0;
      for (std::size_t j = 0; j < kSolution; ++j) {
        e5 += kE5[j] * k_[j][n];
        b8 += kA[kSolution][j] * k_[j][n];
      }
      const double e3 = b8 - (kB3[0] * k_[0][n] + kB3[1] * k_[8][n] + kB3[2] * k_[11][n]);
      const double scale = control_.absolute_tolerance +
                           control_.relative_tolerance * (std::abs(x0_[n]) + h * std::abs(f0_[n]));
      worst5 = worse_error_ratio(worst5, h * e5, scale);
      worst3 = worse_error_ratio(worst3, h * e3, scale);
    }
    // NOTE: a state the models cannot evaluate (NaN, counted infinite) is rejected; 0 where both
    // estimates vanish.
    if (!std::isfinite(worst5 + worst3)) return std::numeric_limits<double>::infinity();
    const double denominator = std::sqrt(worst5 * worst5 + 0.01 * worst3 * worst3);
    return denominator == 0.0 ? 0.0 : worst5 * worst5 / denominator;
  }

  // The three more stages of the accepted step and the interpolant's coefficients r₀…r₆.
  template <class System>
  void prepare_dense_output(System& system, double h) {
    k_[kSolution] = f1_;
    Vector y;
    for (std::size_t i = kSolution + 1; i < kStages; ++i) {
      stage_state(i, h, y);
      system(y, k_[i], t0_ + kC[i] * h);
    }
    for (std::size_t n = 0; n < N; ++n) {
      const double dx = x1_[n] - x0_[n];
      r_[0][n] = dx;
      r_[1][n] = h * f0_[n] - dx;
      r_[2][n] = 2.0 * dx - h * (f0_[n] + f1_[n]);
      for (std::size_t m = 0; m < 4; ++m) {
        double s = 0.0;
        for (std::size_t j = 0; j < kStages; ++j) s += kD[m][j] * k_[j][n];
        r_[3 + m][n] = h * s;
      }
    }
    dense_ready_ = true;
  }

  std::array<Vector, kStages> k_{};
  std::array<Vector, 7> r_{};
  bool dense_ready_ = false;
};

}  // namespace ascent
