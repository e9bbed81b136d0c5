# Written by floorwatch train.
feature_version: 1
git_revision: f6dd533-dirty
command: "floorwatch train --data out/v27/data/train/part1 --data out/v27/data/train/part1-k1 --data out/v27/data/train/part1-noisy --data out/v27/data/train/part1-noisy-2 --data out/v27/data/train/part1-pitched --data out/v27/data/train/lab-a --data out/v27/data/train/lab-a-2 --data out/v27/data/train/lab-a-k1 --data out/v27/data/train/lab-a-noisy --data out/v27/data/train/apartments --data out/v27/data/train/apartments-2 --data out/v27/data/train/apartments-k1 --data out/v27/data/train/apartments-k1-2 --data out/v27/data/train/apartments-noisy --data out/v27/data/train/apartments-pitched --out out/v38/models --cv-samples 2000 --neg-ratio 2.000000 --cluster-neg-ratio 1.000000 --max-patch-positives 8000 --max-cluster-positives 8000 --cluster-offsets 0,0.5,1 --config out/v38/detector.yaml --seed 1"
trained_at: 2026-12-17T01:47:07Z
training_seconds: 1109.7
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
detector: {"preprocess":{"outlier_window_stddev_mul":0.5,"outlier_range_normalised":true},"classifier":{"min_positive_neighbours":3}}
patch:
  samples: 1702927
  positives: 150418
  used: 24000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 0.5
  training_fit: {accuracy: 0.8790, precision: 0.8236, recall: 0.8106, f05: 0.8210}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 0.5, accuracy: 0.8625, precision: 0.8158, recall: 0.7583, f05: 0.8036}
    top: {C: 2, gamma: 0.125, f05: 0.8124}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.6680, f05: 0.0148}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.7945, f05: 0.7307}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.6880, f05: 0.2721}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8285, f05: 0.7720}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8510, f05: 0.7988}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8155, f05: 0.7648}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8050, f05: 0.7357}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8570, f05: 0.7960}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8625, f05: 0.8036}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8500, f05: 0.7929}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7235, f05: 0.5216}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7410, f05: 0.5975}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8525, f05: 0.7881}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8725, f05: 0.8124}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8665, f05: 0.8032}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8425, f05: 0.7685}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8010, f05: 0.7256}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7025, f05: 0.4416}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8395, f05: 0.7738}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8660, f05: 0.8026}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8680, f05: 0.8031}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8625, f05: 0.7933}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8350, f05: 0.7547}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.6955, f05: 0.4053}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8165, f05: 0.7441}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8620, f05: 0.7986}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8750, f05: 0.8123}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8725, f05: 0.8083}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8480, f05: 0.7704}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8200, f05: 0.7313}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.6940, f05: 0.3986}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8015, f05: 0.7204}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8420, f05: 0.7690}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8665, f05: 0.8023}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8690, f05: 0.8004}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8695, f05: 0.8009}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8290, f05: 0.7416}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8195, f05: 0.7314}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.6905, f05: 0.3739}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.7955, f05: 0.7097}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8290, f05: 0.7511}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8585, f05: 0.7917}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8695, f05: 0.8047}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8730, f05: 0.8067}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8575, f05: 0.7824}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8180, f05: 0.7253}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8195, f05: 0.7314}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.7970, f05: 0.7116}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8220, f05: 0.7411}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8435, f05: 0.7697}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8645, f05: 0.7988}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8695, f05: 0.8001}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8695, f05: 0.8013}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8490, f05: 0.7688}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8105, f05: 0.7141}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8195, f05: 0.7314}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8070, f05: 0.7171}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8245, f05: 0.7402}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8465, f05: 0.7722}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8680, f05: 0.8018}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8725, f05: 0.8057}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8675, f05: 0.7975}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8345, f05: 0.7493}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8120, f05: 0.7155}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8195, f05: 0.7314}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8000, f05: 0.7227}
cluster:
  samples: 49777
  positives: 14730
  used: 16000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 2
  training_fit: {accuracy: 0.8612, precision: 0.8916, recall: 0.8224, f05: 0.8768}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 2, accuracy: 0.8300, precision: 0.8587, recall: 0.7900, f05: 0.8440}
    top: {C: 2048, gamma: 0.03125, f05: 0.8478}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7845, f05: 0.8119}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7990, f05: 0.8220}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8020, f05: 0.8225}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8075, f05: 0.8274}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7195, f05: 0.7229}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7815, f05: 0.8083}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7970, f05: 0.8180}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8065, f05: 0.8235}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8130, f05: 0.8315}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8150, f05: 0.8341}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.8025, f05: 0.7998}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7830, f05: 0.8099}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7990, f05: 0.8195}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8075, f05: 0.8242}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8140, f05: 0.8294}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8185, f05: 0.8366}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8300, f05: 0.8440}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8215, f05: 0.8252}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7830, f05: 0.8099}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8000, f05: 0.8207}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8090, f05: 0.8257}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8100, f05: 0.8237}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8195, f05: 0.8348}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8270, f05: 0.8416}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8255, f05: 0.8361}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8070, f05: 0.8155}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4235, f05: 0.3835}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7830, f05: 0.8099}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8000, f05: 0.8207}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8075, f05: 0.8242}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8125, f05: 0.8272}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8165, f05: 0.8294}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8220, f05: 0.8351}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8340, f05: 0.8475}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8180, f05: 0.8277}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.7935, f05: 0.7992}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7835, f05: 0.8103}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7995, f05: 0.8199}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8075, f05: 0.8242}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8130, f05: 0.8279}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8140, f05: 0.8276}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8220, f05: 0.8333}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8310, f05: 0.8447}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8285, f05: 0.8400}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.7995, f05: 0.8081}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7815, f05: 0.7844}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7980, f05: 0.8177}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8075, f05: 0.8246}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8130, f05: 0.8279}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8110, f05: 0.8244}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8140, f05: 0.8259}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8220, f05: 0.8340}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8350, f05: 0.8475}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8240, f05: 0.8337}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7705, f05: 0.7759}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7785, f05: 0.7816}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8065, f05: 0.8225}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8125, f05: 0.8269}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8130, f05: 0.8259}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8150, f05: 0.8270}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8195, f05: 0.8298}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8285, f05: 0.8415}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8330, f05: 0.8435}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8150, f05: 0.8246}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7640, f05: 0.7674}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7630, f05: 0.7676}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8095, f05: 0.8223}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8130, f05: 0.8252}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8130, f05: 0.8248}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8170, f05: 0.8284}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8220, f05: 0.8330}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8360, f05: 0.8478}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8240, f05: 0.8309}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.7920, f05: 0.8022}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7545, f05: 0.7578}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7565, f05: 0.7630}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8050, f05: 0.8167}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8040, f05: 0.8121}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8155, f05: 0.8259}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8165, f05: 0.8250}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8235, f05: 0.8358}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8310, f05: 0.8425}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8200, f05: 0.8271}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7740, f05: 0.7828}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7435, f05: 0.7471}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7560, f05: 0.7624}
