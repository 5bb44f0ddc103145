#include "rcss/localise.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>

namespace rcss {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxLandmarks = 64;
constexpr int kIterations = 8;

struct LandmarkObs {
  double lx, ly, distance, bearing;  // bearing in radians relative to the head
  bool has_distance;
  double var_d, var_b;
  double rx, ry;  // the landmark in the head frame
};
struct LineObs {
  double head;  // radians, implied global head direction
  bool vertical;
  double coordinate;  // implied x (vertical line) or y
  double var_head, var_coord;
};

struct Problem {
  std::array<LandmarkObs, kMaxLandmarks> lm{};
  int n_lm = 0;
  std::array<LineObs, 4> ln{};
  int n_ln = 0;
  const Prior* prior = nullptr;
};

double wrap(double a) {                                          // radians to (-pi, pi]
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;  // what remainder() returns
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

// A line is reported at dir = s - 90 (s > 0) or s + 90 (s <= 0), s = normal - head, |s| < 90.
LineObs line_obs(const SeenObject& o, const NoiseModel& noise) {
  const LineGeometry& g = line_geometry(o.line);
  const double d = o.direction;
  const double s = d < 0 ? d + 90 : d - 90;
  LineObs l{};
  l.head = wrap((g.normal_deg - s) * kDeg);
  l.vertical = g.vertical;
  const double perpendicular = o.distance * std::cos(s * kDeg);
  const double outward = g.vertical ? std::cos(g.normal_deg * kDeg) : std::sin(g.normal_deg * kDeg);
  l.coordinate = g.coordinate - outward * perpendicular;
  const double sb = noise.direction_sd_deg * kDeg;
  l.var_head = sb * sb;
  const double sd = noise.distance_sd(o.distance) + o.distance * std::abs(std::sin(s * kDeg)) * sb;
  l.var_coord = sd * sd;
  return l;
}

void collect(std::span<const SeenObject> objects, const NoiseModel& noise, Problem& p) {
  const double sb = noise.direction_sd_deg * kDeg;
  for (const SeenObject& o : objects) {
    using T = SeenObject::Type;
    if ((o.type == T::Flag || o.type == T::Goal) && o.landmark >= 0 && p.n_lm < kMaxLandmarks) {
      const Landmark& l = landmarks()[static_cast<std::size_t>(o.landmark)];
      const double sd = noise.distance_sd(o.distance);
      const double b = o.direction * kDeg;
      p.lm[static_cast<std::size_t>(p.n_lm++)] = {l.x,
                                                  l.y,
                                                  o.distance,
                                                  b,
                                                  o.has_distance,
                                                  sd * sd,
                                                  sb * sb,
                                                  o.distance * std::cos(b),
                                                  o.distance * std::sin(b)};
    } else if (o.type == T::Line && o.has_distance && p.n_ln < 4) {
      p.ln[static_cast<std::size_t>(p.n_ln++)] = line_obs(o, noise);
    }
  }
}

Eigen::Vector2d relative(const LandmarkObs& o) { return {o.rx, o.ry}; }

// A first guess without a prior: the pair of landmarks farthest apart fixes the heading.
bool initial_guess(const Problem& p, Eigen::Vector3d& s) {
  int bi = -1, bj = -1;
  double best = 0.25;  // squared metres: closer pairs give no usable heading
  for (int i = 0; i < p.n_lm; ++i)
    for (int j = i + 1; j < p.n_lm; ++j) {
      const auto& a = p.lm[static_cast<std::size_t>(i)];
      const auto& b = p.lm[static_cast<std::size_t>(j)];
      if (!a.has_distance || !b.has_distance) continue;
      const double sep = (a.rx - b.rx) * (a.rx - b.rx) + (a.ry - b.ry) * (a.ry - b.ry);
      if (sep > best) {
        best = sep;
        bi = i;
        bj = j;
      }
    }
  double theta = 0;
  if (bi >= 0) {
    const auto& a = p.lm[static_cast<std::size_t>(bi)];
    const auto& b = p.lm[static_cast<std::size_t>(bj)];
    const Eigen::Vector2d g(b.lx - a.lx, b.ly - a.ly), r = relative(b) - relative(a);
    theta = std::atan2(g.y(), g.x()) - std::atan2(r.y(), r.x());
  } else if (p.n_ln > 0 && p.n_lm > 0 && p.lm[0].has_distance) {
    theta = p.ln[0].head;
    bi = 0;
  } else {
    return false;
  }
  const Eigen::Rotation2Dd rot(theta);
  const auto& a = p.lm[static_cast<std::size_t>(bi)];
  const Eigen::Vector2d pos = Eigen::Vector2d(a.lx, a.ly) - rot * relative(a);
  s = {pos.x(), pos.y(), wrap(theta)};
  return true;
}

struct Normal {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  void add(const Eigen::Vector3d& j, double e, double var) {
    const double w = 1.0 / var;
    h += w * j * j.transpose();
    g += w * e * j;
  }
};

Normal build(const Problem& p, const Eigen::Vector3d& s, bool use_prior) {
  Normal n;
  for (int i = 0; i < p.n_lm; ++i) {
    const LandmarkObs& o = p.lm[static_cast<std::size_t>(i)];
    const double dx = o.lx - s.x(), dy = o.ly - s.y();
    const double r2 = std::max(dx * dx + dy * dy, 1e-6), r = std::sqrt(r2);
    if (o.has_distance) n.add({-dx / r, -dy / r, 0}, o.distance - r, o.var_d);
    n.add({dy / r2, -dx / r2, -1}, wrap(o.bearing - (std::atan2(dy, dx) - s.z())), o.var_b);
  }
  for (int i = 0; i < p.n_ln; ++i) {
    const LineObs& l = p.ln[static_cast<std::size_t>(i)];
    n.add({0, 0, 1}, wrap(l.head - s.z()), l.var_head);
    if (l.vertical)
      n.add({1, 0, 0}, l.coordinate - s.x(), l.var_coord);
    else
      n.add({0, 1, 0}, l.coordinate - s.y(), l.var_coord);
  }
  if (use_prior && p.prior) {
    const Prior& q = *p.prior;
    const double vp = q.sd_position * q.sd_position / 2, vh = q.sd_head * q.sd_head * kDeg * kDeg;
    n.add({1, 0, 0}, q.pose.x - s.x(), vp);
    n.add({0, 1, 0}, q.pose.y - s.y(), vp);
    n.add({0, 0, 1}, wrap(q.pose.head * kDeg - s.z()), vh);
  }
  return n;
}

bool solve(const Problem& p, bool use_prior, Eigen::Vector3d& s, Eigen::Matrix3d& cov) {
  Normal n;
  for (int it = 0; it < kIterations; ++it) {
    n = build(p, s, use_prior);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(n.h);
    const auto ev = eig.eigenvalues();
    if (!(ev(0) > 1e-9 * ev(2)) || !(ev(2) > 0)) return false;  // the pose is not determined
    const Eigen::Vector3d step = n.h.ldlt().solve(n.g);
    if (!step.allFinite()) return false;
    s += step;
    s.z() = wrap(s.z());
    if (step.head<2>().squaredNorm() < 1e-6 && std::abs(step.z()) < 1e-5) break;  // 1 mm, 0.0006 deg
  }
  cov = n.h.inverse();  // of the last iteration's normal equations
  return s.allFinite();
}

}  // namespace

double NoiseModel::distance_sd(double d) const {
  if (kind == SeeNoise::Gaussian) return std::max(0.01, d * (land_dist_rate + land_focus_rate));
  // log-quantised (uniform relative error of +-qstep/2), then rounded to 0.1 m
  return std::sqrt(d * d * land_qstep * land_qstep / 12.0 + 0.01 / 12.0);
}

double normalize_deg(double a) { return wrap(a * kDeg) / kDeg; }

Fix localise(std::span<const SeenObject> objects, const NoiseModel& noise, const Prior* prior) {
  Problem p;
  p.prior = prior;
  collect(objects, noise, p);
  Fix f;
  f.landmarks = p.n_lm;
  f.lines = p.n_ln;
  const bool want_prior = prior && p.n_lm < 3;
  Eigen::Vector3d s;
  if (!initial_guess(p, s)) {
    if (!want_prior) return f;
    s = {prior->pose.x, prior->pose.y, prior->pose.head * kDeg};
  }
  const Eigen::Vector3d start = s;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();
  bool used = want_prior;
  bool ok = solve(p, used, s, cov);
  if (ok && used) {  // a prior the landmarks contradict (the player was moved) is dropped
    const double jump = std::hypot(s.x() - prior->pose.x, s.y() - prior->pose.y);
    if (jump > 3 * prior->sd_position + 1) {
      s = start;
      used = false;
      ok = solve(p, false, s, cov);
    }
  }
  if (!ok) return f;
  f.ok = true;
  f.used_prior = used;
  f.pose = {s.x(), s.y(), s.z() / kDeg};
  f.sd_position = std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1)));
  f.sd_head = std::sqrt(std::max(0.0, cov(2, 2))) / kDeg;
  return f;
}

}  // namespace rcss
