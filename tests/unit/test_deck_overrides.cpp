// The command line's --set key.path=value overrides (config::parse_deck): they replace a deck's
// value, add a key or a table the deck leaves out, index arrays of tables and arrays, take a
// bare word as a string, are validated like the deck's own keys with messages that name the
// override, and are kept in the Config, one per line in output files.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shard/config/deck.hpp"

namespace {

using namespace shard::config;

const std::string k_deck = R"([run]
title = "override"
end_time = 1.0

[[material]]
name = "steel"
density = 7850.0
eos = { type = "us-up", c0 = 4570.0, s = 1.49, gamma0 = 1.93 }

[[body]]
material = "steel"
shape = { type = "sphere", center = [0, 0, 0], radius = 1.0 }
spacing = 0.2
velocity = [1.0, 2.0, 3.0]

[[body]]
shape = { type = "box", min = [2, -1, -1], max = [3, 1, 1] }
material = "steel"
spacing = 0.2
)";

Config with(std::vector<std::string> overrides) {
  return parse_deck(k_deck, "deck.toml", overrides);
}

// The message of the error the overrides raise; fails the test if they are accepted.
std::string error_of(std::vector<std::string> overrides) {
  try {
    with(overrides);
  } catch (const DeckError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << overrides.front();
  return {};
}

} // namespace

TEST(DeckOverrides, ReplaceAddIndexAndKeepInOrder) {
  const Config c =
      with({"run.end_time=2.5e-6", "body.1.velocity=[0, 0, -300]", "body.0.velocity.2=-7",
            "sph.kernel=cubic-spline", "sph.h_over_dx=2", "run.end_time=3e-6"});
  EXPECT_EQ(c.run.end_time, 3e-6); // the later override wins
  EXPECT_EQ(c.bodies[1].velocity[2], -300.0);
  EXPECT_EQ(c.bodies[0].velocity[0], 1.0);
  EXPECT_EQ(c.bodies[0].velocity[2], -7.0);
  EXPECT_EQ(c.sph.kernel, KernelType::cubic_spline); // a bare word is a string
  EXPECT_EQ(c.sph.h_over_dx, 2.0);                   // [sph] is not in the deck: it is made
  EXPECT_EQ(c.deck_text, k_deck);                    // the deck is kept as written
  ASSERT_EQ(c.deck_overrides.size(), 6u);
  EXPECT_EQ(c.deck_overrides[1], "body.1.velocity=[0, 0, -300]");
  EXPECT_EQ(split_overrides(join_overrides(c.deck_overrides)), c.deck_overrides);
  EXPECT_EQ(join_overrides(c.deck_overrides).substr(0, 19), "run.end_time=2.5e-6");
  EXPECT_TRUE(split_overrides("").empty());
}

TEST(DeckOverrides, ErrorsNameTheOverride) {
  EXPECT_EQ(error_of({"run.end_time=-1"}),
            "deck.toml: --set run.end_time=-1: key 'end_time' in [run] must satisfy end_time > 0, "
            "got -1");
  EXPECT_EQ(error_of({"run.end_tme=1"}),
            "deck.toml: --set run.end_tme=1: unknown key 'end_tme' in [run]; did you mean "
            "'end_time'?");
  EXPECT_EQ(error_of({"run.end_time=soon"}),
            "deck.toml: --set run.end_time=soon: key 'end_time' in [run] must be a number, got "
            "string");
  EXPECT_EQ(error_of({"bodies.0.spacing=1"}).substr(0, 34), "deck.toml: --set bodies.0.spacing=");
  EXPECT_EQ(error_of({"body.2.spacing=1"}),
            "deck.toml: --set body.2.spacing=1: 'body' has 2 element(s), so no 2");
  EXPECT_EQ(error_of({"body.first.spacing=1"}),
            "deck.toml: --set body.first.spacing=1: 'body' is an array: index it by number, e.g. "
            "body.0");
  EXPECT_EQ(error_of({"run.title.x=1"}),
            "deck.toml: --set run.title.x=1: 'run.title' is a value, not a table");
  EXPECT_EQ(error_of({"run.end_time"}), "deck.toml: --set run.end_time: an override is "
                                        "key.path=value");
  EXPECT_EQ(error_of({"run..end_time=1"}),
            "deck.toml: --set run..end_time=1: empty key in 'run..end_time'");
  EXPECT_EQ(error_of({"run.title=a\nb"}).substr(0, 16), "deck.toml: --set");
  EXPECT_EQ(error_of({"body.1.material=lead"}).substr(0, 37),
            "deck.toml: --set body.1.material=lead");
}

TEST(DeckOverrides, TheDecksOwnErrorsKeepTheirLine) {
  try {
    parse_deck(k_deck + "\n[time]\ncfl = -1\n", "deck.toml",
               std::vector<std::string>{"run.end_time=2"});
    ADD_FAILURE() << "accepted";
  } catch (const DeckError& e) {
    EXPECT_EQ(e.where().line, 22);
    EXPECT_EQ(std::string(e.what()).substr(0, 13), "deck.toml:22:");
  }
}
