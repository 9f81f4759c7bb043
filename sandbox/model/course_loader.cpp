#include "sandbox/model/course_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "obstacles/generators.h"
#include "obstacles/obstacle_fixtures.h"
#include "obstacles/random.h"
#include "obstacles/shape.h"
#include "sandbox/model/engine_limits.h"
#include "sandbox/model/input_error.h"

namespace carry::sandbox {

namespace {

const Range kObstacleSize = {0.0, 1e5, true, false};  // [m] sides, radii, widths
constexpr double kStartMargin = 0.3;  // [m] generated obstacles keep this far from the start and goal

double angle_of(Section& sec) {
  if (sec.has("angle") && sec.has("angle_deg")) sec.fail("angle_deg", "give angle or angle_deg, not both");
  if (sec.has("angle_deg")) return sec.number("angle_deg", 0.0, limits::between(-1e4 * 180 / M_PI, 1e4 * 180 / M_PI)) * M_PI / 180.0;
  return sec.number("angle", 0.0, limits::kAngle);
}

}  // namespace

obstacles::ObstacleDef read_shape(Section& sec, const std::vector<std::string>& types) {
  using obstacles::ShapeField;
  obstacles::ObstacleDef o;
  o.shape = sec.choice("type", "", types);
  const obstacles::ShapeTraits& t = obstacles::shape_traits(o.shape);
  for (const auto& k : t.keys) {
    if (k.required && !sec.has(k.key)) sec.fail_here("a " + t.name + " needs '" + k.key + "'");
    switch (k.field) {
      case ShapeField::Center: o.center = sec.vec2(k.key, o.center, limits::kPosition); break;
      case ShapeField::Size: o.size = sec.vec2(k.key, o.size, kObstacleSize); break;
      case ShapeField::Angle: o.angle = angle_of(sec); break;
      case ShapeField::Radius: o.radius = sec.number(k.key, o.radius, kObstacleSize); break;
      case ShapeField::Points: o.points = sec.vec2_list(k.key, limits::kPosition); break;
      case ShapeField::From:
      case ShapeField::To: {
        const std::size_t at = k.field == ShapeField::From ? 0 : 1;
        if (o.points.size() <= at) o.points.resize(at + 1, Eigen::Vector2d::Zero());
        o.points[at] = sec.vec2(k.key, o.points[at], limits::kPosition);
        break;
      }
    }
  }
  if (const std::string e = obstacles::geometry_error(o); !e.empty()) sec.fail_here(e);
  return o;
}

std::vector<std::string> closed_shape_names() {
  std::vector<std::string> out;
  for (const auto& name : obstacles::shape_names())
    if (obstacles::is_closed(name)) out.push_back(name);
  return out;
}

namespace {

obstacles::ObstacleDef read_obstacle(Section sec) {
  obstacles::ObstacleDef o = read_shape(sec, obstacles::shape_names());
  sec.finish();
  return o;
}

std::vector<obstacles::KeepOut> read_keep_out(Section& sec) {
  std::vector<obstacles::KeepOut> out;
  for (Section k : sec.list("keep_out")) {
    obstacles::KeepOut z;
    z.center = k.vec2("center", z.center, limits::kPosition);
    z.radius = k.number("radius", Range::non_negative());
    k.finish();
    out.push_back(z);
  }
  return out;
}

// A generator's line, `from` and `to` apart; `who` begins the message ("a slalom needs").
void read_line(Section& sec, Eigen::Vector2d& from, Eigen::Vector2d& to, const std::string& who) {
  from = sec.vec2("from", from, limits::kPosition);
  to = sec.vec2("to", to, limits::kPosition);
  if ((to - from).norm() < 1e-3) sec.fail("to", who + " 'from' and 'to' apart");
}

// A range given as [min, max], min <= max, each within `range`; written back into lo, hi.
void read_min_max(Section& sec, const std::string& key, double& lo, double& hi, const Range& range) {
  const Eigen::Vector2d v = sec.vec2(key, {lo, hi}, range);
  if (v.x() > v.y()) sec.fail(key, "expected [min, max] with min <= max");
  lo = v.x();
  hi = v.y();
}

// A non-empty list of the kinds `a` and `b` ("shapes: [box, circle]"): which of them it names.
void read_two_kinds(Section& sec, const std::string& key, const std::string& a, bool& has_a, const std::string& b,
                    bool& has_b) {
  if (!sec.has(key)) return;
  const YAML::Node n = sec.node(key);
  if (!n.IsSequence() || n.size() == 0) sec.fail(key, "expected a list of " + a + " and/or " + b);
  has_a = has_b = false;
  for (const auto& e : n) {
    const std::string v = e.IsScalar() ? e.Scalar() : "";
    if (v == a) has_a = true;
    else if (v == b) has_b = true;
    else sec.fail(key, "must list " + a + " and/or " + b + ", got '" + v + "'");
  }
}

std::vector<obstacles::ObstacleDef> read_generator(Section sec, const std::vector<obstacles::KeepOut>& auto_keep_out,
                                                   std::uint64_t seed) {
  const std::string type = sec.choice("type", "", {"clutter", "corridor", "slalom", "trap", "passage"});
  std::vector<obstacles::ObstacleDef> out;
  if (type == "clutter") {
    obstacles::ClutterDef d;
    if (sec.has("count") && sec.has("density")) sec.fail("density", "give count or density, not both");
    d.count = sec.integer("count", 0, 1, 100000);
    d.density = sec.number("density", 0.0, Range::positive());
    if (d.count == 0 && d.density == 0.0) sec.fail_here("clutter needs 'count' or 'density'");
    Section region = sec.section("region");
    d.region_min = region.vec2("min", d.region_min, limits::kPosition);
    d.region_max = region.vec2("max", d.region_max, limits::kPosition);
    region.finish();
    if (!(d.region_min.array() < d.region_max.array()).all())
      sec.fail("region", "region.min must be below region.max on both axes");
    if (d.count == 0) {  // the count a density gives, bounded as a count is
      const Eigen::Vector2d span = d.region_max - d.region_min;
      const double n = d.density * span.x() * span.y();
      if (!(n <= 100000.0)) {
        std::ostringstream msg;
        msg << "gives " << std::setprecision(3) << n << " obstacles over the region, more than 100000";
        sec.fail("density", msg.str());
      }
      if (std::lround(n) < 1) sec.fail("density", "gives no obstacle over the region (density x area < 0.5)");
    }
    read_min_max(sec, "size", d.size_min, d.size_max, kObstacleSize);
    read_two_kinds(sec, "shapes", "box", d.boxes, "circle", d.circles);
    d.keep_out = read_keep_out(sec);
    d.keep_out.insert(d.keep_out.end(), auto_keep_out.begin(), auto_keep_out.end());
    const std::uint64_t own_seed = sec.unsigned_integer("seed", seed);
    try {
      out = obstacles::random_clutter(d, own_seed);
    } catch (const std::invalid_argument& e) {
      sec.fail_here(e.what());
    }
  } else if (type == "corridor") {
    obstacles::CorridorDef d;
    read_line(sec, d.from, d.to, "a corridor needs");
    d.width = sec.number("width", d.width, kObstacleSize);
    out = obstacles::corridor(d);
  } else if (type == "slalom") {
    obstacles::SlalomDef d;
    read_line(sec, d.from, d.to, "a slalom needs");
    d.posts = sec.integer("posts", d.posts, 1, 1000);
    d.offset = sec.number("offset", d.offset, limits::kPosition);
    d.radius = sec.number("radius", d.radius, kObstacleSize);
    out = obstacles::slalom(d);
  } else if (type == "trap") {
    obstacles::TrapDef d;
    read_line(sec, d.from, d.to, "traps need");
    d.count = sec.integer("count", d.count, 1, 1000);
    read_min_max(sec, "width", d.width_min, d.width_max, kObstacleSize);
    read_min_max(sec, "depth", d.depth_min, d.depth_max, kObstacleSize);
    d.offset = sec.number("offset", d.offset, limits::between(0.0, 1000.0));
    read_two_kinds(sec, "kinds", "u", d.u, "l", d.l);
    out = obstacles::traps(d, sec.unsigned_integer("seed", seed));
  } else if (type == "passage") {
    obstacles::PassageDef d;
    read_line(sec, d.from, d.to, "passages need");
    d.walls = sec.integer("walls", d.walls, 1, 1000);
    read_min_max(sec, "opening", d.opening_min, d.opening_max, kObstacleSize);
    d.offset = sec.number("offset", d.offset, limits::between(0.0, 1000.0));
    d.span = sec.number("span", d.span, limits::between(0.01, 1e5));
    if (!(d.span > d.offset + 0.5 * d.opening_max)) sec.fail("span", "must be more than offset + opening max / 2");
    out = obstacles::passages(d, sec.unsigned_integer("seed", seed));
  }
  sec.finish();
  return out;
}

// The team at its start: the payload box and each robot's disc, in the world.
bool overlaps_start(const obstacles::ObstacleDef& o, const Scenario& s) {
  b2Transform xf;
  xf.Set(b2Vec2(float(s.payload.position.x()), float(s.payload.position.y())), float(s.payload.angle));
  b2PolygonShape box;
  box.SetAsBox(float(s.payload.size.x() / 2), float(s.payload.size.y() / 2));
  if (obstacles::overlaps(o, box, xf)) return true;
  b2CircleShape disc;
  disc.m_radius = float(s.robots.radius);
  for (const auto& a : s.robots.attach) {
    disc.m_p = b2Vec2(float(a.x()), float(a.y()));
    if (obstacles::overlaps(o, disc, xf)) return true;
  }
  return false;
}

CourseDef read_course_section(Section sec, const Scenario& s, const std::string& source) {
  CourseDef c;
  c.source = source;
  std::vector<obstacles::KeepOut> auto_keep_out;
  auto_keep_out.push_back({s.payload.position, 0.5 * s.payload.size.norm() + s.robots.radius + kStartMargin});
  if (s.task.goal.enabled) auto_keep_out.push_back({s.task.goal.position, s.task.goal.tolerance + kStartMargin});

  for (Section o : sec.list("obstacles")) {
    const auto def = read_obstacle(o);
    if (overlaps_start(def, s)) o.fail_here("the obstacle overlaps the payload or a robot at the start");
    c.obstacles.push_back(def);
  }
  std::uint64_t k = 0;
  for (Section g : sec.list("generators")) {
    const auto made = read_generator(g, auto_keep_out, obstacles::substream(s.simulation.seed, 100 + k++));
    for (const auto& o : made)
      if (overlaps_start(o, s)) g.fail_here("a generated obstacle overlaps the payload or a robot at the start");
    c.obstacles.insert(c.obstacles.end(), made.begin(), made.end());
  }
  sec.finish();
  return c;
}

}  // namespace

CourseDef read_course(Section& top, const Scenario& s) {
  if (!top.has("course")) {
    top.section("course");
    return {};
  }
  const YAML::Node n = top.node("course");
  if (!n.IsScalar()) return read_course_section(top.section("course"), s, top.origin()->file);

  // A course file of its own, relative to the scenario file.
  namespace fs = std::filesystem;
  const fs::path path = fs::path(top.origin()->file).parent_path() / n.Scalar();
  std::string text;
  try {
    text = read_input_file(path.string(), "course file");
  } catch (const InputError& e) {
    top.fail("course", e.what());
  }
  auto origin = std::make_shared<Origin>();
  origin->file = path.string();
  return read_course_section(Section(origin, load_yaml(text, path.string()), ""), s, path.string());
}

}  // namespace carry::sandbox
