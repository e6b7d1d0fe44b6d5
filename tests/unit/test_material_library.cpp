// The material library in inputs/materials: every file must load into a deck as documented in
// inputs/materials/README.md, give a solid equation of state that is unstressed at the reference
// state, a strength model with a plausible flow stress, and cite its sources. The 4340 steel
// constants are checked against seed paper 002, Table 2.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/config/deck.hpp"
#include "shard/material/eos/equation_of_state.hpp"
#include "shard/material/strength/strength_model.hpp"

using namespace shard;

namespace {

std::filesystem::path library_dir() {
  return std::filesystem::path(SHARD_SOURCE_DIR) / "inputs" / "materials";
}

std::vector<std::filesystem::path> library_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(library_dir())) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

bool is_comment_line(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first != std::string::npos && line[first] == '#';
}

// The value of the file's `name = "..."` line (the [[material]] name).
std::optional<std::string> material_name(const std::string& text) {
  static const std::regex name_line(R"re(^\s*name\s*=\s*"([^"]+)")re");
  for (const auto& line : lines_of(text)) {
    std::smatch match;
    if (std::regex_search(line, match, name_line)) {
      return match[1].str();
    }
  }
  return std::nullopt;
}

// A 1d deck holding the library file's [[material]] and one body made of it.
std::string deck_with(const std::string& material_text, const std::string& name) {
  return "[run]\n"
         "title = \"material library check\"\n"
         "geometry = \"1d\"\n"
         "end_time = 1e-6\n"
         "\n" +
         material_text +
         "\n"
         "[[body]]\n"
         "material = \"" +
         name +
         "\"\n"
         "shape = { type = \"segment\", min = [0.0], max = [0.01] }\n"
         "spacing = 1.0e-4\n";
}

config::Config load_library_file(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  const auto name = material_name(text);
  if (!name) {
    ADD_FAILURE() << path << " has no `name = \"...\"` line";
    return {};
  }
  return config::parse_deck(deck_with(text, *name), path.string());
}

double reference_wave_speed(const config::EosParameters& eos) {
  if (const auto* afc = std::get_if<material::AfcEosParameters>(&eos.model))
    return std::sqrt(afc->p_crush / afc->mu_crush / eos.rho0); // the elastic bulk wave speed
  return material::bulk_sound_speed(eos).value_or(0.0);
}

} // namespace

TEST(MaterialLibrary, HasAtLeastSixFiles) {
  ASSERT_TRUE(std::filesystem::is_directory(library_dir())) << library_dir();
  EXPECT_GE(library_files().size(), 6u);
}

TEST(MaterialLibrary, EveryFileLoadsAsOneSolidMaterial) {
  const auto files = library_files();
  ASSERT_GE(files.size(), 6u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = read_text(path);
    const auto name = material_name(text);
    ASSERT_TRUE(name.has_value()) << "no `name = \"...\"` line";

    config::Config c;
    try {
      c = config::parse_deck(deck_with(text, *name), path.string());
    } catch (const config::DeckError& e) {
      ADD_FAILURE() << "deck rejected: " << e.what();
      continue;
    }
    ASSERT_EQ(c.materials.size(), 1u);
    const config::Material& m = c.materials.front();
    EXPECT_EQ(m.name, *name);
    EXPECT_GT(m.density, 0.0);
    EXPECT_TRUE(std::holds_alternative<material::MieGruneisenParameters>(m.eos.model) ||
                std::holds_alternative<material::UsUpParameters>(m.eos.model) ||
                std::holds_alternative<material::AfcEosParameters>(m.eos.model))
        << "the EOS must be \"mie-gruneisen\", \"us-up\" or \"afc\"";
    EXPECT_EQ(m.eos.rho0, m.density);
  }
}

TEST(MaterialLibrary, EquationOfStateIsUnstressedAtTheReferenceState) {
  for (const auto& path : library_files()) {
    SCOPED_TRACE(path.filename().string());
    const config::Config c = load_library_file(path);
    ASSERT_EQ(c.materials.size(), 1u);
    const config::EosParameters& eos = c.materials.front().eos;
    const double rho0 = eos.rho0;
    const double c0 = reference_wave_speed(eos);
    ASSERT_GT(c0, 0.0);

    const auto model = material::make_equation_of_state(eos);
    ASSERT_NE(model, nullptr);
    const material::EosState state = model->evaluate(rho0, 0.0);
    EXPECT_NEAR(state.p, 0.0, 1e-6 * rho0 * c0 * c0);
    EXPECT_GT(state.cs, 0.0);
  }
}

TEST(MaterialLibrary, StrengthModelHasAPlausibleFlowStress) {
  for (const auto& path : library_files()) {
    SCOPED_TRACE(path.filename().string());
    const config::Config c = load_library_file(path);
    ASSERT_EQ(c.materials.size(), 1u);
    const config::StrengthParameters& strength = c.materials.front().strength;
    if (!material::has_strength(strength)) {
      continue;
    }
    const auto model = material::make_strength_model(strength);
    ASSERT_NE(model, nullptr);
    EXPECT_GT(model->shear_modulus(), 0.0);

    material::StrengthState state;
    state.plastic_strain = 0.0;
    state.strain_rate = 0.0;
    state.temperature = 294.0;
    state.damage = 0.0;
    const double y = model->flow_stress(state);
    EXPECT_GT(y, 0.0);
    EXPECT_LT(y, 5e9);
  }
}

TEST(MaterialLibrary, EveryFileCitesItsSources) {
  static const std::regex year(R"(\b(19|20)[0-9]{2}\b)");
  static const std::regex number(R"(=\s*[-+]?[0-9])");
  for (const auto& path : library_files()) {
    SCOPED_TRACE(path.filename().string());
    const auto lines = lines_of(read_text(path));

    const bool cites_a_year = std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
      return is_comment_line(l) && std::regex_search(l, year);
    });
    EXPECT_TRUE(cites_a_year) << "no '#' comment line names a year (19xx or 20xx)";

    // Every numeric value carries a comment on its line or on one of the two lines above.
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      if (is_comment_line(line) || !std::regex_search(line, number)) {
        continue;
      }
      bool commented = line.find('#') != std::string::npos;
      for (std::size_t back = 1; back <= 2 && back <= i && !commented; ++back) {
        commented = is_comment_line(lines[i - back]);
      }
      EXPECT_TRUE(commented) << "line " << i + 1 << " has a number but no comment: " << line;
    }
  }
}

TEST(MaterialLibrary, Steel4340MatchesSeed002Table2) {
  std::optional<std::filesystem::path> steel;
  for (const auto& path : library_files()) {
    if (material_name(read_text(path)) == std::optional<std::string>("steel-4340")) {
      steel = path;
    }
  }
  ASSERT_TRUE(steel.has_value()) << "no library file defines the material \"steel-4340\"";

  const config::Config c = load_library_file(*steel);
  ASSERT_EQ(c.materials.size(), 1u);
  const config::StrengthParameters& strength = c.materials.front().strength;
  ASSERT_TRUE(std::holds_alternative<material::JohnsonCookParameters>(strength.model));
  const auto& jc = std::get<material::JohnsonCookParameters>(strength.model);
  EXPECT_EQ(jc.A, 792e6);
  EXPECT_EQ(jc.B, 510e6);
  EXPECT_EQ(jc.n, 0.26);
  EXPECT_EQ(jc.C, 0.014);
  EXPECT_EQ(jc.m, 1.03);
  // The Johnson-Cook failure constants of the same table, with its reference strain rate.
  const config::DamageParameters& damage = c.materials.front().damage;
  ASSERT_TRUE(std::holds_alternative<material::JohnsonCookFailureParameters>(damage.model));
  const auto& failure = std::get<material::JohnsonCookFailureParameters>(damage.model);
  EXPECT_EQ(failure.D1, 0.05);
  EXPECT_EQ(failure.D2, 3.44);
  EXPECT_EQ(failure.D3, -2.12);
  EXPECT_EQ(failure.D4, 0.002);
  EXPECT_EQ(failure.D5, 0.61);
  EXPECT_EQ(failure.reference_strain_rate, 0.002);
}
