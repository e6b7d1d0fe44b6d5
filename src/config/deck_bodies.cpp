// The geometry of a deck: [[body]] and its shapes, [[energy_deposit]], [[boundary]] and
// [[probe]].
#include "shard/config/deck.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "deck_sections.hpp"

namespace shard::config::detail {

// ---------------------------------------------------------------------------------------------
// [[body]] shapes

namespace {

struct ShapeSpec {
  std::string_view name;
  ShapeType type;
  int dim;
  std::vector<std::string_view> keys;
};

const std::array<ShapeSpec, 8>& shape_specs() {
  static const std::array<ShapeSpec, 8> specs{{
      {"segment", ShapeType::segment, 1, {"type", "min", "max"}},
      {"rectangle", ShapeType::rectangle, 2, {"type", "min", "max"}},
      {"disk", ShapeType::disk, 2, {"type", "center", "radius"}},
      {"annulus", ShapeType::annulus, 2, {"type", "center", "inner_radius", "radius"}},
      {"box", ShapeType::box, 3, {"type", "min", "max"}},
      {"sphere", ShapeType::sphere, 3, {"type", "center", "radius"}},
      {"cylinder", ShapeType::cylinder, 3, {"type", "center", "axis", "radius", "length", "nose"}},
      {"plate", ShapeType::plate, 3, {"type", "center", "axis", "thickness", "width"}},
  }};
  return specs;
}

std::vector<std::string_view> shape_names(int dim) {
  std::vector<std::string_view> names;
  for (const auto& spec : shape_specs()) {
    if (dim == 0 || spec.dim == dim) {
      names.push_back(spec.name);
    }
  }
  return names;
}

void read_corners(const TableReader& t, Shape& shape) {
  shape.min = t.required_position("min");
  shape.max = t.required_position("max");
  constexpr std::array<char, 3> axis_names{'x', 'y', 'z'};
  for (int i = 0; i < t.deck().dim(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(shape.min[k] < shape.max[k])) {
      t.fail(*t.find("max"), t.key_in("max") + " must exceed 'min' in every component, but along " +
                                 axis_names[k] + " min = " + detail::format_number(shape.min[k]) +
                                 " and max = " + detail::format_number(shape.max[k]));
    }
  }
}

Shape read_shape(const TableReader& t) {
  const toml::node* type_node = t.find("type");
  if (type_node == nullptr) {
    std::vector<std::string_view> all_keys;
    for (const auto& spec : shape_specs()) {
      for (const auto key : spec.keys) {
        if (std::find(all_keys.begin(), all_keys.end(), key) == all_keys.end()) {
          all_keys.push_back(key);
        }
      }
    }
    t.allow_only(all_keys);
    t.fail_missing("type");
  }
  const int dim = t.deck().dim();
  const auto allowed = shape_names(dim);
  const std::string geometry = t.deck().geometry_name();
  const auto* type_string = type_node->as_string();
  if (type_string == nullptr) {
    t.fail(*type_node, t.key_in("type") + " must be a string, one of " + join_quoted(allowed, '"') +
                           ", got " + std::string(type_name(*type_node)));
  }
  const std::string_view type = type_string->get();
  const ShapeSpec* spec = nullptr;
  for (const auto& s : shape_specs()) {
    if (s.name == type) {
      spec = &s;
    }
  }
  if (spec == nullptr) {
    std::string message = t.key_in("type") + " must be one of " + join_quoted(allowed, '"') +
                          " in " + geometry + ", got " + toml_string(type);
    if (const auto suggestion = nearest(type, shape_names(0))) {
      message += "; did you mean \"" + std::string(*suggestion) + "\"?";
    }
    t.fail(*type_node, message);
  }
  if (spec->dim != dim) {
    t.fail(*type_node, "shape type " + toml_string(type) + " in " + t.name() +
                           " is not available in " + geometry + " (it is a " +
                           std::to_string(spec->dim) + "d shape); the " + geometry +
                           " shape types are " + join_quoted(allowed, '"'));
  }
  t.allow_only(spec->keys);

  Shape shape;
  shape.type = spec->type;
  switch (spec->type) {
  case ShapeType::segment:
  case ShapeType::rectangle:
  case ShapeType::box:
    read_corners(t, shape);
    break;
  case ShapeType::disk:
  case ShapeType::sphere:
    shape.center = t.required_position("center");
    shape.radius = t.required_number("radius", greater_than(0.0));
    break;
  case ShapeType::annulus:
    shape.center = t.required_position("center");
    shape.inner_radius = t.required_number("inner_radius", at_least(0.0));
    shape.radius = t.required_number("radius", greater_than(0.0));
    if (!(shape.inner_radius < shape.radius)) {
      t.fail(*t.find("inner_radius"),
             "key 'inner_radius' in " + t.name() +
                 " must be less than radius = " + detail::format_number(shape.radius) + ", got " +
                 detail::format_number(shape.inner_radius));
    }
    break;
  case ShapeType::cylinder:
    shape.center = t.required_position("center");
    shape.axis = t.direction("axis").value_or(shape.axis);
    shape.radius = t.required_number("radius", greater_than(0.0));
    shape.length = t.required_number("length", greater_than(0.0));
    shape.hemispherical_nose =
        t.choice<bool>("nose", {{"flat", false}, {"hemispherical", true}}).value_or(false);
    if (shape.hemispherical_nose && !(shape.length >= shape.radius)) {
      t.fail(*t.find("length"), "key 'length' in " + t.name() +
                                    " of a cylinder with a hemispherical nose must be at least "
                                    "its radius = " +
                                    detail::format_number(shape.radius) + ", got " +
                                    detail::format_number(shape.length));
    }
    break;
  case ShapeType::plate: {
    shape.center = t.required_position("center");
    shape.axis = t.direction("axis").value_or(shape.axis);
    // Plates are axis-aligned boxes: the axis must be one of x, y, z (either sign).
    if (std::count(shape.axis.begin(), shape.axis.end(), 0.0) != 2) {
      t.fail(*t.find("axis"), t.key_in("axis") +
                                  " of a plate must point along x, y or z (e.g. [0, 0, 1]); "
                                  "use a box for other orientations");
    }
    shape.thickness = t.required_number("thickness", greater_than(0.0));
    t.require("width");
    const Vec3 width = *t.vector("width", 2, false);
    for (std::size_t i = 0; i < 2; ++i) {
      if (!(width[i] > 0.0)) {
        t.fail(*t.find("width")->as_array()->get(i),
               "component " + std::to_string(i + 1) + " of key 'width' in " + t.name() +
                   " must be > 0, got " + detail::format_number(width[i]));
      }
    }
    shape.width = {width[0], width[1]};
    break;
  }
  }
  return shape;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// [[body]]

std::vector<Body> read_bodies(const std::vector<TableReader>& tables,
                              const std::vector<Material>& materials) {
  std::vector<Body> bodies;
  for (const auto& t : tables) {
    t.allow_only({"material", "shape", "within", "spacing", "lattice", "velocity",
                  "radial_velocity", "expansion", "internal_energy", "density", "jitter"});
    Body b;
    b.where = t.where();
    b.material = t.required_string("material");
    for (std::size_t i = 0; i < materials.size(); ++i) {
      if (materials[i].name == b.material) {
        b.material_index = static_cast<int>(i);
      }
    }
    if (b.material_index < 0) {
      std::vector<std::string_view> names;
      for (const auto& m : materials) {
        names.push_back(m.name);
      }
      std::string message = "key 'material' in [[body]] names an undefined material " +
                            toml_string(b.material) + " (defined: " + join_quoted(names, '"') + ")";
      if (const auto suggestion = nearest(b.material, names)) {
        message += "; did you mean \"" + std::string(*suggestion) + "\"?";
      }
      t.fail(*t.find("material"), message);
    }
    b.shape = read_shape(t.required_subtable("shape"));
    if (const auto within = t.subtable("within"))
      b.within = read_shape(*within);
    b.spacing = t.required_number("spacing", greater_than(0.0));
    b.lattice = t.choice<Lattice>("lattice", {{"cubic", Lattice::cubic}, {"hcp", Lattice::hcp}})
                    .value_or(b.lattice);
    if (b.lattice == Lattice::hcp && t.deck().dim() == 1) {
      t.fail(*t.find("lattice"),
             "key 'lattice' in [[body]]: \"hcp\" needs geometry \"2d\" or \"3d\"; use \"cubic\" "
             "in 1d");
    }
    b.velocity = t.position("velocity").value_or(b.velocity);
    if (const auto rv = t.subtable("radial_velocity")) {
      if (t.has("velocity")) {
        t.fail(*t.find("radial_velocity"),
               "keys 'velocity' and 'radial_velocity' in [[body]] are mutually exclusive");
      }
      rv->allow_only({"center", "speed"});
      RadialVelocity radial;
      radial.center = rv->required_position("center");
      radial.speed = rv->required_number("speed");
      b.radial_velocity = radial;
    }
    if (const auto ex = t.subtable("expansion")) {
      if (t.has("radial_velocity")) {
        t.fail(*t.find("expansion"),
               "keys 'expansion' and 'radial_velocity' in [[body]] are mutually exclusive");
      }
      ex->allow_only({"center", "rate"});
      Expansion expansion;
      expansion.center = ex->required_position("center");
      expansion.rate = ex->required_number("rate");
      b.expansion = expansion;
    }
    b.internal_energy = t.number_or("internal_energy", b.internal_energy, at_least(0.0));
    b.density = t.number("density", greater_than(0.0));
    b.jitter = t.number_or("jitter", b.jitter, interval(0.0, closed_end, 0.5, open_end));
    bodies.push_back(std::move(b));
  }
  return bodies;
}

// ---------------------------------------------------------------------------------------------
// [[energy_deposit]]

std::vector<EnergyDeposit> read_deposits(const std::vector<TableReader>& tables) {
  std::vector<EnergyDeposit> deposits;
  for (const auto& t : tables) {
    t.allow_only({"center", "radius", "energy"});
    EnergyDeposit d;
    d.center = t.required_position("center");
    d.radius = t.number_or("radius", d.radius, at_least(0.0));
    d.energy = t.required_number("energy", greater_than(0.0));
    deposits.push_back(d);
  }
  return deposits;
}

// ---------------------------------------------------------------------------------------------
// [[boundary]]

std::vector<Boundary> read_boundaries(const std::vector<TableReader>& tables) {
  std::vector<Boundary> boundaries;
  std::array<int, 3> periodic_line{0, 0, 0}; // line of the periodic boundary on each axis
  for (const auto& t : tables) {
    Boundary b;
    b.where = t.where();
    if (!t.has("type")) {
      t.allow_only({"type", "point", "normal", "axis", "min", "max", "friction", "velocity"});
      t.fail_missing("type");
    }
    b.type = *t.choice<BoundaryType>("type", {{"reflecting", BoundaryType::reflecting},
                                              {"symmetry", BoundaryType::reflecting},
                                              {"wall", BoundaryType::wall},
                                              {"clamped", BoundaryType::clamped},
                                              {"periodic", BoundaryType::periodic}});
    switch (b.type) {
    case BoundaryType::reflecting:
    case BoundaryType::wall:
      if (b.type == BoundaryType::wall) {
        t.allow_only({"type", "point", "normal", "friction"});
        b.friction = t.number_or("friction", b.friction, at_least(0.0));
      } else {
        t.allow_only({"type", "point", "normal"});
      }
      b.point = t.required_position("point");
      t.require("normal");
      b.normal = *t.direction("normal");
      break;
    case BoundaryType::clamped:
      t.allow_only({"type", "min", "max", "velocity"});
      b.min_corner = t.required_position("min");
      b.max_corner = t.required_position("max");
      for (int d = 0; d < t.deck().dim(); ++d) {
        const auto k = static_cast<std::size_t>(d);
        if (!(b.min_corner[k] < b.max_corner[k])) {
          t.fail(*t.find("max"), t.key_in("max") + " must exceed 'min' in every component");
        }
      }
      b.velocity = t.position("velocity").value_or(b.velocity);
      break;
    case BoundaryType::periodic: {
      t.allow_only({"type", "axis", "min", "max"});
      t.require("axis");
      const int dim = t.deck().dim();
      b.axis =
          static_cast<int>(*t.choice_index("axis", std::array<std::string_view, 3>{"x", "y", "z"}));
      const toml::node& axis_node = *t.find("axis");
      const std::string axis_name = axis_node.as_string()->get();
      if (b.axis >= dim) {
        t.fail(axis_node, "key 'axis' in [[boundary]] is " + toml_string(axis_name) +
                              ", but geometry \"" + t.deck().geometry_name() + "\" has only " +
                              (dim == 1 ? std::string("axis \"x\"") : "axes \"x\", \"y\""));
      }
      const auto k = static_cast<std::size_t>(b.axis);
      if (periodic_line[k] > 0) {
        t.fail(axis_node, "a periodic [[boundary]] on axis " + toml_string(axis_name) +
                              " is already defined at line " + std::to_string(periodic_line[k]));
      }
      periodic_line[k] = b.where.line;
      b.min = t.required_number("min");
      b.max = t.required_number("max");
      if (!(b.min < b.max)) {
        t.fail(*t.find("max"), "key 'max' in [[boundary]] must be greater than min = " +
                                   detail::format_number(b.min) + ", got " +
                                   detail::format_number(b.max));
      }
      break;
    }
    }
    boundaries.push_back(b);
  }
  return boundaries;
}

// ---------------------------------------------------------------------------------------------
// [[probe]]

std::vector<Probe> read_probes(const std::vector<TableReader>& tables,
                               const std::vector<Body>& bodies) {
  std::vector<Probe> probes;
  std::vector<int> name_line;
  for (const auto& t : tables) {
    t.allow_only({"name", "point", "direction", "radius", "body", "every", "pullback"});
    Probe p;
    p.where = t.where();
    p.name = t.required_string("name");
    const toml::node& name_node = *t.find("name");
    for (const char c : p.name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
      if (!ok) {
        t.fail(name_node, "key 'name' in [[probe]] names the probe's files and may hold only "
                          "letters, digits, '-' and '_', got " +
                              toml_string(p.name));
      }
    }
    for (std::size_t k = 0; k < probes.size(); ++k) {
      if (probes[k].name == p.name) {
        t.fail(name_node, "a [[probe]] named " + toml_string(p.name) +
                              " is already defined at line " + std::to_string(name_line[k]) +
                              "; probe names must be unique");
      }
    }
    p.point = t.required_position("point");
    t.require("direction");
    p.direction = *t.direction("direction");
    p.radius = t.number("radius", greater_than(0.0));
    if (const auto body = t.integer("body", at_least(0))) {
      if (*body >= static_cast<std::int64_t>(bodies.size())) {
        t.fail(*t.find("body"), "key 'body' in [[probe]] is an index into the " +
                                    std::to_string(bodies.size()) + " [[body]] table(s), 0 to " +
                                    std::to_string(bodies.size() - 1) + ", got " +
                                    std::to_string(*body));
      }
      p.body = static_cast<int>(*body);
    }
    p.every = t.number_or("every", p.every, greater_than(0.0));
    p.pullback = t.boolean("pullback").value_or(p.pullback);
    name_line.push_back(position_of(name_node.source().begin).line);
    probes.push_back(std::move(p));
  }
  return probes;
}

} // namespace shard::config::detail
