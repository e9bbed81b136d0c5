# Detector options the default models are trained with
# (scripts/train-default-models.sh passes this file to `floorwatch train
# --config`). Training writes them to the models' metadata.yaml as
# `detector`, and the detectors apply them whenever those models are loaded;
# options set explicitly by the caller still win.
#
# Beyond the paper: a positive patch needs 3 positive neighbours within
# 0.5 m, not 5. Half of the visible person-frames of a patrol show fewer
# than 10 patches of the person (partly hidden, at the edge of the view);
# with the paper's 5 and a cluster SVM trained on them, 20 % of the people
# seen through 6-9 patches were found, with 3 and a cluster SVM trained on
# what 3 lets through, 50 % (validation Lab A, docs/results.md).
#
# Before v38 the window outlier filter's threshold was mean + 0.05 std of
# the unnormalised statistic (the option's default is 0.0): 0.05-0.1 keep
# the points the stock StatisticalOutlierRemoval keeps best (`floorwatch
# bench --filter-agreement`, docs/performance.md); v33 was trained so.
#
# The outlier test normalised by range (preprocess.outlier_range_normalised,
# docs/detector.md): a point's mean neighbour distance is divided by its
# depth before the test, so far surfaces are no longer removed wholesale
# (with the paper's test no lying person beyond 3.5-4 m kept a patch).
# The threshold is mean + 0.5 std of the normalised statistic, chosen
# anew: on the validation split, with v33's models, 0.5 and 1.0 scored
# 0.815 and 0.825 single-view F0.5 against 0.804 unnormalised; trained
# with them, 0.5 (v38, the default models) 0.820 with no real frame fired
# on, 1.0 (v39) 0.833 but 2 of the 7 real frames (docs/results.md).
classifier: {min_positive_neighbours: 3}
preprocess: {outlier_window_stddev_mul: 0.5, outlier_range_normalised: true}
