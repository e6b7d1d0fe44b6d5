#pragma once
// Flaws of the Grady-Kipp damage model and the onset thresholds of Cagnoux-Glenn, drawn at setup
// (theory manual, section 13.1).
//
// SPHSF (seed 000; Shard's default): a particle of volume V holds N ~ Poisson(nbar V) flaws
// whose activation strains are independent Weibull deviates,
//   F(eps) = 1 - exp(-(eps/eps0)^m),   eps0 = (nbar / k)^(1/m),
// so that the density of flaws active at strain eps, nbar F(eps), is Benz & Asphaug's
// n(eps) = k eps^m wherever eps << eps0. The weakest max_flaws are kept, drawn directly as the
// lowest order statistics of the N deviates: with E_j unit exponential deviates,
//   (eps_(j)/eps0)^m = sum_{i<=j} E_i / (N - i + 1)       (Renyi's representation),
// so a particle with 10^12 flaws costs no more than one with ten. The draws depend only on
// (run seed, global id): the same flaws on any rank count, in any order, after a restart.
//
// Benz-Asphaug (Benz & Asphaug 1995, section 3.3; for comparison): the j-th flaw of a material of
// total volume V_t has the activation strain eps_j = (j / (k V_t))^(1/m) and goes to a
// particle drawn at random; flaws are assigned until every particle has one (about
// N ln N flaws for N particles). The first max_flaws a particle gets are its weakest.
#include <cstdint>
#include <span>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"

namespace shard::material {

// eps0 of the SPHSF Weibull distribution.
double sphsf_weibull_scale(const GradyKippParameters& g);

// One particle's SPHSF flaws: writes the weakest min(N, strains.size()) activation strains in
// ascending order to `strains` (the rest are zero) and returns N, the number of flaws drawn for
// the volume (m^3). For nbar V > 10^9 the Poisson count is drawn as a rounded normal deviate.
double sphsf_flaws(const GradyKippParameters& g, double volume, std::uint64_t key,
                   std::span<double> strains);

// Benz-Asphaug flaws for the particles of one material, given their volumes (m^3) in a fixed
// order: `strains` gets max_flaws strains per particle (ascending, zero-padded), `counts` the
// number of flaws each particle received.
void benz_asphaug_flaws(const GradyKippParameters& g, std::span<const double> volumes,
                        std::uint64_t key, std::vector<double>& strains,
                        std::vector<double>& counts);

// Draw the flaws and onset thresholds of every particle of the store. Needs all particles of the
// problem in the store (as after setup, before the domain decomposition): Benz-Asphaug seeding
// is a global draw in the order of the global ids.
void seed_damage(const config::Config& cfg, core::ParticleStore& s);

} // namespace shard::material
