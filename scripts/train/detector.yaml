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
classifier: {min_positive_neighbours: 3}
