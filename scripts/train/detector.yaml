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
# The window outlier filter's threshold at mean + 0.05 std (the option's
# default is 0.0): 0.05-0.1 keep the points the stock
# StatisticalOutlierRemoval keeps best (`floorwatch bench
# --filter-agreement` on training frames, docs/performance.md); v33,
# trained with 0.05, is the set whose fast build stays within 0.01 of the
# stock-PCL build (docs/results.md, "Latest round").
classifier: {min_positive_neighbours: 3}
preprocess: {outlier_window_stddev_mul: 0.05}
