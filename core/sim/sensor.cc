#include "core/sim/sensor.h"

#include <algorithm>
#include <cmath>

#include "core/sim/random.h"

namespace floorwatch::sim {
namespace {

// A lattice value in [-1, 1] from integer coordinates (a 64-bit mix).
inline float LatticeValue(int64_t x, int64_t y, int64_t z, uint64_t seed) {
  uint64_t h = seed ^ (static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^
               (static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full) ^
               (static_cast<uint64_t>(z) * 0x165667B19E3779F9ull);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<float>(h >> 40) * (2.0f / 16777216.0f) - 1.0f;
}

// Smooth 3D value noise in about [-1, 1]: trilinear over the unit lattice
// with smoothstep weights, so its gradient is continuous.
float ValueNoise(const Eigen::Vector3f& p, uint64_t seed) {
  const float fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy), iz = static_cast<int64_t>(fz);
  auto smooth = [](float t) { return t * t * (3.0f - 2.0f * t); };
  const float ax = smooth(p.x() - fx), ay = smooth(p.y() - fy), az = smooth(p.z() - fz);
  float c[2][2];
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      const float v0 = LatticeValue(ix, iy + dy, iz + dz, seed);
      const float v1 = LatticeValue(ix + 1, iy + dy, iz + dz, seed);
      c[dz][dy] = v0 + ax * (v1 - v0);
    }
  }
  const float y0 = c[0][0] + ay * (c[0][1] - c[0][0]);
  const float y1 = c[1][0] + ay * (c[1][1] - c[1][0]);
  return y0 + az * (y1 - y0);
}

}  // namespace

CorrelatedError DrawCorrelatedError(const v1::SimNoiseOptions& n, Rng* rng) {
  CorrelatedError e{n.correlated_sigma_1m_mm(), n.correlated_cell_px()};
  if (n.correlated_sigma_1m_mm() > 0 && n.correlated_sigma_max_1m_mm() > n.correlated_sigma_1m_mm()) {
    const double lo = std::log(n.correlated_sigma_1m_mm()), hi = std::log(n.correlated_sigma_max_1m_mm());
    e.sigma_1m_mm = std::exp(lo + rng->Uniform() * (hi - lo));
  }
  if (n.correlated_cell_px_max() > n.correlated_cell_px()) {
    const int span = n.correlated_cell_px_max() - n.correlated_cell_px() + 1;
    e.cell_px = n.correlated_cell_px() + std::min(span - 1, static_cast<int>(rng->Uniform() * span));
  }
  e.lateral_smoothing_px = n.lateral_smoothing_px();
  if (n.lateral_smoothing_max_px() > n.lateral_smoothing_px()) {
    e.lateral_smoothing_px = rng->Uniform(n.lateral_smoothing_px(), n.lateral_smoothing_max_px());
  }
  e.sigma_exponent = n.sigma_exponent();
  if (n.sigma_exponent_max() > n.sigma_exponent()) {
    e.sigma_exponent = rng->Uniform(n.sigma_exponent(), n.sigma_exponent_max());
  }
  e.incidence_exponent = n.incidence_exponent();
  if (n.incidence_exponent_max() > n.incidence_exponent()) {
    e.incidence_exponent = rng->Uniform(n.incidence_exponent(), n.incidence_exponent_max());
  }
  return e;
}

float SurfaceReliefAt(const SurfaceRelief& relief, const Eigen::Vector3f& p_map, int geometry) {
  if (relief.amplitude_m <= 0.0f && relief.sag_amplitude_m <= 0.0f) return 0.0f;
  const uint64_t seed = 0x5EEDull + static_cast<uint64_t>(geometry) * 0x100000001B3ull;
  float d = 0.0f;
  if (relief.amplitude_m > 0.0f) {
    const float inv = 1.0f / std::max(1e-3f, relief.wavelength_m);
    // Two octaves: the main bumps and finer wrinkles at 2.7x the frequency.
    const float n = 0.8f * ValueNoise(p_map * inv, seed) + 0.4f * ValueNoise(p_map * (2.7f * inv), seed + 1);
    d += relief.amplitude_m * n;
  }
  if (relief.sag_amplitude_m > 0.0f) {
    d += relief.sag_amplitude_m * ValueNoise(p_map * (1.0f / std::max(1e-3f, relief.sag_wavelength_m)), seed + 2);
  }
  return d;
}

DepthSensor::DepthSensor(const v1::SimSensorOptions& s, const v1::SimNoiseOptions& noise)
    : intrinsics_{s.width(), s.height(), s.fx(), s.fy(), s.cx(), s.cy()}, noise_(noise) {}

void DepthSensor::Capture(const Renderer& renderer, const Pose& T_map_camera, uint64_t seed,
                          DepthImage* depth, LabelImage* labels) const {
  const CameraIntrinsics& k = intrinsics_;
  const size_t n = static_cast<size_t>(k.width) * k.height;
  Rng rng(seed);
  // Reused buffers (fresh 1 MB allocations per frame cost page faults).
  thread_local std::vector<float> z, ideal, out;
  thread_local std::vector<RayHit> primary;
  z.assign(n, 0.0f);      // depth before edge effects, metres
  ideal.assign(n, 0.0f);  // first-surface depth, for edge detection
  std::vector<uint16_t> lab(n, 0);
  const double sig_exp = noise_.sigma_exponent();
  const double inc_exp = noise_.incidence_exponent();
  auto pow_range = [sig_exp](double r) {
    return sig_exp == 1.5 ? r * std::sqrt(r) : (sig_exp == 2.0 ? r * r : std::pow(r, sig_exp));
  };
  auto pow_cos = [inc_exp](double c) {
    return inc_exp == 0.5 ? std::sqrt(c) : (inc_exp == 1.0 ? c : std::pow(c, inc_exp));
  };

  const Eigen::Matrix3f R = T_map_camera.linear().cast<float>();
  const Eigen::Vector3f o = T_map_camera.translation().cast<float>();
  const double deg = M_PI / 180.0;
  const double cos_graze_start = std::cos(noise_.grazing_start_deg() * deg);
  const double cos_graze_end = std::cos(noise_.grazing_end_deg() * deg);
  const float far = static_cast<float>(noise_.far_range_m());
  const bool noisy = noise_enabled_;

  renderer.CastPrimary(k, T_map_camera, far * 1.05f, &primary);
  RayHit hit;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      const Eigen::Vector3f d_cam(static_cast<float>((u - k.cx) / k.fx),
                                  static_cast<float>((v - k.cy) / k.fy), 1.0f);
      const Eigen::Vector3f d = R * d_cam;
      const float dlen = d.norm();
      // t is the depth z because d_cam.z == 1; range = t * |d|.
      float t_near = 1e-3f;
      float zt = 0.0f;
      int geom = -1;
      float cosi = 1.0f;
      bool glass_noise = false;
      for (int layer = 0; layer < 4; ++layer) {
        if (layer == 0) {
          hit = primary[i];
          if (hit.geometry < 0 || hit.t * dlen > far * 1.05f) {
            geom = -1;
            break;
          }
        } else if (!renderer.Intersect(o, d, t_near, far / dlen * 1.05f, &hit)) {
          geom = -1;
          break;
        }
        if (layer == 0) ideal[i] = hit.t;
        const SurfaceInfo& s = renderer.surface(hit.geometry);
        if (s.material == Material::kGlass && noisy) {
          const double r = rng.Uniform();
          if (r < noise_.glass_pass_probability()) {
            t_near = hit.t + 0.01f;
            continue;
          }
          if (r < noise_.glass_pass_probability() + noise_.glass_noise_probability()) {
            zt = hit.t + static_cast<float>(rng.Uniform(-1.0, 1.0) * noise_.glass_noise_m());
            geom = hit.geometry;
            glass_noise = true;
            break;
          }
          geom = -1;
          break;
        }
        zt = hit.t;
        geom = hit.geometry;
        cosi = std::abs(hit.normal.dot(d)) / dlen;
        // The surface's static relief is geometry, not noise: also in
        // noise-free renders. Displaced along the ray (range), so depth
        // changes by the displacement / |d|.
        if (s.relief.amplitude_m > 0.0f) {
          zt += SurfaceReliefAt(s.relief, o + d * zt, geom) / dlen;
        }
        break;
      }
      if (geom < 0 || zt <= 0.0f) continue;
      const double range = zt * dlen;
      if (range < noise_.min_range_m() || range > noise_.far_range_m()) continue;
      double sigma_mult = 1.0;
      if (noisy) {
        if (range > noise_.max_range_m()) {
          const double f = (range - noise_.max_range_m()) /
                           std::max(1e-6, noise_.far_range_m() - noise_.max_range_m());
          const double p = 1.0 - f * (1.0 - noise_.far_return_probability());
          if (!rng.Bernoulli(p)) continue;
          sigma_mult *= noise_.far_sigma_multiplier();
        }
        if (!glass_noise) {
          if (cosi < cos_graze_end) continue;
          if (cosi < cos_graze_start) {
            const double f = (cos_graze_start - cosi) / std::max(1e-6, cos_graze_start - cos_graze_end);
            if (rng.Bernoulli(f)) continue;
          }
        }
        if (rng.Bernoulli(noise_.dropout_probability())) continue;
        const Material m = renderer.surface(geom).material;
        if (m == Material::kDark) {
          if (rng.Bernoulli(noise_.dark_dropout_probability())) continue;
          sigma_mult *= noise_.dark_sigma_multiplier();
        } else if (m == Material::kSpecular) {
          if (rng.Bernoulli(noise_.specular_dropout_probability())) continue;
          if (rng.Bernoulli(noise_.specular_multipath_probability())) {
            zt += static_cast<float>(rng.Uniform() * noise_.specular_error_m() / dlen);
          }
        }
        const double c = std::max(0.1, static_cast<double>(cosi));
        const double sigma_m = 1e-3 * noise_.sigma_1m_mm() * noise_scale_ *
                               pow_range(range) * sigma_mult / pow_cos(c);
        zt += static_cast<float>(rng.Normal() * sigma_m / dlen);
      }
      z[i] = zt;
      lab[i] = glass_noise ? 0 : renderer.surface(geom).label;
    }
  }

  // Correlated error: two octaves of a bilinearly interpolated Gaussian grid
  // over the image (cells of c and 3c pixels), scaled like the axial noise.
  if (noisy && noise_.correlated_sigma_1m_mm() > 0) {
    const int c0 = std::max(2, noise_.correlated_cell_px());
    thread_local std::vector<float> field;
    field.assign(n, 0.0f);
    const int cells[2] = {c0, 3 * c0};
    const float weight[2] = {0.8f, 0.6f};  // sum of squares 1: unit variance
    for (int oct = 0; oct < 2; ++oct) {
      const int c = cells[oct];
      const int gw = k.width / c + 2, gh = k.height / c + 2;
      std::vector<float> grid(static_cast<size_t>(gw) * gh);
      for (float& g : grid) g = static_cast<float>(rng.Normal());
      for (int v = 0; v < k.height; ++v) {
        const float fv = static_cast<float>(v) / c;
        const int gv = static_cast<int>(fv);
        const float av = fv - gv;
        for (int u = 0; u < k.width; ++u) {
          const float fu = static_cast<float>(u) / c;
          const int gu = static_cast<int>(fu);
          const float au = fu - gu;
          const float* g0 = &grid[static_cast<size_t>(gv) * gw + gu];
          const float* g1 = g0 + gw;
          const float val = (1 - av) * ((1 - au) * g0[0] + au * g0[1]) + av * ((1 - au) * g1[0] + au * g1[1]);
          field[static_cast<size_t>(v) * k.width + u] += weight[oct] * val;
        }
      }
    }
    const double base = 1e-3 * noise_.correlated_sigma_1m_mm() * noise_scale_;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const size_t i = static_cast<size_t>(v) * k.width + u;
        if (z[i] <= 0.0f) continue;
        const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
        const double dlen = std::sqrt(x * x + y * y + 1.0);
        const double range = z[i] * dlen;
        z[i] += static_cast<float>(field[i] * base * pow_range(range) / dlen);
      }
    }
  }

  // Lateral smoothing (structured light's block matching): an edge-aware
  // Gaussian, one pass along rows then one along columns, over neighbours
  // whose depth is within `edge` (relative) of the pixel's.
  if (noisy && noise_.lateral_smoothing_px() > 0) {
    const double sigma = noise_.lateral_smoothing_px();
    const int radius = std::max(1, static_cast<int>(std::ceil(2.5 * sigma)));
    std::vector<float> w(radius + 1);
    for (int d = 0; d <= radius; ++d) w[d] = static_cast<float>(std::exp(-0.5 * d * d / (sigma * sigma)));
    const float edge = static_cast<float>(noise_.lateral_smoothing_edge());
    std::vector<float> tmp(n, 0.0f);
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<float>& src = pass == 0 ? z : tmp;
      std::vector<float>& dst = pass == 0 ? tmp : z;
      const int len = pass == 0 ? k.width : k.height, lines = pass == 0 ? k.height : k.width;
      const size_t step = pass == 0 ? 1 : static_cast<size_t>(k.width);
      for (int line = 0; line < lines; ++line) {
        const size_t base = pass == 0 ? static_cast<size_t>(line) * k.width : static_cast<size_t>(line);
        for (int a = 0; a < len; ++a) {
          const size_t i = base + a * step;
          const float zi = src[i];
          if (zi <= 0.0f) {
            dst[i] = zi;
            continue;
          }
          const float tol = edge * zi;
          float sum = 0.0f, wsum = 0.0f;
          for (int d = -radius; d <= radius; ++d) {
            const int b = a + d;
            if (b < 0 || b >= len) continue;
            const float zj = src[base + b * step];
            if (zj <= 0.0f || std::abs(zj - zi) > tol) continue;
            sum += w[std::abs(d)] * zj;
            wsum += w[std::abs(d)];
          }
          dst[i] = sum / wsum;
        }
      }
    }
  }

  // Flying pixels: mixes across depth edges of the first-surface depth.
  if (noisy && noise_.flying_pixel_probability() > 0) {
    const float edge = static_cast<float>(noise_.flying_edge_m());
    out = z;
    for (int v = 1; v + 1 < k.height; ++v) {
      for (int u = 1; u + 1 < k.width; ++u) {
        const size_t i = static_cast<size_t>(v) * k.width + u;
        if (z[i] <= 0.0f) continue;
        const size_t nb[4] = {i - 1, i + 1, i - k.width, i + k.width};
        float best = 0.0f;
        float other = 0.0f;
        for (size_t j : nb) {
          if (ideal[j] <= 0.0f) continue;
          const float diff = std::abs(ideal[j] - ideal[i]);
          if (diff > edge && diff > best) {
            best = diff;
            other = ideal[j];
          }
        }
        if (best <= 0.0f || !rng.Bernoulli(noise_.flying_pixel_probability())) continue;
        const float a = static_cast<float>(rng.Uniform(0.1, 0.9));
        out[i] = z[i] + a * (other - z[i]);
        if (std::abs(out[i] - z[i]) > 0.05f) lab[i] = 0;
      }
    }
    z.swap(out);
  }

  // Structured-light quantisation: 1/z in steps of equal disparity.
  if (noisy && noise_.disparity_step_per_m() > 0) {
    const double q = noise_.disparity_step_per_m();
    for (size_t i = 0; i < n; ++i) {
      if (z[i] <= 0.0f) continue;
      const double steps = std::round(1.0 / (q * z[i]));
      z[i] = steps > 0 ? static_cast<float>(1.0 / (steps * q)) : 0.0f;
    }
  }

  depth->intrinsics = k;
  depth->depth_scale = 0.001;
  depth->data.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (z[i] <= 0.0f) {
      lab[i] = 0;
      continue;
    }
    const long mm = std::lround(static_cast<double>(z[i]) * 1000.0);
    if (mm <= 0 || mm > 65535) {
      lab[i] = 0;
      continue;
    }
    depth->data[i] = static_cast<uint16_t>(mm);
  }
  if (labels) {
    labels->width = k.width;
    labels->height = k.height;
    labels->data = std::move(lab);
  }
}

}  // namespace floorwatch::sim
