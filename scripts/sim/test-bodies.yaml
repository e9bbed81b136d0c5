# The test split's Lab B patrols (seed 2001) with bodies of other builds
# and in clothes: the same rooms, people, poses and robot paths, only the
# bodies' surfaces differ (body.max_*: docs/simulator.md). A check of how a
# model set copes with bodies unlike the slim MakeHuman mesh; never for
# training or for choosing anything.
body: {max_padding_m: 0.04, max_belly_m: 0.12, max_bulge_m: 0.025}
