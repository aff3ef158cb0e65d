// The paper's fully soft run written by hand as one loop over plain doubles (issue 19): the
// floor an `sgfpt run` of experiments/paper/fully_soft_{adaptive,nonadaptive}.json is measured
// against. No sgfpt headers, no output files; it prints the final state and max |e| so that the
// work cannot be optimised away.
//
//   paper_loop [DURATION_S] [adaptive|nonadaptive]      (defaults: 10 adaptive)
//
// The arithmetic follows docs/model.md in the order of operations it gives (and sgfpt's code
// where the page is silent), so the non-adaptive run's final state equals sgfpt's bit for bit;
// the adaptive one agrees to the last bits until the tuner's sign test amplifies them (§4.4).
//
// Checked against sgfpt (build of 9280c6a, g++ 12.2 -O3 -DNDEBUG; this file the same flags):
//   sgfpt run experiments/paper/fully_soft_nonadaptive.json --out na --force -q
//   paper_loop 10 nonadaptive    final state and max |e| bit-equal to na/summary.json's
//                                final_state and metrics.max_abs_error (required: ≤ 1e-12 rel.)
//   paper_loop 10 adaptive       the same against fully_soft_adaptive.json: bit-equal
//                                (required: max |e| within a few per cent)
//   paper_loop 1 adaptive        bit-equal to that descriptor with "duration": 1 (required:
//                                ≤ 1e-9 rel.), and so is 100 s
// Bit equality in the adaptive runs needs x*, μs and μc from glibc exactly as sgfpt gets them
// (see opaque() below).
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

// Keeps the compiler from evaluating sin, cos, tanh, atanh of the set-up constants at compile
// time (GCC folds them with MPFR, correctly rounded; sgfpt calls glibc at run time, which may
// differ in the last bit, and the tuner would amplify that).
double opaque(double x) {
  volatile double v = x;
  return v;
}

// std::strcmp(a, b) == 0 without <cstring>.
bool same(const char* a, const char* b) {
  for (; *a != '\0' && *a == *b; ++a) ++b;
  return *a == *b;
}

// F(x) = atanh(tanh(x + D)/2), docs/model.md (4.6).
inline double sigmoid(double x, double D) { return std::atanh(std::tanh(x + D) / 2.0); }

// x*: the contractive fixed point of F nearest 0, found as sgfpt finds it once per run
// (docs/model.md §4.2: a scan of [-1, 1] in cells of ≈ 1e-3, then bisection to the last double).
double fixed_point(double D) {
  const auto residual = [D](double x) { return sigmoid(x, D) - x; };
  const auto slope = [D](double x) {  // F'(x) of atanh_tanh
    const double t = std::tanh(x + D), u = t / 2.0;
    return (1.0 - t * t) / 2.0 / (1.0 - u * u);
  };
  const auto bisect = [&](double a, double b, double ra) {
    for (int i = 0; i < 2200; ++i) {
      const double m = a + (b - a) / 2.0;
      if (m <= a || m >= b) break;  // a and b are adjacent doubles
      const double rm = residual(m);
      if (rm == 0.0) return m;
      if ((rm < 0.0) == (ra < 0.0)) {
        a = m;
        ra = rm;
      } else {
        b = m;
      }
    }
    return std::fabs(ra) <= std::fabs(residual(b)) ? a : b;
  };
  const double lo = -1.0, hi = 1.0, span = (hi - lo) / 1e-3;
  const long cells = span < 40000.0 ? (static_cast<long>(span) > 1000 ? static_cast<long>(span) : 1000)
                                    : 40000;
  const double dx = (hi - lo) / static_cast<double>(cells);
  double best = std::nan(""), x0 = lo, r0 = residual(lo);
  const auto consider = [&](double x) {
    const double s = slope(x);
    if (s < 1.0 && s > -1.0 && (std::isnan(best) || std::fabs(x) < std::fabs(best))) best = x;
  };
  for (long i = 1; i <= cells; ++i) {
    const double x1 = lo + dx * static_cast<double>(i), r1 = residual(x1);
    if (r0 == 0.0) consider(x0);
    else if ((r0 < 0.0) != (r1 < 0.0) && r1 != 0.0) consider(bisect(x0, x1, r0));
    x0 = x1;
    r0 = r1;
  }
  if (r0 == 0.0) consider(x0);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 10.0;
  bool adaptive = true;
  if (argc > 3 || (argc > 1 && (same(argv[1], "-h") || same(argv[1], "--help")))) {
    std::fprintf(stderr, "usage: %s [DURATION_S] [adaptive|nonadaptive]\n", argv[0]);
    return 2;
  }
  if (argc > 1) {
    char* end = nullptr;
    duration = std::strtod(argv[1], &end);
    if (end == argv[1] || *end != '\0' || !(duration > 0.0) || !std::isfinite(duration)) {
      std::fprintf(stderr, "paper_loop: DURATION_S must be a positive number, not '%s'\n", argv[1]);
      return 2;
    }
  }
  if (argc > 2) {
    if (same(argv[2], "nonadaptive")) adaptive = false;
    else if (!same(argv[2], "adaptive")) {
      std::fprintf(stderr, "paper_loop: the mode is adaptive or nonadaptive, not '%s'\n", argv[2]);
      return 2;
    }
  }

  // experiments/paper/fully_soft_adaptive.json (the non-adaptive run differs only in
  // "adaptation": {"kind": "none"}, and has no tuner).
  const double m = 0.5, L = 1.5, g = 9.81;                  // plant, paper Table I
  const double mh = 1.0, Lh = 1.0, gh = 10.0;               // the model's m̂, L̂, ĝ
  const double o1 = 0.9, a1 = 0.3, w1 = 1.2;                // q1N = 0.9 + 0.3 sin(1.2 t)
  const double o2 = 0.0, a2 = 0.5, w2 = 0.9;                // q2N = 0.5 sin(0.9 t)
  const double lambda = 4.0, T = 1e-3, h = 1e-4, from = 5.0;
  const double A = -8.0, eps = 1e-12, D = opaque(0.3);
  const double beta = 0.9, c_dec = 0.95, c_inc = 1.001, alpha_min = 0.01, alpha_max = 1.0;
  const int rules = 9;
  const double lo = opaque(-3.141592653589793), hi = opaque(3.141592653589793);

  // (3.2): the number of control cycles; (6.2): Euler substeps per period.
  const double n_real = duration / T, n_round = std::round(n_real);
  const long cycles = static_cast<long>(std::fabs(n_real - n_round) <= 1e-9 * n_round ? n_round
                                                                                      : std::floor(n_real));
  const long substeps = std::llround(T / h);

  // (5.2): the 9 nodes and the consequents sin c_i, cos c_i of μs, μc.
  const double dc = (hi - lo) / static_cast<double>(rules - 1);
  double node[rules], ys[rules], yc[rules];
  for (int i = 0; i < rules; ++i) node[i] = lo + dc * static_cast<double>(i);
  node[rules - 1] = hi;
  for (int i = 0; i < rules; ++i) {
    ys[i] = std::sin(node[i]);
    yc[i] = std::cos(node[i]);
  }
  const double x_star = adaptive ? fixed_point(D) : 0.0;

  // (3.3)-(3.5): the kinematic block's coefficients, as the code forms them.
  const double L3 = lambda * lambda * lambda, L2x3 = 3.0 * lambda * lambda, Lx3 = 3.0 * lambda;
  const double mL2 = m * (L * L), mgL = m * g * L;          // plant, (1.4)
  const double mL2h = mh * (Lh * Lh), mgLh = mh * gh * Lh;  // model, (5.1)

  double q1 = 0.95, q2 = -0.05, dq1 = 0.0, dq2 = 0.0;       // initial_state
  double eint1 = 0.0, eint2 = 0.0;                          // (3.4)
  double r1p = 0.0, r2p = 0.0;                              // r_{k-1}
  double f1 = 0.0, f2 = 0.0;                                // f_{k-1}, (7.1)
  double al1 = 1.0, al2 = 1.0, b1 = 0.0, b2 = 0.0, d1p = 0.0, d2p = 0.0;  // tuner, (4.12)-(4.14)
  double max_e1 = 0.0, max_e2 = 0.0;                        // (10.1)
  const char* status = "ok";
  long k = 0;

  for (; k < cycles; ++k) {
    const double t = static_cast<double>(k) * T;  // (3.1)

    // (2.1)-(2.3), one harmonic term per joint, phase 0.
    const double arg1 = w1 * t + 0.0, arg2 = w2 * t + 0.0;
    const double s1 = std::sin(arg1), c1 = std::cos(arg1), s2 = std::sin(arg2), c2 = std::cos(arg2);
    double qn1 = o1, qn2 = o2, dqn1 = 0.0, dqn2 = 0.0, ddqn1 = 0.0, ddqn2 = 0.0;
    qn1 += a1 * s1;
    dqn1 += a1 * w1 * c1;
    ddqn1 -= a1 * (w1 * w1) * s1;
    qn2 += a2 * s2;
    dqn2 += a2 * w2 * c2;
    ddqn2 -= a2 * (w2 * w2) * s2;

    // (3.3)-(3.5)
    const double e1 = qn1 - q1, e2 = qn2 - q2, de1 = dqn1 - dq1, de2 = dqn2 - dq2;
    eint1 += T * e1;
    eint2 += T * e2;
    const double des1 = ddqn1 + L3 * eint1 + L2x3 * e1 + Lx3 * de1;
    const double des2 = ddqn2 + L3 * eint2 + L2x3 * e2 + Lx3 * de2;

    // (4.1)-(4.4): SGFPT MIMO from cycle 1 on, with the α of the previous cycles.
    double r1 = des1, r2 = des2;
    if (adaptive && k > 0) {
      const double v1 = al1 * (f1 - des1), v2 = al2 * (f2 - des2);  // (4.2), (4.3)
      const double norm = std::sqrt(v1 * v1 + v2 * v2);
      if (norm > eps) {
        const double step = sigmoid(A * norm + x_star, D) - x_star;
        r1 = r1p + step * v1 / norm;
        r2 = r2p + step * v2 / norm;
      } else {
        r1 = r1p;
        r2 = r2p;
      }
      // (4.12)-(4.14): the buffer, then α, joint by joint; the new α applies from k + 1.
      const double d1 = r1 - r1p, d2 = r2 - r2p;
      if (k >= 2) {
        b1 = beta * b1 + d1 * d1p;
        // max(a, b) as (a < b ? b : a) and min(a, b) as (b < a ? b : a), as std::max and
        // std::min are: plain compares (std::fmax is a libm call, for its NaN rule).
        const double dec1 = c_dec * al1, inc1 = c_inc * al1;
        al1 = b1 < 0.0 ? (alpha_min < dec1 ? dec1 : alpha_min) : (inc1 < alpha_max ? inc1 : alpha_max);
        b2 = beta * b2 + d2 * d2p;
        const double dec2 = c_dec * al2, inc2 = c_inc * al2;
        al2 = b2 < 0.0 ? (alpha_min < dec2 ? dec2 : alpha_min) : (inc2 < alpha_max ? inc2 : alpha_max);
      }
      d1p = d1;
      d2p = d2;
    }

    // (5.1) with the fully soft model: μs, μc by (5.4) in place of sin q1, cos q1.
    const double x = q1 < lo ? lo : (hi < q1 ? hi : q1);
    long cell = static_cast<long>(std::floor((x - lo) / dc));
    if (cell > rules - 2) cell = rules - 2;
    const double wgt = (x - node[cell]) / dc;
    const double mus = (1.0 - wgt) * ys[cell] + wgt * ys[cell + 1];
    const double muc = (1.0 - wgt) * yc[cell] + wgt * yc[cell + 1];
    const double Q1 = mL2h * r1 + (-mL2h * mus * muc * (dq2 * dq2) + mgLh * mus);
    const double Q2 = mL2h * (mus * mus) * r2 + 2.0 * mL2h * mus * muc * dq1 * dq2;
    r1p = r1;
    r2p = r2;
    if (!std::isfinite(des1) || !std::isfinite(des2) || !std::isfinite(r1) || !std::isfinite(r2) ||
        !std::isfinite(Q1) || !std::isfinite(Q2)) {
      status = "diverged";
      break;
    }

    // (6.1), (8.1): Q held, Euler substeps; (1.4) for ddq, q and dq both from the old state.
    double y1 = q1, y2 = q2, z1 = dq1, z2 = dq2;
    bool singular = false;
    for (long i = 0; i < substeps; ++i) {
      const double s = std::sin(y1), c = std::cos(y1);
      singular = singular || std::fabs(s) < 1e-9;
      const double h1 = -mL2 * s * c * (z2 * z2) + mgL * s;
      const double h2 = 2.0 * mL2 * s * c * z1 * z2;
      const double dd1 = (Q1 - h1) / mL2, dd2 = (Q2 - h2) / (mL2 * (s * s));
      y1 = y1 + h * z1;
      y2 = y2 + h * z2;
      z1 = z1 + h * dd1;
      z2 = z2 + h * dd2;
    }
    if (singular) {
      status = "singular";
      break;
    }
    if (!std::isfinite(y1) || !std::isfinite(y2) || !std::isfinite(z1) || !std::isfinite(z2) ||
        std::fabs(z1) > 1e6 || std::fabs(z2) > 1e6) {
      status = "diverged";
      break;
    }

    // (7.1): the response at t_{k+1} under the held Q, used by cycle k + 1.
    const double s = std::sin(y1), c = std::cos(y1);
    if (std::fabs(s) < 1e-9) {
      status = "singular";
      break;
    }
    const double h1 = -mL2 * s * c * (z2 * z2) + mgL * s;
    const double h2 = 2.0 * mL2 * s * c * z1 * z2;
    f1 = (Q1 - h1) / mL2;
    f2 = (Q2 - h2) / (mL2 * (s * s));
    if (!std::isfinite(f1) || !std::isfinite(f2)) {
      status = "diverged";
      break;
    }

    // (10.1): max |e| over t_k >= from, e taken at t_k.
    if (t >= from) {
      const double ae1 = std::fabs(e1), ae2 = std::fabs(e2);
      if (max_e1 < ae1) max_e1 = ae1;
      if (max_e2 < ae2) max_e2 = ae2;
    }
    q1 = y1;
    q2 = y2;
    dq1 = z1;
    dq2 = z2;
  }

  std::printf("status %s after %ld control cycles (t_end = %.17g s)\n", status, k,
              static_cast<double>(k) * T);
  std::printf("final_state %.17g %.17g %.17g %.17g\n", q1, q2, dq1, dq2);
  std::printf("max_abs_error %.17g %.17g\n", max_e1, max_e2);
  return same(status, "ok") ? 0 : 3;
}
