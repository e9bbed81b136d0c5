# Bodies of other builds and in clothes for the validation and test
# checks (val/*-bodies, test/lab-b-bodies): the presets' rooms and
# furniture of the same seeds; thicker bodies move some placements of people
# and so the robot's paths (body.max_*: docs/simulator.md). How a model set
# copes with bodies unlike the slim MakeHuman mesh; the test folder is
# never used for training or for choosing anything.
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
