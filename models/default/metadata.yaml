# Written by floorwatch train.
feature_version: 1
git_revision: cc79abc  # the revision the training binary was built from (its build reported a stale 2c9495a; fixed in 1d41350)
command: "floorwatch train --data out/v11/data/train/part1 --data out/v11/data/train/part1-k1 --data out/v11/data/train/part1-noisy --data out/v11/data/train/lab-a --data out/v11/data/train/lab-a-noisy --data out/v11/data/train/apartments --data out/v11/data/train/apartments-k1 --out out/v11/models --stride 2 --cv-samples 2000 --seed 1"
trained_at: 2026-12-15T03:53:17Z
training_seconds: 127.7
seed: 1
frames: 1984
frame_stride: 2
datasets:
  - "out/v11/data/train/part1"
  - "out/v11/data/train/part1-k1"
  - "out/v11/data/train/part1-noisy"
  - "out/v11/data/train/lab-a"
  - "out/v11/data/train/lab-a-noisy"
  - "out/v11/data/train/apartments"
  - "out/v11/data/train/apartments-k1"
sequences: 11
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00, hard_negative_share: 0.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_crossfit_folds: 3}
cluster_decision_offsets: [0]
patch:
  samples: 245647
  positives: 25520
  used: 12000
  used_positives: 6000
  hard_negatives: 0
  C: 2
  gamma: 0.5
  training_fit: {accuracy: 0.9360, precision: 0.9207, recall: 0.9542, f05: 0.9272}
  cross_validation:
    samples: 2000
    best: {C: 2, gamma: 0.5, accuracy: 0.9055, precision: 0.8972, recall: 0.9160, f05: 0.9009}
    top: {C: 8, gamma: 0.5, f05: 0.9049}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6760, f05: 0.6780}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8280, f05: 0.8330}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8650, f05: 0.8721}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8435, f05: 0.8263}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.4190, f05: 0.4210}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6525, f05: 0.6546}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7790, f05: 0.7833}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8655, f05: 0.8676}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8850, f05: 0.8888}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8745, f05: 0.8666}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6960, f05: 0.6732}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6470, f05: 0.6487}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7235, f05: 0.7257}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8565, f05: 0.8601}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8885, f05: 0.8850}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8935, f05: 0.8946}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8875, f05: 0.8869}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8025, f05: 0.7650}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6465, f05: 0.6482}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7035, f05: 0.7037}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8320, f05: 0.8396}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8850, f05: 0.8817}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8995, f05: 0.8945}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.9055, f05: 0.9009}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8950, f05: 0.8941}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8257}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4185, f05: 0.4206}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6455, f05: 0.6471}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6995, f05: 0.6992}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8055, f05: 0.8135}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8830, f05: 0.8793}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.9025, f05: 0.8941}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.9060, f05: 0.8998}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.9080, f05: 0.9049}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8855, f05: 0.8887}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6455, f05: 0.6471}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6965, f05: 0.6961}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7890, f05: 0.7970}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8690, f05: 0.8694}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8985, f05: 0.8902}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.9115, f05: 0.9046}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.9060, f05: 0.8994}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.9045, f05: 0.8999}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8775, f05: 0.8810}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6950, f05: 0.6946}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7790, f05: 0.7865}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8565, f05: 0.8574}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8875, f05: 0.8832}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.9070, f05: 0.8995}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.9085, f05: 0.9003}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.9060, f05: 0.8994}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8785, f05: 0.8787}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8755, f05: 0.8790}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7820, f05: 0.7902}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8535, f05: 0.8544}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8705, f05: 0.8680}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.9010, f05: 0.8962}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.9130, f05: 0.9028}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.9065, f05: 0.8988}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.9090, f05: 0.9028}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8675, f05: 0.8693}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8755, f05: 0.8790}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8500, f05: 0.8525}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8640, f05: 0.8621}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8850, f05: 0.8785}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.9075, f05: 0.9015}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.9105, f05: 0.9010}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.9010, f05: 0.8924}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.9075, f05: 0.9015}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8720, f05: 0.8756}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8755, f05: 0.8790}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8475, f05: 0.8477}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8650, f05: 0.8616}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8995, f05: 0.8929}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.9090, f05: 0.9010}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.9050, f05: 0.8959}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.9050, f05: 0.8993}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8935, f05: 0.8895}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8660, f05: 0.8699}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8755, f05: 0.8790}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8515, f05: 0.8254}
cluster:
  samples: 1725
  positives: 988
  used: 1725
  used_positives: 988
  hard_negatives: 0
  C: 8
  gamma: 0.5
  training_fit: {accuracy: 0.9264, precision: 0.9327, recall: 0.9393, f05: 0.9340}
  cross_validation:
    samples: 1725
    best: {C: 8, gamma: 0.5, accuracy: 0.8754, precision: 0.8771, recall: 0.9099, f05: 0.8835}
    top: {C: 8, gamma: 0.5, f05: 0.8835}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6354, f05: 0.6632}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8214, f05: 0.8317}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8261, f05: 0.8327}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8220, f05: 0.8204}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6145, f05: 0.6502}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6481, f05: 0.6715}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8214, f05: 0.8353}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8330, f05: 0.8467}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8412, f05: 0.8487}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8354, f05: 0.8364}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7786, f05: 0.7731}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6533, f05: 0.6748}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8238, f05: 0.8389}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8342, f05: 0.8512}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8458, f05: 0.8546}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8545, f05: 0.8606}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8528, f05: 0.8575}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8365, f05: 0.8330}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6539, f05: 0.6752}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8243, f05: 0.8392}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8325, f05: 0.8506}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8383, f05: 0.8527}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8499, f05: 0.8574}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8632, f05: 0.8702}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8551, f05: 0.8623}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8290, f05: 0.8327}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.5728, f05: 0.6263}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6539, f05: 0.6752}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8243, f05: 0.8392}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8330, f05: 0.8517}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8365, f05: 0.8525}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8452, f05: 0.8561}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8568, f05: 0.8636}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8754, f05: 0.8835}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8365, f05: 0.8489}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8186, f05: 0.8249}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6545, f05: 0.6756}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8249, f05: 0.8395}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8330, f05: 0.8517}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8371, f05: 0.8528}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8394, f05: 0.8559}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8545, f05: 0.8628}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8649, f05: 0.8719}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8672, f05: 0.8778}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8104, f05: 0.8278}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8151, f05: 0.8227}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.8255, f05: 0.8402}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8325, f05: 0.8510}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8383, f05: 0.8542}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8394, f05: 0.8559}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8435, f05: 0.8559}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8568, f05: 0.8651}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8614, f05: 0.8709}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8516, f05: 0.8669}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7971, f05: 0.8170}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8116, f05: 0.8202}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8348, f05: 0.8523}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8365, f05: 0.8532}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8383, f05: 0.8553}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8371, f05: 0.8539}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8528, f05: 0.8608}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8626, f05: 0.8692}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8713, f05: 0.8822}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8301, f05: 0.8448}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7942, f05: 0.8159}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8128, f05: 0.8217}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8388, f05: 0.8559}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8336, f05: 0.8509}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8296, f05: 0.8480}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8458, f05: 0.8578}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8551, f05: 0.8616}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8620, f05: 0.8700}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8626, f05: 0.8766}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8046, f05: 0.8220}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7832, f05: 0.8126}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8104, f05: 0.8201}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8377, f05: 0.8549}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8267, f05: 0.8432}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8249, f05: 0.8416}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8533, f05: 0.8618}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8580, f05: 0.8672}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8586, f05: 0.8682}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8539, f05: 0.8670}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7867, f05: 0.8102}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7814, f05: 0.8106}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8104, f05: 0.8201}
