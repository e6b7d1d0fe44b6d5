#pragma once
// A strength model: the shear modulus and the von Mises flow stress of one particle from its
// state. Point-wise, no particle loops; chosen by the deck's [material.strength] `type`.
#include <memory>

#include "shard/material/strength/symmetric_tensor.hpp"

namespace shard::material {

struct StrengthState {
  double plastic_strain = 0.0; // equivalent plastic strain
  double strain_rate = 0.0;    // 1/s, equivalent strain rate sqrt(2/3 e':e') of the deviator e'
  double temperature = 0.0;    // K
  double damage = 0.0;         // 0 (intact) .. 1 (fully damaged)
  double pressure = 0.0;       // Pa, positive in compression (pressure-dependent surfaces)
  double cos_3theta = -1.0;    // Lode: (3 sqrt 3 / 2) J3 / J2^(3/2) of the trial deviator
};

// A model's own history variables of one particle, updated when a step is committed.
struct StrengthHistory {
  double& damage;
  double& compaction; // mu_max of a crushing equation of state
};

class StrengthModel {
public:
  virtual ~StrengthModel() = default;
  double shear_modulus() const { return shear_modulus_; }
  // The undamaged flow stress, Pa: +inf for an elastic material, 0 once molten.
  virtual double flow_stress(const StrengthState& state) const = 0;
  // Whether the flow stress depends on the temperature.
  virtual bool has_temperature() const { return false; }
  // The temperature from u_thermal (J/kg), the specific internal energy above the reference
  // isentrope (eos/reference_isentrope.hpp); models without a thermal part return 0.
  virtual double temperature(double u_thermal) const;
  // The damage hook: the yield stress falls linearly to zero as the damage D goes to 1,
  // Y = (1 - D) flow_stress (seed 000, SPHINX coupling). Models whose surface has its own
  // damage dependence override it.
  virtual double yield_stress(const StrengthState& state) const;
  // Whether the surface keeps a strength at D = 1 (the friction of a crushed material): then a
  // fully damaged particle's deviator still follows Hooke's law and returns onto that surface;
  // otherwise it is zero.
  virtual bool has_residual_strength() const { return false; }
  // Whether the surface depends on the pressure and the Lode angle (then the caller fills
  // StrengthState::pressure and cos_3theta).
  virtual bool invariant_dependent() const { return false; }
  // At the end of a step: the model's history from the committed plastic increment dep (the
  // state after the return, density rho); nothing for most models.
  virtual void commit_history(StrengthHistory /*history*/, const StrengthState& /*state*/,
                              double /*rho*/, double /*dep*/) const {}

protected:
  explicit StrengthModel(double shear_modulus) : shear_modulus_(shear_modulus) {}

private:
  double shear_modulus_;
};

// The objective (Jaumann) rate of the deviatoric stress for Hooke's law in rate form
// (Libersky & Petschek 1991; Gray, Monaghan & Swift 2001, eq. 3):
//   dS/dt = 2G (e - tr(e)/3 I) + W S - S W,   e = (L + L^T)/2,  W = (L - L^T)/2.
SymmetricTensor jaumann_stress_rate(const SymmetricTensor& S, const VelocityGradient& L, double G);

// Radial return (Wilkins 1964) onto the von Mises surface sqrt(3 J2) = Y: if the trial
// deviator lies outside, it is scaled by Y / sqrt(3 J2). Returns the equivalent plastic strain
// increment (sqrt(3 J2) - Y) / (3 G), zero for an elastic state.
double radial_return(SymmetricTensor& S, double yield_stress, double shear_modulus);

// The equivalent strain rate sqrt(2/3 e':e') of the deviatoric part of a strain rate.
double equivalent_strain_rate(const SymmetricTensor& strain_rate);

// nullptr for a hydrodynamic material.
} // namespace shard::material
