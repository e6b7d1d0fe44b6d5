#include "shard/analysis/sedov_taylor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace shard::analysis {

namespace {

// 7-point Gauss / 15-point Kronrod pair on [-1, 1] (Piessens et al. 1983, QUADPACK qk15).
constexpr std::array<double, 8> kronrod_nodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kronrod_weights = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss weights belong to the odd-indexed Kronrod nodes 1, 3, 5, 7.
constexpr std::array<double, 4> gauss_weights = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
  double a, b, value, error;
};

template <class F> Panel kronrod_panel(const F& f, double a, double b) {
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  const double f_mid = f(mid);
  double kronrod = kronrod_weights[7] * f_mid;
  double gauss = gauss_weights[3] * f_mid;
  double absolute = kronrod_weights[7] * std::abs(f_mid);
  for (int i = 0; i < 7; ++i) {
    const double lo = f(mid - half * kronrod_nodes[i]);
    const double hi = f(mid + half * kronrod_nodes[i]);
    kronrod += kronrod_weights[i] * (lo + hi);
    absolute += kronrod_weights[i] * (std::abs(lo) + std::abs(hi));
    if (i % 2 == 1) {
      gauss += gauss_weights[i / 2] * (lo + hi);
    }
  }
  // The Gauss-Kronrod difference, floored at the rounding level of the panel.
  const double error = std::max(std::abs(half * (kronrod - gauss)),
                                50.0 * std::numeric_limits<double>::epsilon() * half * absolute);
  return {a, b, half * kronrod, error};
}

// Globally adaptive Gauss-Kronrod quadrature (the QAG strategy of QUADPACK, Piessens et al.
// 1983): the panel with the largest error estimate is bisected until the summed estimate falls
// below rel_tol times the integral or the panel budget is spent.
template <class F> double integrate(const F& f, double a, double b, double rel_tol) {
  constexpr std::size_t max_panels = 4000;
  std::vector<Panel> panels{kronrod_panel(f, a, b)};
  while (panels.size() < max_panels) {
    double value = 0.0;
    double error = 0.0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
      value += panels[i].value;
      error += panels[i].error;
      if (panels[i].error > panels[worst].error) {
        worst = i;
      }
    }
    if (error <= rel_tol * std::abs(value)) {
      break;
    }
    const Panel split = panels[worst];
    const double mid = 0.5 * (split.a + split.b);
    panels[worst] = kronrod_panel(f, split.a, mid);
    panels.push_back(kronrod_panel(f, mid, split.b));
  }
  double value = 0.0;
  for (const Panel& panel : panels) {
    value += panel.value;
  }
  return value;
}

// Surface of the unit sphere in d dimensions; for d = 1 both sides of the plane count.
double unit_surface(int dim) {
  return dim == 1 ? 2.0 : (dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi);
}

void check_positive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("SedovTaylor: ") + name + " must be finite and > 0");
  }
}

} // namespace

SedovTaylor::SedovTaylor(double gamma, int dim) : gamma_(gamma), dim_(dim) {
  if (dim < 1 || dim > 3) {
    throw std::invalid_argument("SedovTaylor: dim must be 1, 2 or 3");
  }
  if (!(std::isfinite(gamma) && gamma > 1.0)) {
    throw std::invalid_argument("SedovTaylor: gamma must be finite and > 1");
  }
  const double j = dim;
  // Denominator of Kamm's d; it vanishes at gamma = 7 in spherical symmetry, where the shock
  // value V2 meets the singular point V* = 2 / (j (gamma - 1) + 2) (Kamm 2000, eqs. 18-19).
  const double d_den = j * (3.0 - gamma) + 2.0 * (gamma - 1.0);
  if (!(d_den > 0.0)) {
    throw std::invalid_argument("SedovTaylor: spherical blast needs gamma < 7");
  }

  // Within 1e-8 of gamma = 2 the standard exponents alpha_4, alpha_5 diverge; the limit is used.
  singular_ = std::abs(gamma - 2.0) < 1e-8;
  const double g = singular_ ? 2.0 : gamma;

  // Kamm 2000, eqs. 33-37 for a, b, c, d, e and eqs. 42-47 for alpha_0..alpha_5, omega = 0.
  a_ = (j + 2.0) * (g + 1.0) / 4.0;
  b_ = (g + 1.0) / (g - 1.0);
  c_ = (j + 2.0) * g / 2.0;
  d_ = (j + 2.0) * (g + 1.0) / (j * (3.0 - g) + 2.0 * (g - 1.0));
  e_ = (2.0 + j * (g - 1.0)) / 2.0;
  a0_ = 2.0 / (j + 2.0);
  a2_ = -(g - 1.0) / (2.0 * (g - 1.0) + j);
  a1_ = (j + 2.0) * g / (2.0 + j * (g - 1.0)) *
        (2.0 * j * (2.0 - g) / (g * (j + 2.0) * (j + 2.0)) - a2_);
  a3_ = j / (2.0 * (g - 1.0) + j);
  a4_ = singular_ ? 0.0 : (j + 2.0) * a1_ / (2.0 - g);
  a5_ = singular_ ? 0.0 : -2.0 / (2.0 - g);
  // The parameter V runs from V0 at the centre (c V0 = 1, x2 = 0) to V2 at the shock.
  v0_ = 2.0 / ((j + 2.0) * g);
  v2_ = 4.0 / ((j + 2.0) * (g + 1.0));

  alpha_ = unit_surface(dim_) * 8.0 * energy_integral() /
           ((j + 2.0) * (j + 2.0) * (gamma_ * gamma_ - 1.0));
  xi0_ = std::pow(alpha_, -1.0 / (j + 2.0));
}

// Sedov's parametric solution in the form of Kamm 2000, eqs. 29-32 and 38-41 (omega = 0):
//   x1 = a V, x2 = b (c V - 1), x3 = d (1 - e V), x4 = b (1 - c V / gamma),
//   lambda = x1^-a0 x2^-a2 x3^-a1,  f = x1 lambda,
//   g = x2^a3 x3^a4 x4^a5,  h = x1^(j a0) x3^(a4 - 2 a1) x4^(1 + a5).
// At gamma = 2, x3 = x4 = x and a4 ln x3 + a5 ln x4 tends to
//   S = -(2 - j)/(j + 2) ln x - 4 j/(j + 2) + 3 j V / x,
// the derivative in gamma of the vanishing numerator (j + 2) a1 ln x3 - 2 ln x4; this is the
// omega = j (2 - gamma) solution of Book 1994 (Shock Waves 4, 1), eqs. 23-25.
SedovTaylor::Similarity SedovTaylor::similarity(double log_delta) const {
  const double j = dim_;
  const double delta = std::exp(log_delta);
  const double v = v0_ + delta;
  const double l1 = std::log(a_ * v);
  const double l2 = std::log(b_ * c_) + log_delta; // x2 = b c delta, exact near the centre
  const double l3 = std::log(d_ * (1.0 - e_ * v));
  const double g = singular_ ? 2.0 : gamma_;
  const double l4 = std::log(b_ * (1.0 - c_ * v / g));

  Similarity s{};
  s.log_lambda = -a0_ * l1 - a2_ * l2 - a1_ * l3;
  s.log_f = l1 + s.log_lambda;
  if (singular_) {
    const double x = std::exp(l4);
    const double sing = -(2.0 - j) / (j + 2.0) * l4 - 4.0 * j / (j + 2.0) + 3.0 * j * v / x;
    s.log_g = a3_ * l2 + sing;
    s.log_h = j * a0_ * l1 + sing + (1.0 - 2.0 * a1_) * l4;
  } else {
    s.log_g = a3_ * l2 + a4_ * l3 + a5_ * l4;
    s.log_h = j * a0_ * l1 + (a4_ - 2.0 * a1_) * l3 + (1.0 + a5_) * l4;
  }
  s.dlog_lambda = -a0_ * delta / v - a2_ + a1_ * e_ * delta / (1.0 - e_ * v);
  return s;
}

// ln(delta) at which ln(lambda) takes the given value (< 0): ln(lambda) increases monotonically
// in ln(delta), from -infinity at the centre to 0 at the shock. Bracketed Newton iteration.
double SedovTaylor::solve_log_delta(double log_lambda) const {
  const double hi_start = std::log(v2_ - v0_);
  double hi = hi_start;
  double width = 1.0;
  double lo = hi - width;
  while (similarity(lo).log_lambda > log_lambda) {
    hi = lo;
    width *= 2.0;
    lo = hi_start - width;
  }
  double s = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const Similarity sim = similarity(s);
    const double residual = sim.log_lambda - log_lambda;
    if (residual == 0.0) {
      break;
    }
    if (residual < 0.0) {
      lo = s;
    } else {
      hi = s;
    }
    double next = s - residual / sim.dlog_lambda;
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    const double step = std::abs(next - s);
    s = next;
    if (step <= 1e-15 * (1.0 + std::abs(s))) {
      break;
    }
  }
  return s;
}

// I = int_0^1 (g f^2 + h) lambda^(d-1) dlambda, the energy integral of Kamm 2000 (eqs. 57-58,
// 67-68) in the form alpha = sigma_d 8 I / ((d+2)^2 (gamma^2-1)), sigma_d = 2, 2 pi, 4 pi (both
// half-spaces counted in planar symmetry). It is evaluated in the variable ln(delta), where the
// integrand decays like lambda^d towards the centre; the part below lambda^d = e^-60 is dropped.
double SedovTaylor::energy_integral() const {
  const double j = dim_;
  const double s_hi = std::log(v2_ - v0_);
  const double s_lo = solve_log_delta(-60.0 / j);
  auto integrand = [&](double s) {
    const Similarity sim = similarity(s);
    return (std::exp(sim.log_g + 2.0 * sim.log_f) + std::exp(sim.log_h)) *
           std::exp(j * sim.log_lambda) * sim.dlog_lambda;
  };
  return integrate(integrand, s_lo, s_hi, 1e-13);
}

double SedovTaylor::shock_radius(double E, double rho0, double t) const {
  check_positive(E, "E");
  check_positive(rho0, "rho0");
  check_positive(t, "t");
  return xi0_ * std::pow(E * t * t / rho0, 1.0 / (dim_ + 2.0));
}

double SedovTaylor::shock_speed(double E, double rho0, double t) const {
  return 2.0 * shock_radius(E, rho0, t) / ((dim_ + 2.0) * t);
}

SedovTaylor::Point SedovTaylor::profile(double r, double E, double rho0, double t) const {
  if (!(std::isfinite(r) && r >= 0.0)) {
    throw std::invalid_argument("SedovTaylor: r must be finite and >= 0");
  }
  const double radius = shock_radius(E, rho0, t);
  if (r > radius) {
    return {rho0, 0.0, 0.0};
  }
  // Rankine-Hugoniot state behind a strong shock (Sedov 1959; Kamm & Timmes 2007).
  const double speed = 2.0 * radius / ((dim_ + 2.0) * t);
  const double rho2 = rho0 * (gamma_ + 1.0) / (gamma_ - 1.0);
  const double v2 = 2.0 / (gamma_ + 1.0) * speed;
  const double p2 = 2.0 / (gamma_ + 1.0) * rho0 * speed * speed;
  if (r == radius) {
    return {rho2, v2, p2};
  }
  // At the centre (or where r / R underflows) ln(delta) = -infinity gives the limiting state.
  const double lambda = r / radius;
  const double s =
      lambda > 0.0 ? solve_log_delta(std::log(lambda)) : -std::numeric_limits<double>::infinity();
  const Similarity sim = similarity(s);
  return {rho2 * std::exp(sim.log_g), v2 * std::exp(sim.log_f), p2 * std::exp(sim.log_h)};
}

} // namespace shard::analysis
