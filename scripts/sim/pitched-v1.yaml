# The Kinect v1-like camera of kinect-v1.yaml on a low mount pitched well
# down (0.80 +- 0.2 m up, -25 +- 10 deg): furniture and clutter seen from
# above, as a robot with a head-down camera sees them. Training only: the
# presets' mounts look nearly level (-10 +- 6 deg at most), so seat tops,
# box lids and shelves never filled the view.
sensor: {width: 640, height: 480, fx: 525, fy: 525, cx: 319.5, cy: 239.5,
         height_m: 0.80, height_jitter_m: 0.2, pitch_deg: -25, pitch_jitter_deg: 10}
noise: {sigma_1m_mm: 2.8, sigma_exponent: 2.0, max_range_m: 4.0,
        flying_pixel_probability: 0.7, dropout_probability: 0.01, noise_scale_jitter: 0.4,
        correlated_sigma_1m_mm: 2.0, correlated_sigma_max_1m_mm: 8.0,
        correlated_cell_px: 4, correlated_cell_px_max: 10, disparity_step_per_m: 0.0029,
        lateral_smoothing_px: 0.5, lateral_smoothing_max_px: 2.5}
# Training scenes hold stairs more often than the presets' 35 % (Lab A and
# apartments' living rooms): v24's models, trained with 35 %, still fired on
# the stairs of the validation apartments (docs/results.md).
scene: {staircase_probability: 0.8}
# Bodies of other builds and in clothes (body.max_*: padding all over, a
# belly, smooth bulges; docs/simulator.md): the presets' bodies are the one
# slim MakeHuman mesh, and the detector is to find other people too.
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
