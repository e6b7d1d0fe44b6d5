#pragma once
// An equation of state: pressure and sound speed of one particle from its density and specific
// internal energy. Point-wise, no particle loops; the models a deck can choose are listed in
// eos_models.hpp.
#include <memory>

namespace shard::material {

struct EosState {
  double p;  // Pa
  double cs; // m/s, adiabatic sound speed
};

class EquationOfState {
public:
  virtual ~EquationOfState() = default;
  virtual EosState evaluate(double rho, double u) const = 0;
  // History-dependent models (the AFC crushing law) also take mu_max, the largest compression
  // rho / rho0 - 1 the particle has reached (the store's `compaction`).
  virtual bool has_compaction() const { return false; }
  virtual EosState evaluate_compacted(double rho, double u, double /*mu_max*/) const {
    return evaluate(rho, u);
  }
};

// The pressure p(rho, u) and its partial derivatives (dp/drho)_u and (dp/du)_rho.
struct PressureDerivatives {
  double p;       // Pa
  double dp_drho; // m^2/s^2
  double dp_du;   // kg/m^3
};

// An equation of state given analytically with its derivatives, as the solid models are. The
// sound speed follows from c^2 = (dp/drho)_u + (p/rho^2) (dp/du)_rho (the isentropic derivative,
// du = p/rho^2 drho), evaluated before the tension cut-off p = max(p, p_min). Where c^2 falls
// below (cs_floor)^2 (a state inside the spinodal, under strong tension) it is floored there so
// that the sound speed stays real.
class AnalyticEquationOfState : public EquationOfState {
public:
  EosState evaluate(double rho, double u) const final;
  virtual PressureDerivatives pressure(double rho, double u) const = 0;
  double p_min() const { return p_min_; }

protected:
  AnalyticEquationOfState(double p_min, double cs_floor);

private:
  double p_min_;
  double cs_floor_;
};

} // namespace shard::material
