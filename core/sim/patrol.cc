#include "core/sim/patrol.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::sim {
namespace {

using Cell = std::pair<int, int>;  // col, row

bool Blocked(const OccupancyMap& g, int c, int r) { return !g.InBounds(c, r) || g.at(c, r) != 0; }

bool LineOfSight(const OccupancyMap& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (g.resolution * 0.5))));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
    int c, r;
    if (!g.WorldToCell(p.x(), p.y(), &c, &r) || g.at(c, r) != 0) return false;
  }
  return true;
}

// A* on 8 neighbours; empty when unreachable.
std::vector<Cell> AStar(const OccupancyMap& g, Cell s, Cell t) {
  const int W = g.width, H = g.height;
  auto idx = [W](int c, int r) { return static_cast<size_t>(r) * W + c; };
  std::vector<float> cost(static_cast<size_t>(W) * H, 1e30f);
  std::vector<int> parent(static_cast<size_t>(W) * H, -1);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](int c, int r) { return std::hypot(static_cast<float>(c - t.first), static_cast<float>(r - t.second)); };
  cost[idx(s.first, s.second)] = 0;
  open.emplace(h(s.first, s.second), static_cast<int>(idx(s.first, s.second)));
  const int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int goal = static_cast<int>(idx(t.first, t.second));
  while (!open.empty()) {
    auto [f, i] = open.top();
    open.pop();
    if (i == goal) break;
    const int c = i % W, r = i / W;
    if (f - h(c, r) > cost[i] + 1e-3f) continue;
    for (int k = 0; k < 8; ++k) {
      const int nc = c + dc[k], nr = r + dr[k];
      if (Blocked(g, nc, nr)) continue;
      if (k >= 4 && (Blocked(g, c + dc[k], r) || Blocked(g, c, r + dr[k]))) continue;
      const float nc_cost = cost[i] + (k < 4 ? 1.0f : 1.41421356f);
      const size_t j = idx(nc, nr);
      if (nc_cost < cost[j]) {
        cost[j] = nc_cost;
        parent[j] = i;
        open.emplace(nc_cost + h(nc, nr), static_cast<int>(j));
      }
    }
  }
  std::vector<Cell> path;
  if (parent[goal] < 0 && goal != static_cast<int>(idx(s.first, s.second))) return path;
  for (int i = goal; i >= 0; i = parent[i]) path.emplace_back(i % W, i / W);
  std::reverse(path.begin(), path.end());
  return path;
}

// Free distance from p along direction `heading` in the raw grid, up to max_m.
double SightDistance(const OccupancyMap& g, const Eigen::Vector2d& p, double heading, double max_m) {
  const Eigen::Vector2d d(std::cos(heading), std::sin(heading));
  for (double s = 0; s < max_m; s += g.resolution) {
    const Eigen::Vector2d q = p + d * s;
    int c, r;
    if (!g.WorldToCell(q.x(), q.y(), &c, &r) || g.at(c, r) != 0) return s;
  }
  return max_m;
}

double WrapAngle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

OccupancyMap InflateObstacles(const OccupancyMap& grid, double radius_m) {
  OccupancyMap out = grid;
  const int rad = static_cast<int>(std::ceil(radius_m / grid.resolution));
  std::vector<std::pair<int, int>> disk;
  for (int dr = -rad; dr <= rad; ++dr) {
    for (int dc = -rad; dc <= rad; ++dc) {
      if (std::hypot(dc, dr) * grid.resolution <= radius_m) disk.emplace_back(dc, dr);
    }
  }
  std::fill(out.data.begin(), out.data.end(), 0);
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      if (grid.at(c, r) == 0) continue;
      for (const auto& [dc, dr] : disk) {
        if (out.InBounds(c + dc, r + dr)) out.at(c + dc, r + dr) = OccupancyMap::kOccupied;
      }
    }
  }
  // The border of the grid is never free.
  for (int c = 0; c < out.width; ++c) out.at(c, 0) = out.at(c, out.height - 1) = OccupancyMap::kOccupied;
  for (int r = 0; r < out.height; ++r) out.at(0, r) = out.at(out.width - 1, r) = OccupancyMap::kOccupied;
  return out;
}

Pose CameraPose(double x, double y, double yaw, double height_m, double pitch_deg, double roll_deg) {
  Eigen::Matrix3d base_optical;
  // Columns: optical x (right) = -y_base, optical y (down) = -z_base,
  // optical z (forward) = x_base.
  base_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const double d = M_PI / 180.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-pitch_deg * d, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll_deg * d, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix() *
                            base_optical;
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x, y, height_m);
  return T;
}

absl::StatusOr<PatrolPlan> PlanPatrol(const OccupancyMap& grid,
                                      const std::vector<Eigen::Vector2d>& poi,
                                      const v1::SimPatrolOptions& opt, int frames, Rng* rng) {
  if (opt.frame_rate_hz() <= 0 || opt.min_speed_mps() <= 0 || opt.max_speed_mps() < opt.min_speed_mps() ||
      opt.turn_rate_radps() <= 0) {
    return absl::InvalidArgumentError("patrol: frame_rate_hz, speeds and turn_rate_radps must be positive, min <= max");
  }
  const OccupancyMap g = InflateObstacles(grid, opt.robot_radius_m());
  // Largest connected free component.
  const int W = g.width, H = g.height;
  std::vector<int> comp(static_cast<size_t>(W) * H, -1);
  int best = -1;
  size_t best_size = 0;
  int n_comp = 0;
  std::vector<std::vector<int>> members;
  for (int start = 0; start < W * H; ++start) {
    if (comp[start] >= 0 || g.data[start] != 0) continue;
    std::vector<int> cells;
    std::queue<int> q;
    q.push(start);
    comp[start] = n_comp;
    while (!q.empty()) {
      const int i = q.front();
      q.pop();
      cells.push_back(i);
      const int c = i % W, r = i / W;
      const int nb[4][2] = {{c + 1, r}, {c - 1, r}, {c, r + 1}, {c, r - 1}};
      for (const auto& n : nb) {
        if (Blocked(g, n[0], n[1])) continue;
        const int j = n[1] * W + n[0];
        if (comp[j] >= 0) continue;
        comp[j] = n_comp;
        q.push(j);
      }
    }
    if (cells.size() > best_size) {
      best_size = cells.size();
      best = n_comp;
    }
    members.push_back(std::move(cells));
    ++n_comp;
  }
  if (best < 0 || best_size * g.resolution * g.resolution < 3.0) {
    return absl::FailedPreconditionError("patrol: less than 3 m^2 of reachable free space");
  }
  const std::vector<int>& free_cells = members[best];
  auto centre = [&](int i) { return g.CellCenter(i % W, i / W); };
  auto random_cell = [&]() { return free_cells[rng->UniformInt(0, static_cast<int>(free_cells.size()) - 1)]; };
  auto near_cell = [&](const Eigen::Vector2d& p) {
    for (int k = 0; k < 200; ++k) {
      const int i = random_cell();
      const double d = (centre(i) - p).norm();
      if (d >= 1.2 && d <= 3.0) return i;
    }
    return random_cell();
  };
  // A level sensor 1.16 m up sees the floor only beyond about 2 m: prefer
  // goals the robot reaches looking into open space, not at a near wall.
  auto pick_goal = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& target) {
    int best_cell = -1;
    double best_score = -1;
    for (int k = 0; k < 30; ++k) {
      const int i = std::isnan(target.x()) ? random_cell() : near_cell(target);
      const Eigen::Vector2d c = centre(i);
      if ((c - from).norm() < 0.8) continue;
      const double heading = std::atan2(c.y() - from.y(), c.x() - from.x());
      // Open view on arrival, and a real move rather than a shuffle.
      const double score = std::min(SightDistance(grid, c, heading, 6.0), 3.5) +
                           0.5 * std::min((c - from).norm(), 3.0) + rng->Uniform(0, 0.2);
      if (score > best_score) {
        best_score = score;
        best_cell = i;
      }
    }
    return best_cell;
  };

  PatrolPlan plan;
  const double dt = 1.0 / opt.frame_rate_hz();
  const double duration = frames * dt;
  // Start where the robot looks into the most open space.
  int cur = random_cell();
  double yaw = 0.0, best_sight = -1.0;
  for (int k = 0; k < 40; ++k) {
    const int i = random_cell();
    const double h = rng->Uniform(-M_PI, M_PI);
    const double sight = SightDistance(grid, centre(i), h, 6.0);
    if (sight > best_sight) {
      best_sight = sight;
      cur = i;
      yaw = h;
    }
  }
  Eigen::Vector2d pos = centre(cur);
  double t = 0.0;
  // Keyframes of piecewise-linear motion.
  std::vector<RobotState> keys = {{0.0, pos.x(), pos.y(), yaw, false}};
  plan.path.push_back(pos);
  std::vector<Eigen::Vector2d> pending;
  int failures = 0;
  while (t < duration + dt && failures < 50) {
    if (pending.empty()) {
      for (const auto& p : poi) pending.push_back(p);
      const int extra = rng->UniformInt(1, 3);
      for (int k = 0; k < extra; ++k) pending.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0);
      for (size_t k = pending.size(); k > 1; --k) std::swap(pending[k - 1], pending[rng->UniformInt(0, static_cast<int>(k) - 1)]);
    }
    const Eigen::Vector2d target = pending.back();
    pending.pop_back();
    const int goal = pick_goal(pos, target);
    if (goal < 0) {
      ++failures;
      continue;
    }
    const auto cells = AStar(g, {cur % W, cur / W}, {goal % W, goal / W});
    if (cells.size() < 2) {
      ++failures;
      continue;
    }
    // Shorten by line of sight.
    std::vector<Eigen::Vector2d> pts;
    for (const auto& c : cells) pts.push_back(g.CellCenter(c.first, c.second));
    std::vector<Eigen::Vector2d> shortcut = {pts.front()};
    size_t i = 0;
    while (i + 1 < pts.size()) {
      size_t j = pts.size() - 1;
      while (j > i + 1 && !LineOfSight(g, pts[i], pts[j])) --j;
      shortcut.push_back(pts[j]);
      i = j;
    }
    for (size_t k = 1; k < shortcut.size(); ++k) {
      const Eigen::Vector2d d = shortcut[k] - pos;
      const double len = d.norm();
      if (len < 1e-6) continue;
      const double heading = std::atan2(d.y(), d.x());
      const double turn = WrapAngle(heading - yaw);
      t += std::abs(turn) / opt.turn_rate_radps();
      yaw += turn;
      keys.push_back({t, pos.x(), pos.y(), yaw, false});
      const double v = rng->Uniform(opt.min_speed_mps(), opt.max_speed_mps());
      t += len / v;
      pos = shortcut[k];
      keys.push_back({t, pos.x(), pos.y(), yaw, true});
      plan.path.push_back(pos);
    }
    // At a point of interest the robot turns to look at it before the pause
    // (it arrives facing its direction of travel, often away from it).
    if (!std::isnan(target.x()) && (target - pos).norm() > 1e-3) {
      const double turn = WrapAngle(std::atan2(target.y() - pos.y(), target.x() - pos.x()) - yaw);
      t += std::abs(turn) / opt.turn_rate_radps();
      yaw += turn;
      keys.push_back({t, pos.x(), pos.y(), yaw, false});
    }
    t += opt.waypoint_pause_s();
    keys.push_back({t, pos.x(), pos.y(), yaw, false});
    plan.waypoints.push_back(pos);
    cur = goal;
    failures = 0;
  }
  if (t < duration) {
    // Could not move any more: stay at the last place (still a valid path).
    keys.push_back({duration + dt, pos.x(), pos.y(), yaw, false});
  }
  size_t k = 0;
  for (int f = 0; f < frames; ++f) {
    const double tf = f * dt;
    while (k + 2 < keys.size() && keys[k + 1].t <= tf) ++k;
    const RobotState& a = keys[k];
    const RobotState& b = keys[std::min(k + 1, keys.size() - 1)];
    const double span = b.t - a.t;
    const double s = span > 1e-9 ? std::clamp((tf - a.t) / span, 0.0, 1.0) : 1.0;
    RobotState st;
    st.t = tf;
    st.x = a.x + s * (b.x - a.x);
    st.y = a.y + s * (b.y - a.y);
    st.yaw = WrapAngle(a.yaw + s * (b.yaw - a.yaw));
    st.driving = b.driving && span > 1e-9;
    plan.states.push_back(st);
  }
  return plan;
}

}  // namespace floorwatch::sim
