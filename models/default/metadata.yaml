# Written by floorwatch train.
feature_version: 1
git_revision: 2c9495a
command: "floorwatch train --data out/v4/data/train/part1 --data out/v4/data/train/part1-k1 --data out/v4/data/train/part1-noisy --data out/v4/data/train/lab-a --data out/v4/data/train/lab-a-noisy --data out/v4/data/train/apartments --data out/v4/data/train/apartments-k1 --out out/v4/models --stride 2 --cv-samples 2000 --seed 1"
trained_at: 2026-12-15T01:37:28Z
training_seconds: 193.6
seed: 1
frames: 1984
frame_stride: 2
datasets:
  - "out/v4/data/train/part1"
  - "out/v4/data/train/part1-k1"
  - "out/v4/data/train/part1-noisy"
  - "out/v4/data/train/lab-a"
  - "out/v4/data/train/lab-a-noisy"
  - "out/v4/data/train/apartments"
  - "out/v4/data/train/apartments-k1"
sequences: 11
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_crossfit_folds: 3}
patch:
  samples: 296580
  positives: 37157
  used: 12000
  used_positives: 6000
  C: 2
  gamma: 0.125
  training_fit: {accuracy: 0.9022, precision: 0.8867, recall: 0.9223, f05: 0.8936}
  cross_validation:
    samples: 2000
    best: {C: 2, gamma: 0.125, accuracy: 0.8960, precision: 0.8830, recall: 0.9130, f05: 0.8888}
    top: {C: 32, gamma: 0.125, f05: 0.8965}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7195, f05: 0.7187}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7680, f05: 0.7638}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8360, f05: 0.8426}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8410, f05: 0.8376}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7135, f05: 0.7141}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7450, f05: 0.7413}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8490, f05: 0.8469}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8620, f05: 0.8620}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8595, f05: 0.8589}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6630, f05: 0.6499}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7105, f05: 0.7117}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7320, f05: 0.7300}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8215, f05: 0.8138}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8725, f05: 0.8661}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8790, f05: 0.8782}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8725, f05: 0.8723}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7830, f05: 0.7480}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7100, f05: 0.7112}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7285, f05: 0.7270}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7700, f05: 0.7603}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8755, f05: 0.8675}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8960, f05: 0.8888}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8925, f05: 0.8902}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8765, f05: 0.8751}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8350, f05: 0.8122}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4465, f05: 0.4745}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7100, f05: 0.7112}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7285, f05: 0.7271}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7585, f05: 0.7509}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8510, f05: 0.8410}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8915, f05: 0.8842}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.9020, f05: 0.8938}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8935, f05: 0.8891}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8585, f05: 0.8561}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7100, f05: 0.7112}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7285, f05: 0.7271}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7550, f05: 0.7483}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8200, f05: 0.8099}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8875, f05: 0.8796}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8985, f05: 0.8902}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.9045, f05: 0.8965}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8880, f05: 0.8818}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8510, f05: 0.8510}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7280, f05: 0.7267}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7550, f05: 0.7485}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8020, f05: 0.7909}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8605, f05: 0.8537}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8960, f05: 0.8884}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.9035, f05: 0.8942}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.9020, f05: 0.8947}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8625, f05: 0.8601}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8500, f05: 0.8507}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7570, f05: 0.7504}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.7975, f05: 0.7860}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8445, f05: 0.8372}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8875, f05: 0.8804}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.9000, f05: 0.8911}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.9050, f05: 0.8946}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8900, f05: 0.8826}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8455, f05: 0.8457}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8500, f05: 0.8507}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8000, f05: 0.7875}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8380, f05: 0.8298}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8640, f05: 0.8573}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8985, f05: 0.8911}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.9030, f05: 0.8935}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.9035, f05: 0.8942}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8770, f05: 0.8715}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8330, f05: 0.8320}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8500, f05: 0.8507}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8240, f05: 0.8178}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8420, f05: 0.8366}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8775, f05: 0.8706}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8975, f05: 0.8880}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.9005, f05: 0.8913}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8995, f05: 0.8891}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8670, f05: 0.8651}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8240, f05: 0.8253}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8500, f05: 0.8507}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8360, f05: 0.8142}
cluster:
  samples: 2205
  positives: 1123
  used: 2205
  used_positives: 1123
  C: 8
  gamma: 0.5
  training_fit: {accuracy: 0.9224, precision: 0.9304, recall: 0.9163, f05: 0.9275}
  cross_validation:
    samples: 2000
    best: {C: 8, gamma: 0.5, accuracy: 0.8685, precision: 0.8794, recall: 0.8595, f05: 0.8754}
    top: {C: 128, gamma: 0.125, f05: 0.8834}
    groups: 27
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7525, f05: 0.7825}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8300, f05: 0.8507}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8420, f05: 0.8538}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8435, f05: 0.8468}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7950, f05: 0.7738}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7560, f05: 0.7918}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8280, f05: 0.8502}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8470, f05: 0.8593}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8575, f05: 0.8659}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8580, f05: 0.8605}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.8390, f05: 0.8237}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7570, f05: 0.7946}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8285, f05: 0.8521}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8470, f05: 0.8612}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8540, f05: 0.8629}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8645, f05: 0.8713}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8705, f05: 0.8730}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8570, f05: 0.8473}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7575, f05: 0.7951}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8265, f05: 0.8499}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8450, f05: 0.8599}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8535, f05: 0.8646}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8575, f05: 0.8659}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8645, f05: 0.8694}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8620, f05: 0.8690}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8565, f05: 0.8535}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4235, f05: 0.4785}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7570, f05: 0.7946}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8265, f05: 0.8499}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8440, f05: 0.8601}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8540, f05: 0.8649}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8515, f05: 0.8610}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8650, f05: 0.8689}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8685, f05: 0.8754}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8535, f05: 0.8630}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8490, f05: 0.8458}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7550, f05: 0.7915}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8280, f05: 0.8517}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8425, f05: 0.8583}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8550, f05: 0.8659}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8545, f05: 0.8644}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8570, f05: 0.8656}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8685, f05: 0.8738}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8555, f05: 0.8666}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8495, f05: 0.8590}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8390, f05: 0.8365}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.8290, f05: 0.8524}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8445, f05: 0.8600}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8540, f05: 0.8653}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8545, f05: 0.8640}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8540, f05: 0.8633}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8660, f05: 0.8691}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8780, f05: 0.8834}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8470, f05: 0.8612}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8435, f05: 0.8563}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8355, f05: 0.8333}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8440, f05: 0.8597}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8565, f05: 0.8676}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8550, f05: 0.8647}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8555, f05: 0.8650}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8570, f05: 0.8652}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8715, f05: 0.8748}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8700, f05: 0.8783}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8425, f05: 0.8541}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8325, f05: 0.8475}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8275, f05: 0.8297}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8555, f05: 0.8666}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8565, f05: 0.8668}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8570, f05: 0.8660}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8560, f05: 0.8650}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8685, f05: 0.8714}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8725, f05: 0.8773}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8540, f05: 0.8668}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8470, f05: 0.8566}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8210, f05: 0.8397}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8270, f05: 0.8320}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8460, f05: 0.8556}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8505, f05: 0.8562}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8520, f05: 0.8590}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8590, f05: 0.8660}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8690, f05: 0.8733}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8745, f05: 0.8809}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8480, f05: 0.8595}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8415, f05: 0.8531}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8070, f05: 0.8262}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8165, f05: 0.8253}
