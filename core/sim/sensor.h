// The simulated Kinect v2 depth camera: casts one ray per pixel through a
// Renderer's scene and applies the time-of-flight error model of
// SimNoiseOptions (proto/floorwatch/v1/sim_options.proto):
//   * axial noise sigma = sigma_1m_mm * r^sigma_exponent (r = range, m),
//     growing with the incidence angle; quantisation to 1 mm;
//   * no return nearer than min_range_m; between max_range_m and
//     far_range_m returns get rarer and noisier; none beyond;
//   * dropouts at grazing incidence, on dark and specular materials
//     (specular ones also give multipath errors), isolated random dropouts;
//   * glass: the ray passes through, or returns a noisy depth, or nothing;
//   * flying pixels at depth edges (a mix of the two depths);
//   * a spatially correlated error field (surfaces are not perfectly flat
//     in real depth images) and, optionally, structured-light disparity
//     quantisation.
//
// Output: DepthImage (uint16 mm, z along the optical axis, 0 = no return)
// and LabelImage (the label of the surface that produced each return; 0
// where there is no return, on glass noise and on flying pixels that moved
// off the surface).
//
//   DepthSensor sensor(options.sensor(), options.noise());
//   sensor.Capture(renderer, T_map_camera, frame_seed, &depth, &labels);
#ifndef FLOORWATCH_CORE_SIM_SENSOR_H_
#define FLOORWATCH_CORE_SIM_SENSOR_H_

#include <cstdint>

#include "core/geometry/types.h"
#include "core/sim/random.h"
#include "core/sim/renderer.h"
#include "floorwatch/v1/sim_options.pb.h"

namespace floorwatch::sim {

// The displacement (metres, along the viewing ray) that a surface's static
// relief adds at map point p of geometry `geometry` (SurfaceRelief, mesh.h).
// Deterministic: the same point of the same geometry always gets the same
// value, so the bumps are fixed to the surface across frames.
float SurfaceReliefAt(const SurfaceRelief& relief, const Eigen::Vector3f& p_map, int geometry);

// The correlated error of one sequence: the options' fixed values, or drawn
// from their ranges (correlated_sigma_max_1m_mm: log-uniform sigma;
// correlated_cell_px_max: uniform cell size). Draws from `rng` only for a
// range that is on, so data made without randomisation is unchanged.
struct CorrelatedError {
  double sigma_1m_mm = 0;
  int cell_px = 8;
  double lateral_smoothing_px = 0;  // drawn the same way (lateral_smoothing_max_px)
  double sigma_exponent = 1.5;      // and these (sigma_exponent_max, incidence_exponent_max)
  double incidence_exponent = 0.5;
};
CorrelatedError DrawCorrelatedError(const v1::SimNoiseOptions& noise, Rng* rng);

class DepthSensor {
 public:
  DepthSensor(const v1::SimSensorOptions& sensor, const v1::SimNoiseOptions& noise);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // Scales the axial noise (per-sequence noise randomisation).
  void set_noise_scale(double s) { noise_scale_ = s; }
  // Overrides the correlated error's sigma at 1 m (mm) and cell size (px)
  // of the options (per-sequence randomisation).
  // Overrides the lateral smoothing's sigma, pixels (0 = off).
  void set_lateral_smoothing(double px) { noise_.set_lateral_smoothing_px(px); }
  // Overrides the axial noise's range and incidence exponents.
  void set_exponents(double sigma_exponent, double incidence_exponent) {
    noise_.set_sigma_exponent(sigma_exponent);
    noise_.set_incidence_exponent(incidence_exponent);
  }
  void set_correlated(double sigma_1m_mm, int cell_px) {
    noise_.set_correlated_sigma_1m_mm(sigma_1m_mm);
    noise_.set_correlated_cell_px(cell_px);
  }
  // When false, Capture gives the ideal depth (only range limits and mm
  // quantisation): for tests and ground-truth renders.
  void set_noise_enabled(bool on) { noise_enabled_ = on; }

  // Renders one frame from T_map_camera (optical frame in the map frame).
  // `seed` drives every random draw of this frame. `labels` may be null.
  void Capture(const Renderer& renderer, const Pose& T_map_camera, uint64_t seed,
               DepthImage* depth, LabelImage* labels) const;

 private:
  CameraIntrinsics intrinsics_;
  v1::SimNoiseOptions noise_;
  double noise_scale_ = 1.0;
  bool noise_enabled_ = true;
};

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_SENSOR_H_
