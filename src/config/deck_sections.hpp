#pragma once
// The readers of a deck's sections, one file per topic; deck.cpp calls them in order. Private to
// the deck loader.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "shard/config/config.hpp"
#include "shard/config/deck_reader.hpp"

namespace shard::config::detail {

constexpr auto open_end = Range::End::open;
constexpr auto closed_end = Range::End::closed;

// deck_run_sections.cpp
void read_run(DeckContext& deck, const TableReader& t, RunSection& run);
void read_sph(const TableReader& t, SphSection& sph);
void read_time(const TableReader& t, const RunSection& run, TimeSection& time);
void read_checkpoint_section(const TableReader& t, CheckpointSection& c);
void read_contact(const TableReader& t, ContactSection& c);
void read_parallel(const TableReader& t, ParallelSection& par);
void read_fragments(const TableReader& t, FragmentSection& f);
// The deck file name without directory and extension.
std::string default_basename(const std::string& deck_path);
void read_output(const TableReader& t, const std::string& deck_path, OutputSection& out);

// deck_materials.cpp
std::vector<Material> read_materials(const std::vector<TableReader>& tables);

// deck_bodies.cpp
std::vector<Body> read_bodies(const std::vector<TableReader>& tables,
                              const std::vector<Material>& materials);
std::vector<EnergyDeposit> read_deposits(const std::vector<TableReader>& tables);
std::vector<Boundary> read_boundaries(const std::vector<TableReader>& tables);
std::vector<Probe> read_probes(const std::vector<TableReader>& tables,
                               const std::vector<Body>& bodies);

// deck_text.cpp
// Rejects a non-ASCII character outside strings and comments, naming its line and column.
void check_ascii_outside_strings(std::string_view text, const std::string& path);
// The text with every non-ASCII character replaced by '?' (lines and columns kept).
std::string ascii_image(std::string_view text);
toml::table parse_toml(std::string_view text, const std::string& path);

// deck_overrides.cpp
// Applies `--set key.path=value` overrides to the parsed deck (config::parse_deck).
void apply_overrides(toml::table& root, std::span<const std::string> overrides,
                     const std::string& deck_path);

} // namespace shard::config::detail
