// Planar kinematic geometry of two vessels: relative bearing, contact angle,
// and the closest point of approach (CPA), predicted from states or measured
// between two piecewise-linear tracks. Frames and angles follow angles.h.
//
// Example:
//   State own{.t_s = 0, .pos_m = {0, 0}, .heading_deg = 0, .speed_mps = 5};
//   State tgt{.t_s = 0, .pos_m = {0, 1000}, .heading_deg = 180, .speed_mps = 5};
//   Pose p = PoseOf(own, tgt);          // beta = 0, alpha = 0 (head-on)
//   Cpa c = PredictCpa(own, tgt);       // t_s = 100, r_m = 0
#pragma once

#include <optional>

#include <Eigen/Core>

namespace roadtest::evaluator {

using Vec2 = Eigen::Vector2d;  ///< (x east, y north) in metres or m/s.

/// Kinematic state of one vessel at one time.
struct State {
  double t_s = 0.0;          ///< time, seconds in the input's time base
  Vec2 pos_m{0.0, 0.0};      ///< position, metres east/north of the local origin
  double heading_deg = 0.0;  ///< compass heading (bow direction), degrees true
  double speed_mps = 0.0;    ///< speed through the water / along heading, m/s
  /// Course and speed over ground when known (set and drift make them differ
  /// from heading/speed, paper Sect. 4.5). Motion prediction uses them.
  std::optional<double> cog_deg;
  std::optional<double> sog_mps;
};

/// Velocity vector (m/s) for a compass course and a speed.
Vec2 VelocityOf(double course_deg, double speed_mps);

/// Velocity over ground: (cog, sog) when both are known, else (heading, speed).
Vec2 GroundVelocity(const State& s);

/// Compass bearing (deg, [0,360)) of point `to` from point `from`.
double TrueBearingDeg(const Vec2& from, const Vec2& to);

/// Relative bearing beta (deg, [0,360)) of `contact` from `own`'s bow.
double RelativeBearingDeg(const State& own, const State& contact);

/// Contact angle alpha (deg, [-180,180)): own's bearing from `contact`'s bow.
double ContactAngleDeg(const State& own, const State& contact);

/// Relative pose Theta = <alpha, beta> of a contact seen from ownship.
struct Pose {
  double alpha_deg = 0.0;  ///< contact angle, [-180, 180)
  double beta_deg = 0.0;   ///< relative bearing, [0, 360)
};
Pose PoseOf(const State& own, const State& contact);

/// Closest point of approach: when and how close.
struct Cpa {
  double t_s = 0.0;  ///< absolute time of CPA (input time base)
  double r_m = 0.0;  ///< range at CPA, metres
};

/// Predicted CPA assuming both vessels hold their ground velocity from the
/// (common) time of `own`. Never in the past: an opening pair has CPA "now".
/// Precondition: own.t_s == contact.t_s.
Cpa PredictCpa(const State& own, const State& contact);
/// The same with the two ground velocities (GroundVelocity, m/s, east/north)
/// already computed: identical arithmetic, for callers that reuse them.
Cpa PredictCpa(const State& own, const Vec2& own_velocity_mps, const State& contact,
               const Vec2& contact_velocity_mps);

/// Closest approach of two points moving linearly over [t0, t1]:
/// relative position d0 at t0 and d1 at t1. Exact on the segment.
Cpa SegmentCpa(double t0_s, const Vec2& d0, double t1_s, const Vec2& d1);

}  // namespace roadtest::evaluator
