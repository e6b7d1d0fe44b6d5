#pragma once
// The pressure-volume law of the Advanced Fundamental Concrete (AFC) model, as seed 002
// (Nordendale et al. 2016, section 2.1) describes it, with mu = rho / rho0 - 1 and the pressure
// P positive in compression (soil mechanics, I1 = -P):
//   elastic    P = Ke mu,                          mu <= mu_crush,  Ke = p_crush / mu_crush;
//   crushing   P = max(p_crush, K1 mu + K2 mu^2 + K3 mu^3),          mu_crush < mu <= mu_lock;
//   locked     P = P_L + k_lock (mu - mu_lock),    mu > mu_lock,    P_L the crushing P at mu_lock;
// loading follows this curve while mu exceeds the largest compression mu_max reached so far.
// Below mu_max the state unloads and reloads on the line through (mu_max, P(mu_max)) with the
// bulk modulus K_u(mu_max): Ke up to mu_crush, varying linearly from Ke to k_lock as mu_max goes
// from mu_crush to mu_lock, k_lock beyond. Tension is limited to P >= -t_max.
// Shard's readings where the seed's Table 1 is not self-consistent (theory manual, section 14):
// the cubic gives 41.9 MPa at mu_crush, below p_crush = 60.6 MPa, hence the max(p_crush, .);
// it gives no k_lock, which the deck must therefore give (at least Ke: the compacted solid is not
// softer than the porous concrete).
#include <array>
#include <string_view>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Elastic to (p_crush, mu_crush), crushing on the cubic to mu_lock, then locked (deck type "afc").
struct AfcEosParameters {
  double p_crush = 0.0;  // Pa, > 0
  double mu_crush = 0.0; // > 0
  double mu_lock = 0.0;  // > mu_crush
  double K1 = 0.0;       // Pa, P = K1 mu + K2 mu^2 + K3 mu^3 in the crushing zone
  double K2 = 0.0;       // Pa
  double K3 = 0.0;       // Pa
  double k_lock = 0.0;   // Pa, >= p_crush / mu_crush (required)
  double t_max = 0.0;    // Pa, the largest tensile pressure, > 0
};

class AfcPressure final : public EquationOfState {
public:
  // The model's entry in the registry (eos_models.hpp) and its deck schema.
  using Parameters = AfcEosParameters;
  static constexpr std::string_view deck_type = "afc";
  static constexpr std::array<std::string_view, 9> deck_keys{
      "type", "p_crush", "mu_crush", "mu_lock", "K1", "K2", "K3", "k_lock", "t_max"};
  static Parameters read(const config::detail::TableReader& eos);

  AfcPressure(double rho0, const AfcEosParameters& p);

  // The virgin loading curve: a state that has never been more compressed than now.
  EosState evaluate(double rho, double u) const override;
  static constexpr bool compaction = true; // the pressure depends on mu_max
  bool has_compaction() const override { return compaction; }
  EosState evaluate_compacted(double rho, double u, double mu_max) const override;

  double loading_pressure(double mu) const;      // Pa, on the loading curve
  double unloading_modulus(double mu_max) const; // Pa, K_u
  // The volumetric strain left at P = 0 after unloading from mu_max (0 while elastic).
  double plastic_volumetric_strain(double mu_max) const;
  double pressure(double mu, double mu_max) const; // Pa, with the history and the tension limit
  double rho0() const { return rho0_; }

private:
  double cubic(double mu) const;
  double rho0_;
  AfcEosParameters p_;
  double k_elastic_, k_lock_, p_lock_;
};

} // namespace shard::material
