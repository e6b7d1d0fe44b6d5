#pragma once
// A damage model: how the scalar damage D of one particle (the fraction of its volume relieved
// of stress by cracks, 0 intact .. 1 fully damaged) grows over a time step from the particle's
// state. Point-wise, no particle loops; chosen by the deck's [material.damage] `type`.
#include <limits>
#include <memory>

#include "shard/core/particle_store.hpp"
#include "shard/material/strength/symmetric_tensor.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// How fully damaged particles separate (theory manual, section 13.5).
enum class Separation { none, sum_exclusion, smoothing_length };

// The keys every damage model has ([material.damage] shear_modulus and separation), and those of
// the crack-growth models (crack_speed, crack_dimension).
struct DamageSettings {
  double crack_speed = 0.4;         // crack growth speed over the longitudinal sound speed, > 0
  int crack_dimension = 3;          // d of the D^(1/d) growth law: 3, or 2 in planar 2D
  bool scale_shear_modulus = false; // G (1 - D) instead of a constant G
  Separation separation = Separation::none;
};

// What a model needs besides the particle's fields.
struct DamageStep {
  double dt = 0.0;                  // s
  double support_radius = 0.0;      // m, kappa h of the particle's kernel
  double particle_size = 0.0;       // m, the particle's spacing Delta = h / h_over_dx
  double shear_modulus = 0.0;       // Pa, of the intact material
  double tensile_strain_rate = 0.0; // 1/s, largest principal value of sym(grad v)
  double damage_factor = 0.5;       // the [time] damage_factor
};

class DamageModel {
public:
  virtual ~DamageModel() = default;
  // Advance D (s.damage[i]) over step.dt from the end-of-step state of real particle i; returns
  // the largest time step that the damage rate allows (+inf where it does not grow).
  virtual double advance(core::ParticleStore& s, std::size_t i, const DamageStep& step) const = 0;
};

// The stress sigma = S - p I of particle i (3 x 3; theta-theta is zz in the axisymmetric
// geometry) and its largest principal value, positive in tension.
SymmetricTensor cauchy_stress(const core::ParticleStore& s, std::size_t i);

// The stress the intact part (1 - D) of particle i carries, the one the Cagnoux-Glenn threshold
// sees (theory manual, section 13.5): the coupling reduced the tension p < 0 to (1 - D) p and,
// with `scale_shear_modulus`, the deviator's rate to G (1 - D); both are undone here, so
//   sigma_intact = S / g - p / f I,  f = 1 - D where p < 0 (else 1), g = 1 - D when G scales
// (else 1). With a constant G the deviator is already that of the intact material. The
// stress of a fully damaged particle is returned as it is.
SymmetricTensor intact_stress(const core::ParticleStore& s, std::size_t i,
                              bool scale_shear_modulus);
double largest_principal_value(const SymmetricTensor& t);

// Young's modulus E = 9 K G / (3 K + G) of particle i, with the bulk modulus from its
// (longitudinal) sound speed, K = rho c_L^2 - 4 G / 3.
double young_modulus(const core::ParticleStore& s, std::size_t i, double shear_modulus);

// One explicit step of crack growth d(D^(1/d))/dt = rate (a constant over the step; rate >= 0),
// with D capped by `cap` (<= 1) and never decreasing. Returns the time-step limit
//   dt <= damage_factor (D^(1/d) + 0.1) / rate
// (+inf for rate = 0): D^(1/d) may grow by a fraction of itself per step, and by at most
// 0.1 damage_factor from zero.
double grow_damage(double& D, double rate, double cap, int d, const DamageStep& step);

// The damage the coupling of section 13.5 acts with (the yield stress (1 - D) Y, the tension
// (1 - D) p, G (1 - D), the smoothing length (1 - 0.2 D)). The crack models (Grady-Kipp,
// Cagnoux-Glenn) relieve a particle as their cracks grow: D itself. Johnson-Cook failure is a
// failure indicator, D = sum Delta eps_p / eps_f, whose constants were fitted to the strain
// at fracture of specimens that carried their full load until then (Johnson & Cook 1985; as
// Abaqus's Johnson-Cook damage initiation): 0 until D reaches 1, then 1. A model says which with
// `static constexpr bool couples_at_failure` (damage_models.hpp).
double coupled_damage(bool couples_at_failure, double D);

} // namespace shard::material
