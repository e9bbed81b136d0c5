# Written by floorwatch train.
feature_version: 1
git_revision: 41de367
command: "floorwatch train --data out/v27/data/train/part1 --data out/v27/data/train/part1-k1 --data out/v27/data/train/part1-noisy --data out/v27/data/train/part1-noisy-2 --data out/v27/data/train/part1-pitched --data out/v27/data/train/lab-a --data out/v27/data/train/lab-a-2 --data out/v27/data/train/lab-a-k1 --data out/v27/data/train/lab-a-noisy --data out/v27/data/train/apartments --data out/v27/data/train/apartments-2 --data out/v27/data/train/apartments-k1 --data out/v27/data/train/apartments-k1-2 --data out/v27/data/train/apartments-noisy --data out/v27/data/train/apartments-pitched --out out/v31/models --cv-samples 2000 --neg-ratio 2.000000 --cluster-neg-ratio 1.000000 --max-patch-positives 8000 --max-cluster-positives 8000 --cluster-offsets 0,0.5,1 --config scripts/train/detector.yaml --seed 1"
trained_at: 2026-12-16T19:01:33Z
training_seconds: 843.3
seed: 1
frames: 8918
frame_stride: 1
datasets:
  - "out/v27/data/train/part1"
  - "out/v27/data/train/part1-k1"
  - "out/v27/data/train/part1-noisy"
  - "out/v27/data/train/part1-noisy-2"
  - "out/v27/data/train/part1-pitched"
  - "out/v27/data/train/lab-a"
  - "out/v27/data/train/lab-a-2"
  - "out/v27/data/train/lab-a-k1"
  - "out/v27/data/train/lab-a-noisy"
  - "out/v27/data/train/apartments"
  - "out/v27/data/train/apartments-2"
  - "out/v27/data/train/apartments-k1"
  - "out/v27/data/train/apartments-k1-2"
  - "out/v27/data/train/apartments-noisy"
  - "out/v27/data/train/apartments-pitched"
sequences: 26
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 2.00, cluster_negatives_per_positive: 1.00, hard_negative_share: 0.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_select_tolerance: 0.0100, cluster_crossfit_folds: 3}
cluster_decision_offsets: [0, 0.5, 1]
# Detector options the models were trained with; detection applies them
# under any the caller sets (core/classify/model_set.h).
detector: {"classifier":{"min_positive_neighbours":3}}
patch:
  samples: 1009623
  positives: 112709
  used: 24000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 0.5
  training_fit: {accuracy: 0.8937, precision: 0.8315, recall: 0.8542, f05: 0.8359}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 0.5, accuracy: 0.8750, precision: 0.8240, recall: 0.7943, f05: 0.8179}
    top: {C: 2048, gamma: 0.03125, f05: 0.8210}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7585, f05: 0.6485}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8285, f05: 0.7775}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.7185, f05: 0.4860}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7135, f05: 0.4889}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8400, f05: 0.7684}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8620, f05: 0.8082}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8390, f05: 0.7977}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.6895, f05: 0.3514}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8205, f05: 0.7406}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8660, f05: 0.8005}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8750, f05: 0.8179}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8610, f05: 0.8015}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7610, f05: 0.6577}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6815, f05: 0.2913}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7960, f05: 0.7093}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8590, f05: 0.7860}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8770, f05: 0.8100}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8805, f05: 0.8162}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8625, f05: 0.7966}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8205, f05: 0.7531}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6800, f05: 0.2853}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7720, f05: 0.6703}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8400, f05: 0.7631}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8745, f05: 0.8083}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8805, f05: 0.8135}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8785, f05: 0.8098}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8475, f05: 0.7752}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6800, f05: 0.2853}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7625, f05: 0.6515}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8295, f05: 0.7537}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8655, f05: 0.7946}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8810, f05: 0.8141}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8795, f05: 0.8104}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8705, f05: 0.7995}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8320, f05: 0.7530}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6800, f05: 0.2800}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7610, f05: 0.6487}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8065, f05: 0.7222}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8485, f05: 0.7720}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8765, f05: 0.8095}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8800, f05: 0.8113}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8795, f05: 0.8100}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8460, f05: 0.7671}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8295, f05: 0.7486}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7590, f05: 0.6443}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8035, f05: 0.7193}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8390, f05: 0.7629}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8685, f05: 0.7990}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8805, f05: 0.8122}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8785, f05: 0.8085}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8680, f05: 0.7964}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8345, f05: 0.7529}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8295, f05: 0.7486}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8065, f05: 0.7225}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8295, f05: 0.7508}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8570, f05: 0.7861}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8760, f05: 0.8077}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8820, f05: 0.8138}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8875, f05: 0.8210}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8590, f05: 0.7848}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8320, f05: 0.7495}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8295, f05: 0.7486}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8235, f05: 0.7395}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8320, f05: 0.7517}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8665, f05: 0.8002}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8805, f05: 0.8114}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8800, f05: 0.8092}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8755, f05: 0.8026}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8545, f05: 0.7802}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8250, f05: 0.7392}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8295, f05: 0.7486}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8195, f05: 0.7509}
cluster:
  samples: 35315
  positives: 13527
  used: 16000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 0.5
  training_fit: {accuracy: 0.8580, precision: 0.8635, recall: 0.8504, f05: 0.8609}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 0.5, accuracy: 0.8365, precision: 0.8437, recall: 0.8260, f05: 0.8401}
    top: {C: 2, gamma: 0.5, f05: 0.8491}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4530, f05: 0.4198}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7700, f05: 0.7993}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7930, f05: 0.8115}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8045, f05: 0.8166}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8090, f05: 0.8117}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7110, f05: 0.7029}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4555, f05: 0.4222}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7700, f05: 0.7996}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7955, f05: 0.8151}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8095, f05: 0.8209}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8175, f05: 0.8264}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8225, f05: 0.8249}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7915, f05: 0.7744}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4550, f05: 0.4215}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7680, f05: 0.7972}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7940, f05: 0.8140}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8080, f05: 0.8192}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8140, f05: 0.8225}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8365, f05: 0.8401}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8365, f05: 0.8367}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8200, f05: 0.8091}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4103}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4550, f05: 0.4215}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7685, f05: 0.7976}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7950, f05: 0.8147}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8105, f05: 0.8237}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8125, f05: 0.8225}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8310, f05: 0.8347}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8480, f05: 0.8491}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8350, f05: 0.8340}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8195, f05: 0.8181}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4550, f05: 0.4215}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7680, f05: 0.7972}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7955, f05: 0.8155}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8090, f05: 0.8216}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8135, f05: 0.8235}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8250, f05: 0.8306}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8360, f05: 0.8374}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8415, f05: 0.8403}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8255, f05: 0.8283}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.7880, f05: 0.7839}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7680, f05: 0.7975}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7960, f05: 0.8158}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8090, f05: 0.8219}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8130, f05: 0.8228}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8180, f05: 0.8254}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8325, f05: 0.8330}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8385, f05: 0.8380}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8395, f05: 0.8373}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8015, f05: 0.8060}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7735, f05: 0.7688}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7950, f05: 0.8151}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8120, f05: 0.8248}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8110, f05: 0.8210}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8160, f05: 0.8240}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8275, f05: 0.8316}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8320, f05: 0.8304}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8390, f05: 0.8373}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8310, f05: 0.8327}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7575, f05: 0.7624}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7705, f05: 0.7650}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8090, f05: 0.8206}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8120, f05: 0.8214}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8160, f05: 0.8250}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8220, f05: 0.8285}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8350, f05: 0.8347}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8400, f05: 0.8390}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8410, f05: 0.8389}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8225, f05: 0.8262}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7470, f05: 0.7500}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7690, f05: 0.7639}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8110, f05: 0.8224}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8150, f05: 0.8216}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8175, f05: 0.8240}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8275, f05: 0.8310}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8365, f05: 0.8353}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8375, f05: 0.8353}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8375, f05: 0.8370}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.7975, f05: 0.8025}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7350, f05: 0.7361}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7630, f05: 0.7606}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.7970, f05: 0.8036}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8115, f05: 0.8166}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8135, f05: 0.8192}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8190, f05: 0.8196}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8285, f05: 0.8277}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8375, f05: 0.8353}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8260, f05: 0.8270}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7705, f05: 0.7744}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7330, f05: 0.7342}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7640, f05: 0.7599}
