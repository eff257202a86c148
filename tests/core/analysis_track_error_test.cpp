// Track error metrics against known answers: closure of a loop and RMSE after the 2-D rigid
// alignment.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/analysis/track_error.hpp"
#include "core/types/samples.hpp"

namespace sins::analysis {
namespace {

std::vector<TimedPosition> square(double side, int points_per_side) {
  std::vector<TimedPosition> t;
  const Eigen::Vector2d corners[] = {{0, 0}, {side, 0}, {side, side}, {0, side}, {0, 0}};
  double time = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < points_per_side; ++k) {
      const Eigen::Vector2d p =
          corners[c] + (corners[c + 1] - corners[c]) * (double(k) / points_per_side);
      t.push_back({time, Eigen::Vector3d(p.x(), p.y(), 0.0)});
      time += 0.1;
    }
  }
  t.push_back({time, Eigen::Vector3d::Zero()});
  return t;
}

TEST(TrackError, ClosureOfAnOpenSquare) {
  auto track = square(10.0, 50);                        // 40 m
  track.back().pos_m = Eigen::Vector3d(0.3, 0.4, 1.2);  // ends 0.5 m off, 1.3 m in 3-D
  const ClosureError c = closureError(track);
  ASSERT_EQ(c.status, TrackErrorStatus::kOk);
  EXPECT_NEAR(c.horizontal_m, 0.5, 1e-12);
  EXPECT_NEAR(c.error_3d_m, 1.3, 1e-12);
  // The last side runs from (0, 0.2) to (0.3, 0.4, 1.2) instead of to (0, 0, 0).
  const double last_step = Eigen::Vector3d(0.3, 0.2, 1.2).norm();
  const double distance = 40.0 - 0.2 + last_step;
  EXPECT_NEAR(c.distance_m, distance, 1e-9);
  EXPECT_NEAR(c.horizontal_percent, 100.0 * 0.5 / distance, 1e-9);
  EXPECT_NEAR(c.percent_3d, 100.0 * 1.3 / distance, 1e-9);
}

TEST(TrackError, ClosureRejectsBadTracks) {
  EXPECT_EQ(closureError({}).status, TrackErrorStatus::kTooFewPoints);
  auto track = square(1.0, 3);
  track[2].pos_m.x() = NAN;
  EXPECT_EQ(closureError(track).status, TrackErrorStatus::kNonFinite);
  track = square(1.0, 3);
  track[3].t_s = track[2].t_s;
  EXPECT_EQ(closureError(track).status, TrackErrorStatus::kTimeNotIncreasing);
}

TEST(TrackError, RigidFitRecoversAKnownMotion) {
  std::vector<Eigen::Vector2d> from = {{0, 0}, {2, 0}, {2, 1}, {-1, 3}};
  const RigidAlignment2d truth{0.7, Eigen::Vector2d(5.0, -2.0)};
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from) {
    to.push_back(truth.apply(p));
  }
  TrackErrorStatus status = TrackErrorStatus::kTooFewPoints;
  const RigidAlignment2d fit = fitRigid2d(from, to, &status);
  ASSERT_EQ(status, TrackErrorStatus::kOk);
  EXPECT_NEAR(fit.rotation_rad, 0.7, 1e-12);
  EXPECT_NEAR((fit.translation_m - truth.translation_m).norm(), 0.0, 1e-12);
}

TEST(TrackError, RigidFitOfCoincidentPointsIsDegenerate) {
  std::vector<Eigen::Vector2d> from(3, Eigen::Vector2d(1, 1)), to(3, Eigen::Vector2d(2, 2));
  TrackErrorStatus status = TrackErrorStatus::kOk;
  fitRigid2d(from, to, &status);
  EXPECT_EQ(status, TrackErrorStatus::kDegenerate);
}

TEST(TrackError, RmseOfARotatedShiftedTrackIsZero) {
  const auto reference = square(10.0, 50);
  std::vector<TimedPosition> track;
  const RigidAlignment2d motion{-1.1, Eigen::Vector2d(3.0, 4.0)};
  for (const auto& p : reference) {
    const Eigen::Vector2d q = motion.apply(p.pos_m.head<2>());
    track.push_back({p.t_s, Eigen::Vector3d(q.x(), q.y(), 7.0)});  // height offset too
  }
  const TrackRmse r = trackRmse(track, reference);
  ASSERT_EQ(r.status, TrackErrorStatus::kOk);
  EXPECT_EQ(r.pairs, reference.size());
  EXPECT_NEAR(r.horizontal_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(r.vertical_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(r.alignment.rotation_rad, 1.1, 1e-12);
}

TEST(TrackError, RmseOfAKnownOffsetPattern) {
  // Track = reference on a straight line with across-track offsets +d -d -d +d repeated: zero
  // mean and no correlation with the along-track position, so the best fit is the identity and
  // RMSE = max = d.
  std::vector<TimedPosition> reference, track;
  for (int k = 0; k < 100; ++k) {
    const double t = k * 0.01;
    const double offset = (k % 4 == 0 || k % 4 == 3) ? 0.05 : -0.05;
    reference.push_back({t, Eigen::Vector3d(t, 0.0, 0.0)});
    track.push_back({t, Eigen::Vector3d(t, offset, 0.0)});
  }
  const TrackRmse r = trackRmse(track, reference);
  ASSERT_EQ(r.status, TrackErrorStatus::kOk);
  EXPECT_NEAR(r.alignment.rotation_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.horizontal_rmse_m, 0.05, 1e-12);
  EXPECT_NEAR(r.horizontal_max_m, 0.05, 1e-12);
}

TEST(TrackError, RmseInterpolatesTheTrackAtReferenceTimes) {
  // A straight track sampled at 10 Hz, reference at 3 Hz on the same line (times offset): the
  // interpolated track lies exactly on it.
  std::vector<TimedPosition> track, reference;
  for (int k = 0; k <= 100; ++k) {
    track.push_back({k * 0.1, Eigen::Vector3d(k * 0.1, 2.0 * k * 0.1, 0.0)});
  }
  for (int k = 0; k < 40; ++k) {
    const double t = 0.05 + k / 3.0;  // the last ones fall after the track: not matched
    reference.push_back({t, Eigen::Vector3d(t, 2.0 * t, 0.0)});
  }
  const TrackRmse r = trackRmse(track, reference);
  ASSERT_EQ(r.status, TrackErrorStatus::kOk);
  EXPECT_EQ(r.pairs, 30u);  // t = 0.05 ... 9.72
  EXPECT_NEAR(r.horizontal_rmse_m, 0.0, 1e-9);
}

TEST(TrackError, RmseNeedsOverlap) {
  const auto track = square(1.0, 5);
  auto reference = track;
  for (auto& p : reference) {
    p.t_s += 100.0;
  }
  EXPECT_EQ(trackRmse(track, reference).status, TrackErrorStatus::kNoOverlap);
}

}  // namespace
}  // namespace sins::analysis
