# Written by floorwatch train.
feature_version: 1
git_revision: f8af630
command: "floorwatch train --data out/v21f/data/train/part1 --data out/v21f/data/train/part1-k1 --data out/v21f/data/train/part1-noisy --data out/v21f/data/train/part1-noisy-2 --data out/v21f/data/train/part1-pitched --data out/v21f/data/train/lab-a --data out/v21f/data/train/lab-a-2 --data out/v21f/data/train/lab-a-k1 --data out/v21f/data/train/lab-a-noisy --data out/v21f/data/train/apartments --data out/v21f/data/train/apartments-2 --data out/v21f/data/train/apartments-k1 --data out/v21f/data/train/apartments-k1-2 --data out/v21f/data/train/apartments-noisy --data out/v21f/data/train/apartments-pitched --out out/v21f/models --cv-samples 2000 --max-cluster-positives 8000 --cluster-offsets 0,0.5,1 --config scripts/train/detector.yaml --seed 1"
trained_at: 2026-12-16T12:19:56Z
training_seconds: 886.4
seed: 1
frames: 8918
frame_stride: 1
datasets:
  - "out/v21f/data/train/part1"
  - "out/v21f/data/train/part1-k1"
  - "out/v21f/data/train/part1-noisy"
  - "out/v21f/data/train/part1-noisy-2"
  - "out/v21f/data/train/part1-pitched"
  - "out/v21f/data/train/lab-a"
  - "out/v21f/data/train/lab-a-2"
  - "out/v21f/data/train/lab-a-k1"
  - "out/v21f/data/train/lab-a-noisy"
  - "out/v21f/data/train/apartments"
  - "out/v21f/data/train/apartments-2"
  - "out/v21f/data/train/apartments-k1"
  - "out/v21f/data/train/apartments-k1-2"
  - "out/v21f/data/train/apartments-noisy"
  - "out/v21f/data/train/apartments-pitched"
sequences: 26
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00, hard_negative_share: 0.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_select_tolerance: 0.0100, cluster_crossfit_folds: 3}
cluster_decision_offsets: [0, 0.5, 1]
# Detector options the models were trained with; detection applies them
# under any the caller sets (core/classify/model_set.h).
detector: {"classifier":{"min_positive_neighbours":3}}
patch:
  samples: 1111570
  positives: 108347
  used: 12000
  used_positives: 6000
  hard_negatives: 0
  C: 2
  gamma: 0.125
  training_fit: {accuracy: 0.8812, precision: 0.8630, recall: 0.9062, f05: 0.8713}
  cross_validation:
    samples: 2000
    best: {C: 2, gamma: 0.125, accuracy: 0.8625, precision: 0.8417, recall: 0.8930, f05: 0.8514}
    top: {C: 2048, gamma: 0.03125, f05: 0.8584}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.5830, f05: 0.5804}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7940, f05: 0.7752}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8315, f05: 0.8237}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8130, f05: 0.7836}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.4425, f05: 0.4418}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.5945, f05: 0.5897}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7525, f05: 0.7464}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8440, f05: 0.8296}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8500, f05: 0.8427}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8455, f05: 0.8266}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6735, f05: 0.6571}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.5850, f05: 0.5770}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7065, f05: 0.7094}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8335, f05: 0.8199}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8560, f05: 0.8447}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8560, f05: 0.8471}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8515, f05: 0.8420}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7740, f05: 0.7382}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.5840, f05: 0.5755}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6920, f05: 0.6968}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8010, f05: 0.7955}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8540, f05: 0.8399}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8625, f05: 0.8514}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8610, f05: 0.8505}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8540, f05: 0.8476}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8130, f05: 0.7875}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4415, f05: 0.4411}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.5840, f05: 0.5755}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6880, f05: 0.6934}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7650, f05: 0.7666}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8430, f05: 0.8299}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8650, f05: 0.8523}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8670, f05: 0.8552}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8635, f05: 0.8514}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8390, f05: 0.8380}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8105, f05: 0.7866}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.5825, f05: 0.5736}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6850, f05: 0.6902}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7480, f05: 0.7510}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8225, f05: 0.8122}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8630, f05: 0.8470}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8685, f05: 0.8551}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8695, f05: 0.8574}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8530, f05: 0.8442}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8205, f05: 0.8216}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8100, f05: 0.7860}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6845, f05: 0.6896}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7435, f05: 0.7471}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8030, f05: 0.7962}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8505, f05: 0.8361}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8660, f05: 0.8512}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8680, f05: 0.8541}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8695, f05: 0.8567}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8420, f05: 0.8363}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8140, f05: 0.8177}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8100, f05: 0.7860}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7405, f05: 0.7434}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.7965, f05: 0.7900}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8285, f05: 0.8173}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8585, f05: 0.8440}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8665, f05: 0.8535}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8670, f05: 0.8538}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8655, f05: 0.8519}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8165, f05: 0.8154}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8145, f05: 0.8184}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8100, f05: 0.7860}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.7925, f05: 0.7867}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8130, f05: 0.8020}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8495, f05: 0.8333}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8670, f05: 0.8518}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8680, f05: 0.8555}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8705, f05: 0.8584}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8500, f05: 0.8410}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8025, f05: 0.8044}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8145, f05: 0.8184}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8100, f05: 0.7860}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.7920, f05: 0.7829}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.7965, f05: 0.7875}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8555, f05: 0.8389}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8655, f05: 0.8519}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8665, f05: 0.8542}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8685, f05: 0.8558}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8420, f05: 0.8337}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8030, f05: 0.8030}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8145, f05: 0.8184}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8100, f05: 0.7860}
cluster:
  samples: 50503
  positives: 12984
  used: 16000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 2
  training_fit: {accuracy: 0.8600, precision: 0.8615, recall: 0.8579, f05: 0.8608}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 2, accuracy: 0.8315, precision: 0.8414, recall: 0.8170, f05: 0.8364}
    top: {C: 2, gamma: 2, f05: 0.8381}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7850, f05: 0.8017}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8045, f05: 0.8124}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8155, f05: 0.8239}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8145, f05: 0.8263}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6395, f05: 0.6484}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7850, f05: 0.8004}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8075, f05: 0.8137}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8165, f05: 0.8233}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8205, f05: 0.8242}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8225, f05: 0.8272}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7700, f05: 0.7957}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7855, f05: 0.8008}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8095, f05: 0.8151}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8195, f05: 0.8258}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8215, f05: 0.8239}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8220, f05: 0.8236}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8315, f05: 0.8364}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8090, f05: 0.8216}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7865, f05: 0.8019}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8105, f05: 0.8165}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8180, f05: 0.8218}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8265, f05: 0.8309}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8215, f05: 0.8195}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8275, f05: 0.8273}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8325, f05: 0.8381}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8050, f05: 0.8128}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4445, f05: 0.4107}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7860, f05: 0.8012}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8105, f05: 0.8165}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8185, f05: 0.8218}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8260, f05: 0.8303}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8245, f05: 0.8247}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8190, f05: 0.8153}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8320, f05: 0.8333}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8155, f05: 0.8233}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.7845, f05: 0.7913}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7865, f05: 0.8016}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8110, f05: 0.8168}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8185, f05: 0.8218}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8240, f05: 0.8272}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8245, f05: 0.8266}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8210, f05: 0.8182}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8260, f05: 0.8238}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8270, f05: 0.8290}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.7950, f05: 0.7986}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7815, f05: 0.7884}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.8115, f05: 0.8172}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8190, f05: 0.8228}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8230, f05: 0.8259}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8250, f05: 0.8276}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8205, f05: 0.8207}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8210, f05: 0.8164}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8280, f05: 0.8287}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8235, f05: 0.8276}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7725, f05: 0.7760}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7815, f05: 0.7912}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8190, f05: 0.8225}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8240, f05: 0.8276}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8235, f05: 0.8249}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8230, f05: 0.8243}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8210, f05: 0.8185}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8250, f05: 0.8215}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8310, f05: 0.8343}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8065, f05: 0.8105}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7520, f05: 0.7545}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7780, f05: 0.7865}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8270, f05: 0.8273}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8280, f05: 0.8296}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8195, f05: 0.8206}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8240, f05: 0.8243}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8225, f05: 0.8186}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8300, f05: 0.8290}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8230, f05: 0.8269}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.7905, f05: 0.7912}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7470, f05: 0.7498}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7755, f05: 0.7854}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8120, f05: 0.8108}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8130, f05: 0.8157}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8170, f05: 0.8167}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8210, f05: 0.8173}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8200, f05: 0.8151}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8245, f05: 0.8250}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8175, f05: 0.8205}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7725, f05: 0.7748}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7445, f05: 0.7496}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7625, f05: 0.7730}
