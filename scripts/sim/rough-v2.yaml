# A Kinect v2 whose noise model is drawn per sequence (each frame of a
# static one) over a wide range, for training only: how a time-of-flight
# camera's noise grows with range (sigma_exponent 1.5-2.2: noise goes with
# 1 / returned amplitude, r^-2 on dark or distant surfaces, less steep in
# bright rooms) and falls off with incidence (0.5-1.2), its level (the
# preset's 1.5 mm at 1 m scaled by 0.5-1.5 per sequence), the driver's
# edge-aware smoothing (0-1.5 px), and correlated error of 0.5-4 mm in
# 4-16 px cells. The presets' fixed model and the other training configs
# each stand for one sensor; this is domain randomisation around them, so
# the classifiers would not learn one noise level's look of a body
# (validation through another noise model lost 0.06-0.08). Not part of the
# default models' training data: model sets trained with it, three such
# folders added (v42) or every preset-sensor folder made with it (v43),
# were not better on validation nor through the held-out noise model
# (docs/results.md, "Previous round: one detection per body").
noise: {noise_scale_jitter: 0.5, sigma_exponent_max: 2.2, incidence_exponent_max: 1.2,
        lateral_smoothing_px: 0.0, lateral_smoothing_max_px: 1.5,
        correlated_sigma_1m_mm: 0.5, correlated_sigma_max_1m_mm: 4.0,
        correlated_cell_px: 4, correlated_cell_px_max: 16}
# As the other training configs: stairs more often, bodies of other builds.
scene: {staircase_probability: 0.8}
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
