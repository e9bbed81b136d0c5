# A Kinect v1-like structured-light sensor (640x480, 57 deg FOV) on a lower
# mount: used for a share of the training data so the models see a second
# sensor and noise model (axial sigma ~ r^2, as the disparity quantisation of
# structured light), not only the Kinect v2 the presets default to. The
# correlated error is drawn per sequence between 2 and 8 mm at 1 m in cells
# of 4..10 px: the real Kinect v1 captures' voxel-normal spread within a
# patch (median 3.1 deg on upright surfaces, 5.4 on level ones at
# 0.15..0.66 m) is that of about 6 mm in 6 px cells (docs/simulator.md).
# Lateral smoothing (block matching rounds corners over a few pixels) is
# drawn per sequence between 0.5 and 2.5 px.
sensor: {width: 640, height: 480, fx: 525, fy: 525, cx: 319.5, cy: 239.5,
         height_m: 0.95, height_jitter_m: 0.15, pitch_deg: -10, pitch_jitter_deg: 6}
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
