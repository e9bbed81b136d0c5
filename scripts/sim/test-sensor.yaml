# A Kinect v2 with a noise model unlike every training config, for the
# validation and test checks val/*-sensor and test/*-sensor (the presets'
# rooms, bodies and mount of the same seeds, so each folder pairs frame by
# frame with its preset folder and the difference is the noise alone).
# Beyond the training range: quadratic axial noise, stronger falloff with
# incidence and an earlier grazing dropout, correlated error in larger
# cells (14 px; training draws 4-12), lateral smoothing on every sequence,
# twice the random dropouts. Never used for training or for choosing
# anything on the test side.
noise: {sigma_1m_mm: 2.2, sigma_exponent: 2.0, far_sigma_multiplier: 3.0,
        incidence_exponent: 1.0, grazing_start_deg: 65, grazing_end_deg: 84,
        dropout_probability: 0.006, flying_pixel_probability: 0.7, flying_edge_m: 0.05,
        correlated_sigma_1m_mm: 2.5, correlated_cell_px: 14, lateral_smoothing_px: 1.0}
