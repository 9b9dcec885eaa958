#include "scene_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "../toml_guard.hpp"
#include "generators.hpp"
#include "systems/nearest_name.hpp"

namespace stepwise::particles {

SceneError::SceneError(std::string file, std::size_t line, std::size_t column,
                       const std::string& what)
    : std::invalid_argument(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                            ": " + what),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

namespace {

using Keys = std::vector<std::string>;

// "a string", "an integer", ... for messages
std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

enum class Bound { any, non_negative, positive };

// How many different entries a list of pinned indices has (a repeated one pins nothing more)
template <class T>
std::size_t distinct(std::vector<T> items) {
  std::sort(items.begin(), items.end());
  return std::size_t(std::unique(items.begin(), items.end()) - items.begin());
}

class SceneReader {
 public:
  explicit SceneReader(std::string file) : file_(std::move(file)) { scene_.name = file_; }

  Scene read(std::string_view text) {
    // What toml++ 3.3 would mishandle, or would cost too much (toml_guard.hpp)
    if (const std::optional<TextFault> fault = toml_text_fault(text))
      throw SceneError(file_, fault->at.line, fault->at.column, fault->what);
    toml::table root;
    try {
      root = toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      fail(e.source(), std::string(e.description()));
    }
    check_keys(root,
               {"dimension", "gravity", "collisions", "particles", "springs", "walls", "chains",
                "cloths", "ball_boxes", "simulation"},
               "the scene");
    read_dimension(root);
    if (const toml::node* gravity = root.get("gravity")) read_gravity(table(*gravity, "gravity"));
    if (const toml::node* collisions = root.get("collisions"))
      read_collisions(table(*collisions, "collisions"));
    for_each_table(root, "particles", [&](const toml::table& t) { read_particle(t); });
    for_each_table(root, "chains", [&](const toml::table& t) { read_chain(t); });
    for_each_table(root, "cloths", [&](const toml::table& t) { read_cloth(t); });
    for_each_table(root, "ball_boxes", [&](const toml::table& t) { read_ball_box(t); });
    if (scene_.particles.empty())
      fail(root.source(), "the scene has no particles (add [[particles]] or a generator)");
    for_each_table(root, "springs", [&](const toml::table& t) { read_spring(t); });
    for_each_table(root, "walls", [&](const toml::table& t) { read_wall(t); });
    if (const toml::node* simulation = root.get("simulation"))
      read_simulation(table(*simulation, "simulation"));
    check_walls_have_collisions(root);
    // What the reading checks let through (it should be nothing) is still located
    if (const std::optional<SceneFault> fault = find_scene_fault(scene_))
      throw SceneError(file_, origin_of(*fault).line, origin_of(*fault).column, fault->what);
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(const toml::source_region& at, const std::string& what) const {
    throw SceneError(file_, at.begin.line, at.begin.column, what);
  }

  // Every key of t must be known; an unknown one is named with the nearest known key
  void check_keys(const toml::table& t, const Keys& known, const std::string& where) const {
    for (auto&& [key, node] : t) {
      const std::string name(key.str());
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      std::string message = "unknown key '" + name + "' in " + where;
      const std::string near = nearest_name(name, known);
      if (!near.empty()) message += " (did you mean '" + near + "'?)";
      fail(key.source(), message);
    }
  }

  const toml::table& table(const toml::node& node, const std::string& key) const {
    if (const toml::table* t = node.as_table()) return *t;
    fail(node.source(), "'" + key + "' must be a table ([" + key + "]), not " + type_name(node));
  }

  // Calls read(t) for every table of the array of tables [[key]]
  template <class Read>
  void for_each_table(const toml::table& root, const std::string& key, Read&& read) {
    const toml::node* node = root.get(key);
    if (!node) return;
    const toml::array* array = node->as_array();
    if (!array)
      fail(node->source(),
           "'" + key + "' must be an array of tables ([[" + key + "]]), not " + type_name(*node));
    for (const toml::node& element : *array) {
      const toml::table* t = element.as_table();
      if (!t)
        fail(element.source(), "each entry of '" + key + "' must be a table ([[" + key +
                                   "]]), not " + type_name(element));
      check_keys(*t, known_keys(key), "[[" + key + "]]");
      // Whatever this table makes starts here: a fault in it is located at the table
      origins_.push_back(
          {scene_.particles.size(), scene_.springs.size(), scene_.walls.size(), t->source().begin});
      read(*t);
    }
  }

  static const Keys& known_keys(const std::string& array) {
    static const Keys particles{"position", "velocity", "mass", "radius", "pinned"};
    static const Keys springs{"between", "stiffness", "rest_length", "damping"};
    static const Keys walls{"point", "normal"};
    static const Keys chains{"from",      "to",      "particles", "mass",  "radius",
                             "stiffness", "damping", "velocity",  "pinned"};
    static const Keys cloths{"corner",          "edge_u",
                             "edge_v",          "rows",
                             "columns",         "mass",
                             "radius",          "stiffness",
                             "shear_stiffness", "bending_stiffness",
                             "damping",         "pinned"};
    static const Keys ball_boxes{"lower", "upper", "counts", "radius",
                                 "mass",  "speed", "seed",   "walls"};
    if (array == "particles") return particles;
    if (array == "springs") return springs;
    if (array == "walls") return walls;
    if (array == "chains") return chains;
    if (array == "cloths") return cloths;
    return ball_boxes;
  }

  // A real number: a float or an integer, finite, within the bound
  double real(const toml::node& node, const std::string& key, Bound bound = Bound::any) const {
    double x = 0.0;
    if (const auto* i = node.as_integer())
      x = static_cast<double>(i->get());
    else if (const auto* f = node.as_floating_point())
      x = f->get();
    else
      fail(node.source(), "'" + key + "' must be a number, not " + type_name(node));
    if (!std::isfinite(x))
      fail(node.source(), "'" + key + "' must be finite, not " + number_text(x));
    // A normal is only a direction; every other number is a physical quantity
    if (key != "normal" && std::abs(x) > max_scene_number)
      fail(node.source(), "'" + key + "' must be at most 1e100 in magnitude, not " +
                              number_text(x) +
                              " (so that no energy or force of the scene can overflow)");
    if (bound == Bound::non_negative && x < 0.0)
      fail(node.source(), "'" + key + "' must be >= 0, not " + number_text(x));
    if (bound == Bound::positive && !(x > 0.0))
      fail(node.source(), "'" + key + "' must be > 0, not " + number_text(x));
    return x;
  }

  std::optional<double> real_at(const toml::table& t, const std::string& key,
                                Bound bound = Bound::any) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    return real(*node, key, bound);
  }

  const toml::node& required(const toml::table& t, const std::string& key,
                             const std::string& where) const {
    const toml::node* node = t.get(key);
    if (!node) fail(t.source(), where + " needs '" + key + "'");
    return *node;
  }

  // A whole number >= minimum
  std::int64_t integer(const toml::node& node, const std::string& what,
                       std::int64_t minimum) const {
    const auto* i = node.as_integer();
    if (!i) fail(node.source(), what + " must be an integer, not " + type_name(node));
    if (i->get() < minimum)
      fail(node.source(),
           what + " must be >= " + std::to_string(minimum) + ", not " + std::to_string(i->get()));
    return i->get();
  }

  bool boolean(const toml::node& node, const std::string& key) const {
    const auto* b = node.as_boolean();
    if (!b) fail(node.source(), "'" + key + "' must be true or false, not " + type_name(node));
    return b->get();
  }

  const toml::array& array(const toml::node& node, const std::string& key,
                           std::size_t length) const {
    const toml::array* a = node.as_array();
    if (!a) fail(node.source(), "'" + key + "' must be an array, not " + type_name(node));
    if (length != 0 && a->size() != length)
      fail(node.source(), "'" + key + "' must have " + std::to_string(length) + " entries, not " +
                              std::to_string(a->size()));
    return *a;
  }

  // A vector of `dimension` numbers
  Eigen::Vector3d vector(const toml::node& node, const std::string& key) const {
    const toml::array* a = node.as_array();
    const std::string length = std::to_string(scene_.dimension) +
                               " numbers (dimension = " + std::to_string(scene_.dimension) + ")";
    if (!a)
      fail(node.source(),
           "'" + key + "' must be an array of " + length + ", not " + type_name(node));
    if (a->size() != std::size_t(scene_.dimension))
      fail(node.source(),
           "'" + key + "' must have " + length + ", not " + std::to_string(a->size()));
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int k = 0; k < scene_.dimension; ++k) v[k] = real((*a)[std::size_t(k)], key);
    return v;
  }

  std::optional<Eigen::Vector3d> vector_at(const toml::table& t, const std::string& key) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    return vector(*node, key);
  }

  // Account for `count` more particles and `springs` more springs, refusing a scene too large
  void reserve(double count, double springs, const toml::table& at) {
    particle_total_ += count;
    spring_total_ += springs;
    if (particle_total_ > double(max_scene_particles))
      fail(at.source(), "the scene would have more than " + std::to_string(max_scene_particles) +
                            " particles (the limit)");
    if (spring_total_ > double(max_scene_springs))
      fail(at.source(), "the scene would have more than " + std::to_string(max_scene_springs) +
                            " springs (the limit)");
  }

  void read_dimension(const toml::table& root) {
    if (const toml::node* node = root.get("dimension")) {
      const std::int64_t d = integer(*node, "'dimension'", 2);
      if (d != 2 && d != 3)
        fail(node->source(), "'dimension' must be 2 or 3, not " + std::to_string(d));
      scene_.dimension = int(d);
    }
  }

  void read_gravity(const toml::table& t) {
    check_keys(t, {"acceleration"}, "[gravity]");
    scene_.gravity = vector(required(t, "acceleration", "[gravity]"), "acceleration");
  }

  void read_collisions(const toml::table& t) {
    check_keys(t, {"stiffness"}, "[collisions]");
    scene_.collision_stiffness =
        real(required(t, "stiffness", "[collisions]"), "stiffness", Bound::non_negative);
  }

  // mass >= 0, and > 0 unless the particle is pinned
  double mass(const toml::table& t, bool pinned) const {
    const toml::node* node = t.get("mass");
    if (!node) return 1.0;
    const double m = real(*node, "mass", Bound::non_negative);
    if (m == 0.0 && !pinned) fail(node->source(), "'mass' must be > 0 on a free particle");
    return m;
  }

  void read_particle(const toml::table& t) {
    reserve(1, 0, t);
    ParticleSpec p;
    p.position = vector(required(t, "position", "[[particles]]"), "position");
    p.velocity = vector_at(t, "velocity").value_or(Eigen::Vector3d::Zero());
    if (const toml::node* pinned = t.get("pinned")) p.pinned = boolean(*pinned, "pinned");
    p.mass = mass(t, p.pinned);
    p.radius = real_at(t, "radius", Bound::non_negative).value_or(0.0);
    scene_.particles.push_back(p);
  }

  // An index into a list of `size` things
  std::size_t index(const toml::node& node, const std::string& what, std::size_t size) const {
    const std::int64_t i = integer(node, what, 0);
    if (std::uint64_t(i) >= size)
      fail(node.source(), what + " " + std::to_string(i) + " does not exist (there are " +
                              std::to_string(size) + ", numbered from 0)");
    return std::size_t(i);
  }

  void read_spring(const toml::table& t) {
    reserve(0, 1, t);
    const toml::node& between = required(t, "between", "[[springs]]");
    const toml::array& ab = array(between, "between", 2);
    const std::size_t N = scene_.particles.size();
    SpringSpec s;
    s.a = index(ab[0], "particle", N);
    s.b = index(ab[1], "particle", N);
    if (s.a == s.b)
      fail(between.source(),
           "a spring needs two different particles, not " + std::to_string(s.a) + " twice");
    s.k = real(required(t, "stiffness", "[[springs]]"), "stiffness", Bound::non_negative);
    const Eigen::Vector3d& p_a = scene_.particles[s.a].position;
    const Eigen::Vector3d& p_b = scene_.particles[s.b].position;
    s.l_ab = real_at(t, "rest_length", Bound::non_negative).value_or((p_b - p_a).norm());
    if (!std::isfinite(s.l_ab))
      fail(between.source(), "the particles are too far apart for a default rest length");
    s.c = real_at(t, "damping", Bound::non_negative).value_or(0.0);
    scene_.springs.push_back(s);
  }

  void read_wall(const toml::table& t) {
    WallSpec w;
    w.point = vector(required(t, "point", "[[walls]]"), "point");
    const toml::node& normal = required(t, "normal", "[[walls]]");
    w.normal = vector(normal, "normal");
    if (!(w.normal.cwiseAbs().maxCoeff() > 0.0)) fail(normal.source(), "'normal' must not be zero");
    w.normal = unit_normal(w.normal);
    scene_.walls.push_back(w);
  }

  void check_walls_have_collisions(const toml::table& root) const {
    if (!scene_.walls.empty() && !scene_.collision_stiffness)
      fail(root.get("walls") ? root.get("walls")->source() : root.source(),
           "walls act through collisions: add [collisions] with a stiffness");
  }

  // Runs a generator; what it made must be finite (huge coordinates can overflow)
  template <class Generator>
  void generate(const toml::table& t, Generator&& make) {
    const std::size_t first_particle = scene_.particles.size(),
                      first_spring = scene_.springs.size();
    make();
    for (std::size_t i = first_particle; i < scene_.particles.size(); ++i)
      if (!scene_.particles[i].position.allFinite() || !scene_.particles[i].velocity.allFinite() ||
          !std::isfinite(scene_.particles[i].radius))
        fail(t.source(), "the generated positions overflow: the coordinates are too large");
    for (std::size_t k = first_spring; k < scene_.springs.size(); ++k)
      if (!std::isfinite(scene_.springs[k].l_ab))
        fail(t.source(), "the generated rest lengths overflow: the coordinates are too large");
  }

  // Common keys of the generators
  void read_common(const toml::table& t, double& m, double& radius, bool all_pinned) const {
    m = mass(t, all_pinned);
    radius = real_at(t, "radius", Bound::non_negative).value_or(0.0);
  }

  void read_chain(const toml::table& t) {
    ChainSpec chain;
    const toml::node& count = required(t, "particles", "[[chains]]");
    chain.count = std::size_t(integer(count, "'particles'", 2));
    reserve(double(chain.count), double(chain.count - 1), t);
    chain.from = vector(required(t, "from", "[[chains]]"), "from");
    chain.to = vector(required(t, "to", "[[chains]]"), "to");
    chain.k = real(required(t, "stiffness", "[[chains]]"), "stiffness", Bound::non_negative);
    chain.c = real_at(t, "damping", Bound::non_negative).value_or(0.0);
    chain.velocity = vector_at(t, "velocity").value_or(Eigen::Vector3d::Zero());
    if (const toml::node* pinned = t.get("pinned"))
      for (const toml::node& i : array(*pinned, "pinned", 0))
        chain.pinned.push_back(index(i, "chain particle", chain.count));
    read_common(t, chain.mass, chain.radius, distinct(chain.pinned) == chain.count);
    generate(t, [&] { add_chain(scene_, chain); });
  }

  void read_cloth(const toml::table& t) {
    ClothSpec cloth;
    cloth.rows = std::size_t(integer(required(t, "rows", "[[cloths]]"), "'rows'", 2));
    cloth.columns = std::size_t(integer(required(t, "columns", "[[cloths]]"), "'columns'", 2));
    cloth.corner = vector(required(t, "corner", "[[cloths]]"), "corner");
    cloth.edge_u = vector(required(t, "edge_u", "[[cloths]]"), "edge_u");
    cloth.edge_v = vector(required(t, "edge_v", "[[cloths]]"), "edge_v");
    cloth.k = real(required(t, "stiffness", "[[cloths]]"), "stiffness", Bound::non_negative);
    cloth.k_shear = real_at(t, "shear_stiffness", Bound::non_negative).value_or(cloth.k);
    cloth.k_bend = real_at(t, "bending_stiffness", Bound::non_negative).value_or(0.0);
    cloth.c = real_at(t, "damping", Bound::non_negative).value_or(0.0);
    const double r = double(cloth.rows), c = double(cloth.columns);
    reserve(r * c, 2 * r * c + 2 * r * c + 2 * r * c, t);  // an upper bound on the springs
    if (const toml::node* pinned = t.get("pinned"))
      for (const toml::node& entry : array(*pinned, "pinned", 0)) {
        const toml::array& rc = array(entry, "pinned [row, column]", 2);
        cloth.pinned.emplace_back(index(rc[0], "cloth row", cloth.rows),
                                  index(rc[1], "cloth column", cloth.columns));
      }
    read_common(t, cloth.mass, cloth.radius, distinct(cloth.pinned) == cloth.rows * cloth.columns);
    generate(t, [&] { add_cloth(scene_, cloth); });
  }

  void read_ball_box(const toml::table& t) {
    BallBoxSpec box;
    box.lower = vector(required(t, "lower", "[[ball_boxes]]"), "lower");
    const toml::node& upper = required(t, "upper", "[[ball_boxes]]");
    box.upper = vector(upper, "upper");
    for (int k = 0; k < scene_.dimension; ++k)
      if (!(box.upper[k] > box.lower[k]))
        fail(upper.source(), "'upper' must exceed 'lower' in every coordinate");
    const toml::array& counts =
        array(required(t, "counts", "[[ball_boxes]]"), "counts", std::size_t(scene_.dimension));
    double total = 1.0;
    for (int k = 0; k < scene_.dimension; ++k) {
      box.counts[std::size_t(k)] =
          std::size_t(integer(counts[std::size_t(k)], "each of 'counts'", 1));
      total *= double(box.counts[std::size_t(k)]);
    }
    reserve(total, 0, t);
    box.radius = real_at(t, "radius", Bound::positive).value_or(0.0);
    box.mass = real_at(t, "mass", Bound::positive).value_or(1.0);
    box.speed = real_at(t, "speed", Bound::non_negative).value_or(0.0);
    if (const toml::node* seed = t.get("seed"))
      box.seed = std::uint64_t(integer(*seed, "'seed'", 0));
    if (const toml::node* walls = t.get("walls")) box.walls = boolean(*walls, "walls");
    generate(t, [&] { add_ball_box(scene_, box); });
  }

  void read_simulation(const toml::table& t) {
    check_keys(t, {"method", "dt", "until", "rtol", "atol", "output_every"}, "[simulation]");
    SimulationSettings& s = scene_.simulation;
    if (const toml::node* method = t.get("method")) {
      const auto* name = method->as_string();
      if (!name) fail(method->source(), "'method' must be a string, not " + type_name(*method));
      s.method = name->get();
      s.method_origin = file_ + ":" + std::to_string(method->source().begin.line) + ":" +
                        std::to_string(method->source().begin.column);
    }
    s.dt = real_at(t, "dt", Bound::positive);
    s.until = real_at(t, "until", Bound::positive);
    s.rtol = real_at(t, "rtol", Bound::positive);
    s.atol = real_at(t, "atol", Bound::positive);
    if (const toml::node* every = t.get("output_every"))
      s.output_every = std::uint64_t(integer(*every, "'output_every'", 1));
  }

  // The table that made a particle, spring or wall: the last one that began at or before it
  toml::source_position origin_of(const SceneFault& fault) const {
    using Part = SceneFault::Part;
    for (auto o = origins_.rbegin(); o != origins_.rend(); ++o) {
      const std::size_t first = fault.part == Part::particle ? o->first_particle
                                : fault.part == Part::spring ? o->first_spring
                                                             : o->first_wall;
      if (fault.part != Part::scene && first <= fault.index) return o->at;
    }
    return {1, 1};
  }

  struct Origin {
    std::size_t first_particle, first_spring, first_wall;
    toml::source_position at;
  };

  std::string file_;
  Scene scene_;
  std::vector<Origin> origins_;
  double particle_total_ = 0.0, spring_total_ = 0.0;
};

}  // namespace

Scene read_scene_text(std::string_view text, const std::string& file_name) {
  return SceneReader(file_name).read(text);
}

Scene read_scene_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error) throw SceneError(name, 1, 1, "cannot read the scene: " + error.message());
  if (bytes > max_scene_file_bytes)
    throw SceneError(name, 1, 1,
                     "the scene file is " + std::to_string(bytes) +
                         " bytes, more than the limit of " + std::to_string(max_scene_file_bytes));
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  if (!in.read(text.data(), std::streamsize(bytes)))
    throw SceneError(name, 1, 1, "cannot read the scene");
  return read_scene_text(text, name);
}

}  // namespace stepwise::particles
