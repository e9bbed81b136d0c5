#include "core/eval/matching.h"

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

TEST(MetricsTest, PapersFormulasOnAHandComputedCase) {
  DetectionMetrics m;
  m.tp = 3;
  m.fp = 1;
  m.fn = 2;
  m.tn = 4;
  m.Finish();
  EXPECT_DOUBLE_EQ(m.accuracy, 0.7);
  EXPECT_DOUBLE_EQ(m.precision, 0.75);
  EXPECT_DOUBLE_EQ(m.recall, 0.6);
  // (1 + 0.25) * 0.75 * 0.6 / (0.25 * 0.75 + 0.6) = 0.5625 / 0.7875
  EXPECT_NEAR(m.f05, 0.5625 / 0.7875, 1e-12);
}

TEST(MetricsTest, UndefinedRatiosAreZero) {
  DetectionMetrics m;
  m.tn = 5;
  m.Finish();
  EXPECT_DOUBLE_EQ(m.accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m.precision, 0.0);
  EXPECT_DOUBLE_EQ(m.recall, 0.0);
  EXPECT_DOUBLE_EQ(m.f05, 0.0);
}

TEST(MatchingTest, FindsTheMaximumWhereGreedyNearestFails) {
  // A is nearest to T1 but could also take T2; B can only take T1.
  const std::vector<Eigen::Vector2d> dets = {{0.1, 0}, {-0.5, 0}};    // A, B
  const std::vector<Eigen::Vector2d> truths = {{0, 0}, {1.0, 0}};     // T1, T2
  std::vector<int> match;
  EXPECT_EQ(MatchOneToOne(dets, truths, 1.0, &match), 2);
  EXPECT_EQ(match[0], 1);
  EXPECT_EQ(match[1], 0);
}

TEST(MatchingTest, OneToOneAndWithinTheDistance) {
  const std::vector<Eigen::Vector2d> dets = {{0, 0}, {0.2, 0}, {5, 5}};
  const std::vector<Eigen::Vector2d> truths = {{0.1, 0}};
  std::vector<int> match;
  EXPECT_EQ(MatchOneToOne(dets, truths, 1.0, &match), 1);
  EXPECT_EQ(std::count(match.begin(), match.end(), 0), 1);
  EXPECT_EQ(match[2], -1);
  // Exactly 1.0 m counts; just over does not.
  EXPECT_EQ(MatchOneToOne({{1.0, 0}}, {{0, 0}}, 1.0), 1);
  EXPECT_EQ(MatchOneToOne({{1.0001, 0}}, {{0, 0}}, 1.0), 0);
  EXPECT_EQ(MatchOneToOne({}, {{0, 0}}, 1.0), 0);
}

TEST(ScoreFrameTest, CountsTpFpFnAndTnPerFrame) {
  DetectionMetrics m;
  ScoreFrame({{0, 0}, {3, 3}}, {{0.5, 0}, {-4, 0}}, 1.0, &m);  // 1 TP, 1 FP, 1 FN
  ScoreFrame({}, {}, 1.0, &m);                                  // TN
  ScoreFrame({{1, 1}}, {}, 1.0, &m);                            // FP, not TN
  EXPECT_EQ(m.tp, 1);
  EXPECT_EQ(m.fp, 2);
  EXPECT_EQ(m.fn, 1);
  EXPECT_EQ(m.tn, 1);
  EXPECT_DOUBLE_EQ(m.precision, 1.0 / 3.0);
}

TEST(VisiblePeopleTest, NeedsTwoHundredPixelsWithinRange) {
  PointCloud c;
  c.width = 1000;
  c.height = 1;
  for (int i = 0; i < 1000; ++i) {
    c.points.emplace_back(0.0f, 0.0f, 2.0f);
    c.labels.push_back(0);
  }
  for (int i = 0; i < 200; ++i) c.labels[i] = 1;            // 200 in range: visible
  for (int i = 200; i < 399; ++i) c.labels[i] = 2;          // 199: not visible
  for (int i = 400; i < 700; ++i) {                         // 300 but beyond 4.5 m
    c.labels[i] = 3;
    c.points[i].z() = 6.0f;
  }
  for (int i = 700; i < 1000; ++i) {                        // 300 without depth
    c.labels[i] = 4;
    c.points[i] = Eigen::Vector3f::Constant(std::nanf(""));
  }
  EXPECT_EQ(VisiblePeople(c), std::vector<int>{1});
  c.labels.clear();
  EXPECT_TRUE(VisiblePeople(c).empty());
}

TEST(ScorePatrolTest, CountsPeopleFoundAndFalseAlarms) {
  const std::vector<PersonLocation> people = {{1, 0, 0}, {2, 4, 0}, {3, 0, 4}, {4, 4, 4}};
  const MultiViewScore s = ScorePatrol({{0.3, 0.2}, {4.5, 0.1}, {2, 2}}, people);
  EXPECT_EQ(s.p, 4);
  EXPECT_EQ(s.tp, 2);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.p_seen, 0);  // no visibility given
  EXPECT_EQ(s.tp_seen, 0);
}

TEST(ScorePatrolTest, PeopleSeenCountsThoseVisibleInEnoughFrames) {
  const std::vector<PersonLocation> people = {{1, 0, 0}, {2, 4, 0}, {3, 0, 4}, {4, 4, 4}};
  // Person 1 found and seen in 12 frames, 2 found but seen in only 3 (a
  // detection can come from a frame the visibility rule does not count),
  // 3 seen in 5 and missed, 4 never seen.
  const std::vector<int> frames = {12, 3, 5, 0};
  const MultiViewScore s =
      ScorePatrol({{0.3, 0.2}, {4.5, 0.1}, {2, 2}}, people, 1.0, &frames, 5);
  EXPECT_EQ(s.p, 4);
  EXPECT_EQ(s.tp, 2);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.p_seen, 2);   // people 1 and 3 (5 frames is enough: inclusive)
  EXPECT_EQ(s.tp_seen, 1);  // person 1
}

TEST(PersonImageBoxTest, TheCountedPixelsBoxAndTheEdgesItTouches) {
  // A 10 x 6 image at 2 m; person 1 over columns 0..3, rows 2..5 (touching
  // the left and bottom edges), person 2 in the middle, one of person 2's
  // pixels out of range (not counted).
  PointCloud c;
  c.width = 10;
  c.height = 6;
  for (int v = 0; v < 6; ++v) {
    for (int u = 0; u < 10; ++u) {
      c.points.emplace_back(0.0f, 0.0f, 2.0f);
      uint32_t label = 0;
      if (u <= 3 && v >= 2) label = 1;
      if (u >= 5 && u <= 6 && v >= 2 && v <= 3) label = 2;
      c.labels.push_back(label);
    }
  }
  c.points[3 * 10 + 6].z() = 9.0f;  // person 2 at (6, 3): beyond 4.5 m
  ImageBox b = PersonImageBox(c, 1, {}, 1);
  EXPECT_EQ(b.u0, 0);
  EXPECT_EQ(b.u1, 3);
  EXPECT_EQ(b.v0, 2);
  EXPECT_EQ(b.v1, 5);
  EXPECT_TRUE(b.left && b.bottom);
  EXPECT_FALSE(b.right || b.top);
  b = PersonImageBox(c, 2, {}, 1);
  EXPECT_EQ(b.u0, 5);
  EXPECT_EQ(b.u1, 6);
  EXPECT_EQ(b.v0, 2);
  EXPECT_EQ(b.v1, 3);
  EXPECT_FALSE(b.left || b.right || b.top || b.bottom);
  // Nobody, an unorganised cloud, or labels of the wrong size: no box.
  EXPECT_EQ(PersonImageBox(c, 3).u0, -1);
  PointCloud flat = c;
  flat.height = 1;
  flat.width = 60;
  EXPECT_EQ(PersonImageBox(flat, 1).u0, -1);
  PointCloud bad = c;
  bad.labels.pop_back();
  EXPECT_EQ(PersonImageBox(bad, 1).u0, -1);
}

}  // namespace
}  // namespace floorwatch
