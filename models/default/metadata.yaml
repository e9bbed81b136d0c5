# Written by floorwatch train.
feature_version: 1
git_revision: 2c9495a
command: "floorwatch train --data out/v5/data/train/part1 --data out/v5/data/train/part1-k1 --data out/v5/data/train/part1-noisy --data out/v5/data/train/lab-a --data out/v5/data/train/lab-a-noisy --data out/v5/data/train/apartments --data out/v5/data/train/apartments-k1 --out out/v5/models --stride 2 --cv-samples 2000 --seed 1"
trained_at: 2026-12-15T02:04:48Z
training_seconds: 237.4
seed: 1
frames: 1984
frame_stride: 2
datasets:
  - "out/v5/data/train/part1"
  - "out/v5/data/train/part1-k1"
  - "out/v5/data/train/part1-noisy"
  - "out/v5/data/train/lab-a"
  - "out/v5/data/train/lab-a-noisy"
  - "out/v5/data/train/apartments"
  - "out/v5/data/train/apartments-k1"
sequences: 11
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_crossfit_folds: 3}
patch:
  samples: 243296
  positives: 29989
  used: 12000
  used_positives: 6000
  C: 2
  gamma: 0.5
  training_fit: {accuracy: 0.9190, precision: 0.8980, recall: 0.9453, f05: 0.9071}
  cross_validation:
    samples: 2000
    best: {C: 2, gamma: 0.5, accuracy: 0.9010, precision: 0.8893, recall: 0.9160, f05: 0.8945}
    top: {C: 32, gamma: 0.125, f05: 0.9027}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6870, f05: 0.6861}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8245, f05: 0.8203}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8535, f05: 0.8494}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8425, f05: 0.8196}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4400, f05: 0.4435}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6615, f05: 0.6618}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7935, f05: 0.7928}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8670, f05: 0.8606}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8870, f05: 0.8805}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8780, f05: 0.8603}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7100, f05: 0.6838}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4400, f05: 0.4435}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6550, f05: 0.6553}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7415, f05: 0.7383}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8630, f05: 0.8556}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8930, f05: 0.8827}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8970, f05: 0.8882}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8900, f05: 0.8802}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7995, f05: 0.7616}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4405, f05: 0.4438}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4400, f05: 0.4435}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6545, f05: 0.6548}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7195, f05: 0.7168}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8360, f05: 0.8324}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8920, f05: 0.8809}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.9005, f05: 0.8897}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.9010, f05: 0.8945}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8925, f05: 0.8885}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8530, f05: 0.8268}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4400, f05: 0.4435}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6550, f05: 0.6553}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7135, f05: 0.7102}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8100, f05: 0.8094}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8855, f05: 0.8764}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.9015, f05: 0.8907}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.9055, f05: 0.8979}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.9000, f05: 0.8927}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8790, f05: 0.8794}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8545, f05: 0.8283}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6535, f05: 0.6538}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7100, f05: 0.7064}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8010, f05: 0.8004}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8660, f05: 0.8585}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8950, f05: 0.8830}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.9080, f05: 0.8975}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.9105, f05: 0.9027}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8865, f05: 0.8838}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8675, f05: 0.8708}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8560, f05: 0.8298}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7125, f05: 0.7092}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7960, f05: 0.7957}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8515, f05: 0.8453}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8825, f05: 0.8743}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.9015, f05: 0.8898}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.9060, f05: 0.8973}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.9040, f05: 0.8945}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8765, f05: 0.8747}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8665, f05: 0.8698}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8560, f05: 0.8298}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7980, f05: 0.7983}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8500, f05: 0.8444}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8765, f05: 0.8681}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8970, f05: 0.8849}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.9040, f05: 0.8937}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.9105, f05: 0.9006}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8970, f05: 0.8886}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8660, f05: 0.8668}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8665, f05: 0.8698}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8560, f05: 0.8298}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8520, f05: 0.8450}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8675, f05: 0.8605}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8810, f05: 0.8727}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.9025, f05: 0.8908}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.9030, f05: 0.8944}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.9060, f05: 0.8964}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8870, f05: 0.8825}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8605, f05: 0.8614}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8665, f05: 0.8698}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8560, f05: 0.8298}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8435, f05: 0.8396}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8670, f05: 0.8584}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8880, f05: 0.8783}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.9065, f05: 0.8976}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.9070, f05: 0.8974}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.9020, f05: 0.8934}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8730, f05: 0.8714}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8575, f05: 0.8569}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8665, f05: 0.8698}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8560, f05: 0.8298}
cluster:
  samples: 1912
  positives: 1042
  used: 1912
  used_positives: 1042
  C: 32
  gamma: 0.5
  training_fit: {accuracy: 0.9346, precision: 0.9371, recall: 0.9434, f05: 0.9383}
  cross_validation:
    samples: 1912
    best: {C: 32, gamma: 0.5, accuracy: 0.8692, precision: 0.8808, recall: 0.8791, f05: 0.8804}
    top: {C: 2048, gamma: 0.125, f05: 0.8847}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6271, f05: 0.6463}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8285, f05: 0.8460}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8368, f05: 0.8503}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8379, f05: 0.8435}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7610, f05: 0.7489}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6449, f05: 0.6576}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8347, f05: 0.8540}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8389, f05: 0.8543}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8400, f05: 0.8507}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8421, f05: 0.8463}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.8279, f05: 0.8201}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6470, f05: 0.6591}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8363, f05: 0.8553}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8436, f05: 0.8607}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8499, f05: 0.8610}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8421, f05: 0.8509}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8473, f05: 0.8536}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8520, f05: 0.8464}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6480, f05: 0.6598}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8358, f05: 0.8557}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8431, f05: 0.8600}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8462, f05: 0.8589}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8452, f05: 0.8555}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8556, f05: 0.8661}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8635, f05: 0.8708}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8520, f05: 0.8528}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.5450, f05: 0.5995}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6480, f05: 0.6598}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8358, f05: 0.8557}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8426, f05: 0.8593}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8462, f05: 0.8593}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8536, f05: 0.8645}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8515, f05: 0.8594}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8609, f05: 0.8727}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8645, f05: 0.8710}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8494, f05: 0.8541}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6491, f05: 0.6604}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8363, f05: 0.8560}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8436, f05: 0.8603}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8462, f05: 0.8593}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8499, f05: 0.8617}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8468, f05: 0.8571}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8588, f05: 0.8682}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8692, f05: 0.8804}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8551, f05: 0.8669}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8358, f05: 0.8433}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.8368, f05: 0.8560}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8436, f05: 0.8607}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8468, f05: 0.8596}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8520, f05: 0.8644}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8504, f05: 0.8620}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8520, f05: 0.8597}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8672, f05: 0.8770}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8640, f05: 0.8776}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8368, f05: 0.8513}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8358, f05: 0.8436}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8431, f05: 0.8596}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8468, f05: 0.8596}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8525, f05: 0.8647}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8499, f05: 0.8628}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8504, f05: 0.8602}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8562, f05: 0.8667}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8729, f05: 0.8844}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8536, f05: 0.8671}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8185, f05: 0.8382}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8353, f05: 0.8395}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8494, f05: 0.8618}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8509, f05: 0.8627}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8473, f05: 0.8592}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8494, f05: 0.8607}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8541, f05: 0.8619}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8604, f05: 0.8740}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8734, f05: 0.8847}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8394, f05: 0.8546}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8101, f05: 0.8330}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8300, f05: 0.8367}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8499, f05: 0.8607}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8457, f05: 0.8568}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8410, f05: 0.8534}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8478, f05: 0.8563}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8546, f05: 0.8633}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8619, f05: 0.8749}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8682, f05: 0.8799}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8269, f05: 0.8471}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8138, f05: 0.8370}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8300, f05: 0.8367}
