#pragma once
// The validated run configuration: what a deck means, in SI units, after every key has been
// checked. The solver reads only this struct, never the TOML tree.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "shard/material/damage/damage_models.hpp"
#include "shard/material/eos/eos_models.hpp"
#include "shard/material/strength/strength_models.hpp"

namespace shard::config {

using Vec3 = std::array<double, 3>; // unused trailing components are zero
using material::CagnouxGlennParameters;
using material::DamageParameters;
using material::EosParameters;
using material::FlawSeeding;
using material::GradyKippParameters;
using material::JohnsonCookFailureParameters;
using material::Separation;
using material::StrengthParameters;

// two_d_cylindrical: axisymmetric, coordinates (r, z) with r >= 0 the distance from the axis.
enum class Geometry { one_d, two_d, two_d_cylindrical, three_d };
enum class KernelType { cubic_spline, wendland_c2, wendland_c4 };
enum class DensityMethod { summation, continuity };
enum class Lattice { cubic, hcp };
enum class ShapeType { segment, rectangle, disk, annulus, box, sphere, cylinder, plate };
enum class BoundaryType { reflecting, periodic, wall, clamped };

int dimension(Geometry g);
bool cylindrical(Geometry g);

// A place in the deck, for error messages that name file:line:col.
struct SourcePosition {
  int line = 0;
  int column = 0;
};

struct RunSection {
  std::string title;
  Geometry geometry = Geometry::three_d;
  double end_time = 0.0;       // s, required, > 0
  std::int64_t max_steps = -1; // -1: no limit
  std::uint64_t seed = 1;      // lattice jitter (and later flaws) depend on (seed, particle id)
};

struct ArtificialViscosity {
  double alpha = 1.0; // Monaghan-Gingold linear coefficient
  double beta = 2.0;  // quadratic (von Neumann-Richtmyer) coefficient
  bool balsara = false;
  double epsilon = 0.01; // eta^2 = epsilon h^2 regularisation of the pair viscosity
  // Act on the velocities reconstructed to the pair midpoint with a limited linear
  // extrapolation (hydro/velocity_reconstruction.hpp) instead of on v_ij itself.
  bool limited_reconstruction = false;
};

struct SphSection {
  KernelType kernel = KernelType::cubic_spline;
  double h_over_dx = 1.3; // smoothing length over particle spacing, h = eta (m/rho)^(1/d)
  DensityMethod density = DensityMethod::summation;
  ArtificialViscosity viscosity;
  double xsph = 0.0;                // XSPH epsilon, 0 disables
  bool gradient_correction = false; // renormalised kernel gradients in the stress terms
  // Axisymmetric geometry: return the energy that the pairs with axis ghosts create to the
  // internal energy next to the axis (theory manual, section 12).
  bool axis_energy_correction = true;
  // Particles faster than this become inert free-flyers (LS-DYNA's VMAX); +inf: never.
  double max_velocity = std::numeric_limits<double>::infinity(); // m/s
  // Particles leaving this box become inert free-flyers (Abaqus's SPH "domain").
  std::optional<std::array<Vec3, 2>> active_box; // min, max corners, m
};

struct TimeSection {
  double cfl = 0.3;           // Courant number, 0 < cfl < 1
  double force_factor = 0.25; // dt <= force_factor sqrt(h/|a|)
  double max_growth = 1.1;    // dt_{n+1} <= max_growth dt_n
  double dt_initial = 0.0;    // s, 0: from the limits
  double dt_min = 0.0;        // s, 0: no floor check
  // dt <= damage_factor (D^(1/d) + 0.1) / |d D^(1/d)/dt| where damage grows.
  double damage_factor = 0.5;
};

struct OutputSection {
  std::string dir = "out";
  std::string basename;              // default: the deck file's stem
  double every = 0.0;                // s between dumps, 0: first and last only
  std::vector<std::string> fields;   // empty: all registered fields
  std::int64_t progress_every = 100; // steps between progress lines
  double progress_seconds = 10.0;    // or seconds of wall clock, whichever first
};

struct ParallelSection {
  // Repartition when the work of the most loaded rank exceeds the mean by this fraction.
  double rebalance_threshold = 0.1;
};

// Monaghan (2000) / Gray, Monaghan & Swift (2001) artificial stress against the tensile
// instability; epsilon = 0 disables it.
struct ArtificialStressParameters {
  double epsilon = 0.0;  // fraction of the tensile principal stress, 0 <= epsilon < 1
  double exponent = 4.0; // n of f_ij^n, f_ij = W(r_ij)/W(dx), > 0
};

struct Material {
  std::string name;
  double density = 0.0; // kg/m^3, reference density, > 0
  EosParameters eos;
  StrengthParameters strength;
  ArtificialStressParameters artificial_stress;
  DamageParameters damage;
  SourcePosition where;
};

struct RadialVelocity {
  Vec3 center{0, 0, 0};
  double speed = 0.0; // m/s, velocity = speed * (x - center)/|x - center|; negative inwards
};

// A homologous velocity field added to the body's velocity: v += rate (x - center).
struct Expansion {
  Vec3 center{0, 0, 0};
  double rate = 0.0; // 1/s, negative for compression
};

struct Shape {
  ShapeType type = ShapeType::box;
  // segment, rectangle, box: min/max corners.
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  // disk, annulus, sphere: center, radius (annulus: inner_radius < radius).
  // cylinder: center is the centre of the base, axis the unit axis, length along it; with
  // hemispherical_nose the last `radius` of the length is a hemisphere (a round-nosed
  // projectile, its nose towards +axis).
  // plate: a box given by its centre, its thickness along `axis` and lateral `width`.
  Vec3 center{0, 0, 0};
  double radius = 0.0;
  double inner_radius = 0.0;
  Vec3 axis{0, 0, 1};
  double length = 0.0;
  double thickness = 0.0;
  std::array<double, 2> width{0, 0};
  bool hemispherical_nose = false;
};

struct Body {
  std::string material; // name of a [[material]]
  int material_index = -1;
  Shape shape;
  // Optional second shape: only the lattice sites of `shape` that also lie inside it are kept
  // (the intersection, e.g. a box lattice cut to a quarter sphere at two symmetry planes).
  std::optional<Shape> within;
  double spacing = 0.0; // m, lattice spacing, > 0
  Lattice lattice = Lattice::cubic;
  Vec3 velocity{0, 0, 0};
  std::optional<RadialVelocity> radial_velocity;
  std::optional<Expansion> expansion;
  double internal_energy = 0.0;  // J/kg
  std::optional<double> density; // kg/m^3, overrides the material density for this body
  double jitter = 0.0;           // fraction of spacing, 0 <= jitter < 0.5
  SourcePosition where;
};

// Energy added at t = 0 to the particles within `radius` of `center`, shared in proportion to
// mass (the Sedov point blast). If no particle lies inside, the nearest particle takes it all.
struct EnergyDeposit {
  Vec3 center{0, 0, 0};
  double radius = 0.0; // m, >= 0
  double energy = 0.0; // J (per unit length in 2D, per unit area in 1D), > 0
};

struct Boundary {
  BoundaryType type = BoundaryType::reflecting;
  // reflecting (symmetry) and wall: a plane through `point` with unit `normal` pointing into
  // the material.
  Vec3 point{0, 0, 0};
  Vec3 normal{1, 0, 0};
  double friction = 0.0; // wall: Coulomb friction coefficient, >= 0
  // clamped: the particles inside the box [min_corner, max_corner] at setup move with
  // `velocity` for the whole run.
  Vec3 min_corner{0, 0, 0};
  Vec3 max_corner{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  // periodic: the axis (0, 1, 2) and its extent [min, max).
  int axis = 0;
  double min = 0.0;
  double max = 0.0;
  SourcePosition where;
};

// Contact between bodies (deck section [contact]). `penalty`: pairs of particles of different
// bodies do not interact through the SPH sums but through a penalty force when closer than
// their mean spacing, with Coulomb friction. `no-tension`: they interact through the SPH sums
// while the pair is in compression (p_i + p_j >= 0) and not at all in tension, so that the
// interface transmits the shock as the material does and opens where it is pulled apart.
enum class ContactMethod { penalty, no_tension };
struct ContactSection {
  bool enabled = false; // the section is present
  ContactMethod method = ContactMethod::penalty;
  double stiffness = 1.0; // kappa of the penalty, > 0
  double friction = 0.0;  // Coulomb coefficient, >= 0
};

// Checkpoints (deck section [checkpoint]): restart files written during the run.
struct CheckpointSection {
  std::int64_t every_steps = 0; // 0: not by step count
  double every_minutes = 0.0;   // wall-clock minutes, 0: not by time
  int keep = 2;                 // how many of the newest checkpoints to keep, >= 1
  std::string dir;              // default: <output dir>/checkpoints
};

// Fragments (deck section [fragments]): the connected groups of particles joined by intact bonds,
// found at the end of every run that has damage or this section, and optionally at every dump.
struct FragmentSection {
  bool enabled = false;          // the section is present
  double link_factor = 1.0;      // bond length over the pair's mean smoothing length, > 0
  double damage_threshold = 1.0; // particles with D >= this have no bonds, in (0, 1]
  bool at_dumps = false;         // also a table at every dump
};

// A free-surface velocity probe (deck section [[probe]]), the VISAR or PDV spot of an
// experiment: a Lagrangian set of particles chosen at t = 0 whose mass-weighted mean velocity
// along `direction` the run records (analysis/free_surface_probe.hpp).
struct Probe {
  std::string name;             // unique; letters, digits, '-' and '_' (it names the files)
  Vec3 point{0, 0, 0};          // m, in the run's geometry ((r, z) in r-z)
  Vec3 direction{0, 0, 1};      // unit vector of the measured velocity component
  std::optional<double> radius; // m, > 0: the particles within it at t = 0; absent: the nearest
  std::optional<int> body;      // index into [[body]]: only that body's particles; absent: any
  double every = 0.0;           // s between samples, 0: every step
  bool pullback = true;         // analyse the record as a free surface's (false: a record only)
  SourcePosition where;
};

struct Config {
  std::string deck_path;
  std::string deck_text; // stored verbatim in every output file
  // The command line's --set overrides applied to it, "key.path=value" each, in order (stored
  // with the deck in every output file and checkpoint).
  std::vector<std::string> deck_overrides;
  RunSection run;
  SphSection sph;
  TimeSection time;
  OutputSection output;
  ParallelSection parallel;
  ContactSection contact;
  CheckpointSection checkpoint;
  FragmentSection fragments;
  std::vector<Material> materials;
  std::vector<Body> bodies;
  std::vector<EnergyDeposit> deposits;
  std::vector<Boundary> boundaries;
  std::vector<Probe> probes;
};

// Whether the run needs the stress-tensor form of the equations: a material with strength or
// artificial stress, or the kernel-gradient correction.
bool solid_mechanics(const Config& cfg);
// Whether any material has a damage model.
bool damage_models(const Config& cfg);
// Whether the run reports fragments: a [fragments] section or a damage model.
bool reports_fragments(const Config& cfg);
// Whether any material has the AFC equation of state (its particles carry mu_max).
bool compaction(const Config& cfg);

} // namespace shard::config
