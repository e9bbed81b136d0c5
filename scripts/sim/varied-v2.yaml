# The presets' Kinect v2 with its correlated error drawn per sequence (each
# frame of a static one) between 0.5 and 4 mm at 1 m, in cells of 4..12 px,
# instead of the fixed 1 mm in 8 px cells: used for the training split only,
# so the patch SVM does not learn that a rough surface is a body. The
# validation and test splits keep the presets' fixed sensor model.
noise: {correlated_sigma_1m_mm: 0.5, correlated_sigma_max_1m_mm: 4.0,
        correlated_cell_px: 4, correlated_cell_px_max: 12}
# Training scenes hold stairs more often than the presets' 35 % (Lab A and
# apartments' living rooms): v24's models, trained with 35 %, still fired on
# the stairs of the validation apartments (docs/results.md).
scene: {staircase_probability: 0.8}
# Bodies of other builds and in clothes (body.max_*: padding all over, a
# belly, smooth bulges; docs/simulator.md): the presets' bodies are the one
# slim MakeHuman mesh, and the detector is to find other people too.
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
