#include "shard/analysis/sedov_taylor.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <span>
#include <stdexcept>

using shard::analysis::SedovTaylor;

namespace {

// Composite 5-point Gauss-Legendre rule on [a, b].
double gauss_legendre(const std::function<double(double)>& f, double a, double b, int panels) {
  constexpr std::array<double, 5> x = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                       0.5384693101056831, 0.9061798459386640};
  constexpr std::array<double, 5> w = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                       0.4786286704993665, 0.2369268850561891};
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double mid = a + (k + 0.5) * h;
    for (int i = 0; i < 5; ++i) {
      sum += w[i] * f(mid + 0.5 * h * x[i]);
    }
  }
  return 0.5 * h * sum;
}

// Measure of the shell between r and r + dr, per dr: 2 pi r (cylinder), 4 pi r^2 (sphere). In
// planar symmetry the integrals below run over the full line -R < x < R explicitly.
double shell(int dim, double r) {
  return dim == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
}

double energy_density(const SedovTaylor::Point& q, double gamma) {
  return 0.5 * q.rho * q.v * q.v + q.p / (gamma - 1.0);
}

constexpr double blast_energy = 2.5;
constexpr double ambient_density = 1.3;
constexpr double time_now = 0.7;

} // namespace

// Literature values of the shock constant xi0, R = xi0 (E t^2 / rho0)^(1/(d+2)).
TEST(SedovTaylor, LiteratureShockConstants) {
  EXPECT_NEAR(SedovTaylor(1.4, 3).xi0(), 1.033, 1e-3);
  EXPECT_NEAR(SedovTaylor(5.0 / 3.0, 3).xi0(), 1.152, 1e-3);
  EXPECT_NEAR(SedovTaylor(1.4, 2).xi0(), 1.004, 1e-3);
  // Kamm & Timmes 2007, Table 4 (gamma = 1.4): alpha = 0.851060 (spherical), 0.984041
  // (cylindrical), 0.538548 (planar, energy of one half-space, so half of ours).
  EXPECT_NEAR(SedovTaylor(1.4, 3).alpha(), 0.851060, 1e-3 * 0.851060);
  EXPECT_NEAR(SedovTaylor(1.4, 2).alpha(), 0.984041, 1e-3 * 0.984041);
  EXPECT_NEAR(0.5 * SedovTaylor(1.4, 1).alpha(), 0.538548, 1e-3 * 0.538548);
}

// Values from an independent 40-digit quadrature of the same energy integral (mpmath, tanh-sinh
// rule on Kamm & Timmes' parametric solution), to guard the numerics.
TEST(SedovTaylor, ComputedShockConstants) {
  struct Row {
    double gamma;
    int dim;
    double alpha;
  };
  const Row rows[] = {
      {1.4, 1, 1.077485584735},       {1.4, 2, 0.98407401688},
      {1.4, 3, 0.8510718547582},      {5.0 / 3.0, 1, 0.6029352379199},
      {5.0 / 3.0, 2, 0.564283436899}, {5.0 / 3.0, 3, 0.4935901495826},
  };
  for (const Row& row : rows) {
    const SedovTaylor s(row.gamma, row.dim);
    EXPECT_NEAR(s.alpha(), row.alpha, 1e-9 * row.alpha) << row.gamma << " " << row.dim;
    EXPECT_NEAR(s.xi0(), std::pow(row.alpha, -1.0 / (row.dim + 2.0)), 1e-9);
  }
}

TEST(SedovTaylor, RankineHugoniotAtTheShock) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.4, 5.0 / 3.0}) {
      const SedovTaylor s(g, dim);
      const double R = s.shock_radius(blast_energy, ambient_density, time_now);
      const double U = s.shock_speed(blast_energy, ambient_density, time_now);
      EXPECT_NEAR(U, 2.0 * R / ((dim + 2.0) * time_now), 1e-14 * U);
      const SedovTaylor::Point q = s.profile(R, blast_energy, ambient_density, time_now);
      EXPECT_NEAR(q.rho, ambient_density * (g + 1.0) / (g - 1.0), 1e-12 * q.rho);
      EXPECT_NEAR(q.v, 2.0 / (g + 1.0) * U, 1e-12 * q.v);
      EXPECT_NEAR(q.p, 2.0 / (g + 1.0) * ambient_density * U * U, 1e-12 * q.p);
      // The parametric solution joins the jump conditions continuously from inside.
      const SedovTaylor::Point in =
          s.profile(R * (1.0 - 1e-10), blast_energy, ambient_density, time_now);
      EXPECT_NEAR(in.rho, q.rho, 1e-6 * q.rho);
      EXPECT_NEAR(in.v, q.v, 1e-6 * q.v);
      EXPECT_NEAR(in.p, q.p, 1e-6 * q.p);
      const SedovTaylor::Point out =
          s.profile(R * (1.0 + 1e-10), blast_energy, ambient_density, time_now);
      EXPECT_EQ(out.rho, ambient_density);
      EXPECT_EQ(out.v, 0.0);
      EXPECT_EQ(out.p, 0.0);
    }
  }
}

// Integrating the profile over the blast volume gives back E: in 3D and 2D over the sphere and
// the cylinder cross-section, in 1D over both half-spaces -R < x < R.
TEST(SedovTaylor, ProfileIntegratesToBlastEnergy) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.2, 1.4, 5.0 / 3.0, 2.0, 3.0}) {
      const SedovTaylor s(g, dim);
      const double R = s.shock_radius(blast_energy, ambient_density, time_now);
      double energy = 0.0;
      if (dim == 1) {
        energy = gauss_legendre(
            [&](double x) {
              return energy_density(s.profile(std::abs(x), blast_energy, ambient_density, time_now),
                                    g);
            },
            -R, R, 4000);
      } else {
        energy = gauss_legendre(
            [&](double r) {
              return energy_density(s.profile(r, blast_energy, ambient_density, time_now), g) *
                     shell(dim, r);
            },
            0.0, R, 2000);
      }
      EXPECT_NEAR(energy, blast_energy, 1e-8 * blast_energy) << "gamma " << g << " dim " << dim;
    }
  }
}

// The shock has swept up all the mass it passed: the blast interior holds rho0 times its volume.
TEST(SedovTaylor, ProfileConservesMass) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.4, 5.0 / 3.0}) {
      const SedovTaylor s(g, dim);
      const double R = s.shock_radius(blast_energy, ambient_density, time_now);
      const double mass =
          dim == 1
              ? gauss_legendre(
                    [&](double x) {
                      return s.profile(std::abs(x), blast_energy, ambient_density, time_now).rho;
                    },
                    -R, R, 4000)
              : gauss_legendre(
                    [&](double r) {
                      return s.profile(r, blast_energy, ambient_density, time_now).rho *
                             shell(dim, r);
                    },
                    0.0, R, 2000);
      const double volume = dim == 1 ? 2.0 * R
                                     : (dim == 2 ? std::numbers::pi * R * R
                                                 : 4.0 / 3.0 * std::numbers::pi * R * R * R);
      EXPECT_NEAR(mass, ambient_density * volume, 1e-8 * ambient_density * volume)
          << "gamma " << g << " dim " << dim;
    }
  }
}

// The profile solves the Euler equations in the blast interior: mass, momentum and entropy
// in the form of Kamm & Timmes 2007 are checked by fourth-order finite differences in r and t.
TEST(SedovTaylor, ProfileSatisfiesEulerEquations) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.4, 5.0 / 3.0, 2.0, 3.0}) {
      const SedovTaylor s(g, dim);
      const double t = time_now;
      const double R = s.shock_radius(blast_energy, ambient_density, t);
      for (double lambda : {0.2, 0.5, 0.8, 0.95}) {
        const double r = lambda * R;
        const double hr = 1e-4 * R;
        const double ht = 1e-4 * t;
        auto at = [&](double rr, double tt) {
          return s.profile(rr, blast_energy, ambient_density, tt);
        };
        auto d = [](const std::function<double(double)>& f, double x, double h) {
          return (-f(x + 2.0 * h) + 8.0 * f(x + h) - 8.0 * f(x - h) + f(x - 2.0 * h)) / (12.0 * h);
        };
        const SedovTaylor::Point q = at(r, t);
        const double dt_lnrho = d([&](double tt) { return std::log(at(r, tt).rho); }, t, ht);
        const double dr_lnrho = d([&](double rr) { return std::log(at(rr, t).rho); }, r, hr);
        const double dt_v = d([&](double tt) { return at(r, tt).v; }, t, ht);
        const double dr_v = d([&](double rr) { return at(rr, t).v; }, r, hr);
        const double dr_p = d([&](double rr) { return at(rr, t).p; }, r, hr);
        auto entropy = [&](double rr, double tt) {
          const SedovTaylor::Point e = at(rr, tt);
          return std::log(e.p) - g * std::log(e.rho);
        };
        const double dt_s = d([&](double tt) { return entropy(r, tt); }, t, ht);
        const double dr_s = d([&](double rr) { return entropy(rr, t); }, r, hr);

        // D ln(rho)/Dt + div v = 0
        const double mass_terms[] = {dt_lnrho, q.v * dr_lnrho, dr_v, (dim - 1) * q.v / r};
        // Dv/Dt + grad(p)/rho = 0
        const double momentum_terms[] = {dt_v, q.v * dr_v, dr_p / q.rho};
        // D ln(p rho^-gamma)/Dt = 0
        const double entropy_terms[] = {dt_s, q.v * dr_s};
        auto expect_balanced = [&](std::span<const double> terms, const char* equation) {
          double sum = 0.0;
          double scale = 0.0;
          for (double term : terms) {
            sum += term;
            scale += std::abs(term);
          }
          EXPECT_LT(std::abs(sum), 1e-6 * scale)
              << equation << ": gamma " << g << " dim " << dim << " lambda " << lambda;
        };
        expect_balanced(mass_terms, "mass");
        expect_balanced(momentum_terms, "momentum");
        expect_balanced(entropy_terms, "entropy");
      }
    }
  }
}

TEST(SedovTaylor, CentreAndSelfSimilarity) {
  const SedovTaylor s(1.4, 3);
  const SedovTaylor::Point c = s.profile(0.0, blast_energy, ambient_density, time_now);
  EXPECT_EQ(c.rho, 0.0);
  EXPECT_EQ(c.v, 0.0);
  const double R = s.shock_radius(blast_energy, ambient_density, time_now);
  const double p2 = s.profile(R, blast_energy, ambient_density, time_now).p;
  // Kamm & Timmes 2007, Table 3: h = p / p2 tends to 0.3655 at the centre (gamma = 1.4, d = 3).
  EXPECT_NEAR(c.p / p2, 0.3655, 1e-4);
  EXPECT_NEAR(s.profile(1e-6 * R, blast_energy, ambient_density, time_now).p, c.p, 1e-9 * c.p);
  const SedovTaylor::Point tiny = s.profile(1e-300, blast_energy, ambient_density, time_now);
  EXPECT_EQ(tiny.rho, 0.0);
  EXPECT_NEAR(tiny.p, c.p, 1e-12 * c.p);

  // Doubling the time stretches the profile by 2^(2/5) and scales v by 2^(-3/5), p by 2^(-6/5).
  const double k = std::pow(2.0, 0.4);
  const SedovTaylor::Point a = s.profile(0.6 * R, blast_energy, ambient_density, time_now);
  const SedovTaylor::Point b =
      s.profile(0.6 * R * k, blast_energy, ambient_density, 2.0 * time_now);
  EXPECT_NEAR(b.rho, a.rho, 1e-12 * a.rho);
  EXPECT_NEAR(b.v, a.v * std::pow(2.0, -0.6), 1e-12 * a.v);
  EXPECT_NEAR(b.p, a.p * std::pow(2.0, -1.2), 1e-12 * a.p);
}

// Kamm & Timmes 2007, Table 3 (gamma = 1.4, spherical): f, g, h at given lambda = r / R.
TEST(SedovTaylor, KammTimmesSphericalTable) {
  struct Row {
    double lambda, f, g, h;
  };
  const Row rows[] = {{0.9913, 0.9814, 0.8388, 0.9116},
                      {0.9342, 0.8745, 0.3248, 0.5929},
                      {0.7950, 0.6952, 0.0620, 0.4021},
                      {0.4560, 0.3909, 0.0009, 0.3656}};
  const SedovTaylor s(1.4, 3);
  const double R = s.shock_radius(blast_energy, ambient_density, time_now);
  const SedovTaylor::Point q2 = s.profile(R, blast_energy, ambient_density, time_now);
  for (const Row& row : rows) {
    const SedovTaylor::Point q = s.profile(row.lambda * R, blast_energy, ambient_density, time_now);
    EXPECT_NEAR(q.v / q2.v, row.f, 1e-4);
    EXPECT_NEAR(q.rho / q2.rho, row.g, 1e-4);
    EXPECT_NEAR(q.p / q2.p, row.h, 1e-4);
  }
}

// gamma = 2 uses the limit of the parametric solution; it joins its neighbours continuously.
TEST(SedovTaylor, SingularGammaTwoIsContinuous) {
  for (int dim = 1; dim <= 3; ++dim) {
    const SedovTaylor at(2.0, dim);
    const SedovTaylor below(2.0 - 1e-5, dim);
    const SedovTaylor above(2.0 + 1e-5, dim);
    EXPECT_NEAR(at.alpha(), 0.5 * (below.alpha() + above.alpha()), 1e-8 * at.alpha());
    for (double lambda : {0.1, 0.5, 0.9}) {
      const double R = at.shock_radius(1.0, 1.0, 1.0);
      const SedovTaylor::Point q = at.profile(lambda * R, 1.0, 1.0, 1.0);
      const SedovTaylor::Point lo =
          below.profile(lambda * below.shock_radius(1.0, 1.0, 1.0), 1.0, 1.0, 1.0);
      EXPECT_NEAR(q.rho, lo.rho, 1e-4 * (q.rho + 1e-12));
      EXPECT_NEAR(q.v, lo.v, 1e-4 * q.v);
      EXPECT_NEAR(q.p, lo.p, 1e-4 * q.p);
    }
  }
}

TEST(SedovTaylor, RejectsInvalidArguments) {
  EXPECT_THROW(SedovTaylor(1.4, 0), std::invalid_argument);
  EXPECT_THROW(SedovTaylor(1.4, 4), std::invalid_argument);
  EXPECT_THROW(SedovTaylor(1.0, 3), std::invalid_argument);
  EXPECT_THROW(SedovTaylor(7.0, 3), std::invalid_argument);
  const SedovTaylor s(1.4, 2);
  EXPECT_THROW(s.shock_radius(0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(s.shock_radius(1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(s.profile(0.5, 1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(s.profile(-0.5, 1.0, 1.0, 1.0), std::invalid_argument);
}
