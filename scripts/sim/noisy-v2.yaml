# A noisier, differently mounted time-of-flight sensor: a second noise level
# for training (more axial noise, more flying pixels and dropouts, a higher
# and more pitched mount than the presets).
sensor: {height_m: 1.30, height_jitter_m: 0.12, pitch_deg: -8, pitch_jitter_deg: 5}
noise: {sigma_1m_mm: 3.0, sigma_exponent: 1.7, flying_pixel_probability: 0.8,
        dropout_probability: 0.01, dark_dropout_probability: 0.5, noise_scale_jitter: 0.5,
        correlated_sigma_1m_mm: 2.0, correlated_sigma_max_1m_mm: 6.0,
        correlated_cell_px: 4, correlated_cell_px_max: 10}
# Training scenes hold stairs more often than the presets' 35 % (Lab A and
# apartments' living rooms): v24's models, trained with 35 %, still fired on
# the stairs of the validation apartments (docs/results.md).
scene: {staircase_probability: 0.8}
# Bodies of other builds and in clothes (body.max_*: padding all over, a
# belly, smooth bulges; docs/simulator.md): the presets' bodies are the one
# slim MakeHuman mesh, and the detector is to find other people too.
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
