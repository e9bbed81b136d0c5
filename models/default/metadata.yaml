# Written by floorwatch train.
feature_version: 1
git_revision: d7326bd-dirty
command: "floorwatch train --data out/v27/data/train/part1 --data out/v27/data/train/part1-k1 --data out/v27/data/train/part1-noisy --data out/v27/data/train/part1-noisy-2 --data out/v27/data/train/part1-pitched --data out/v27/data/train/lab-a --data out/v27/data/train/lab-a-2 --data out/v27/data/train/lab-a-k1 --data out/v27/data/train/lab-a-noisy --data out/v27/data/train/apartments --data out/v27/data/train/apartments-2 --data out/v27/data/train/apartments-k1 --data out/v27/data/train/apartments-k1-2 --data out/v27/data/train/apartments-noisy --data out/v27/data/train/apartments-pitched --out out/v30/models --cv-samples 2000 --neg-ratio 2.000000 --cluster-neg-ratio 1.000000 --max-patch-positives 15000 --max-cluster-positives 8000 --cluster-offsets 0,0.5,1 --config scripts/train/detector.yaml --seed 1"
trained_at: 2026-12-16T18:02:23Z
training_seconds: 1347.4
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
  used: 45000
  used_positives: 15000
  hard_negatives: 0
  C: 0.5
  gamma: 0.125
  training_fit: {accuracy: 0.8869, precision: 0.8234, recall: 0.8411, f05: 0.8269}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 0.125, accuracy: 0.8680, precision: 0.8111, recall: 0.7868, f05: 0.8062}
    top: {C: 2, gamma: 0.5, f05: 0.8148}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7485, f05: 0.6197}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8260, f05: 0.7728}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.7040, f05: 0.3978}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7140, f05: 0.4895}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8445, f05: 0.7797}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8590, f05: 0.8005}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8435, f05: 0.8023}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.6850, f05: 0.3166}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8280, f05: 0.7535}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8680, f05: 0.8062}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8730, f05: 0.8106}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8645, f05: 0.8101}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7675, f05: 0.6747}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6835, f05: 0.3010}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7965, f05: 0.7124}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8545, f05: 0.7852}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8720, f05: 0.8056}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8765, f05: 0.8148}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8625, f05: 0.7983}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8305, f05: 0.7705}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6810, f05: 0.2822}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7700, f05: 0.6657}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8505, f05: 0.7821}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8710, f05: 0.8063}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8755, f05: 0.8111}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8770, f05: 0.8131}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8385, f05: 0.7603}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8270, f05: 0.7623}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6805, f05: 0.2783}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7665, f05: 0.6593}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8320, f05: 0.7604}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8685, f05: 0.8036}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8735, f05: 0.8085}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8700, f05: 0.8006}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8645, f05: 0.7947}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8380, f05: 0.7600}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8265, f05: 0.7613}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6815, f05: 0.2833}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7650, f05: 0.6562}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8160, f05: 0.7366}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8600, f05: 0.7926}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8725, f05: 0.8083}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8705, f05: 0.8019}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8745, f05: 0.8065}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8435, f05: 0.7648}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8370, f05: 0.7578}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8265, f05: 0.7613}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7665, f05: 0.6596}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8105, f05: 0.7280}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8430, f05: 0.7706}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8740, f05: 0.8104}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8755, f05: 0.8097}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8700, f05: 0.7986}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8710, f05: 0.8029}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8240, f05: 0.7357}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8365, f05: 0.7569}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8265, f05: 0.7613}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8080, f05: 0.7258}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8350, f05: 0.7600}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8585, f05: 0.7909}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8735, f05: 0.8103}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8750, f05: 0.8079}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8695, f05: 0.7984}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8615, f05: 0.7872}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8230, f05: 0.7345}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8365, f05: 0.7569}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8265, f05: 0.7613}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8210, f05: 0.7383}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8400, f05: 0.7648}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8670, f05: 0.8011}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8740, f05: 0.8090}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8735, f05: 0.8030}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8750, f05: 0.8050}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8360, f05: 0.7510}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8205, f05: 0.7299}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8365, f05: 0.7569}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8265, f05: 0.7613}
cluster:
  samples: 36092
  positives: 13467
  used: 16000
  used_positives: 8000
  hard_negatives: 0
  C: 0.125
  gamma: 0.5
  training_fit: {accuracy: 0.8502, precision: 0.8618, recall: 0.8341, f05: 0.8561}
  cross_validation:
    samples: 2000
    best: {C: 0.125, gamma: 0.5, accuracy: 0.8200, precision: 0.8433, recall: 0.7860, f05: 0.8312}
    top: {C: 8, gamma: 0.125, f05: 0.8350}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7635, f05: 0.7876}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7945, f05: 0.8084}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8035, f05: 0.8175}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8070, f05: 0.8191}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7390, f05: 0.7468}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7650, f05: 0.7901}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7960, f05: 0.8099}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8095, f05: 0.8213}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8200, f05: 0.8312}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8145, f05: 0.8252}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7920, f05: 0.7904}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7660, f05: 0.7903}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7940, f05: 0.8084}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8015, f05: 0.8131}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8190, f05: 0.8284}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8210, f05: 0.8309}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8235, f05: 0.8330}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8050, f05: 0.8091}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7665, f05: 0.7908}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7925, f05: 0.8072}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8020, f05: 0.8144}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8145, f05: 0.8242}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8175, f05: 0.8240}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8260, f05: 0.8344}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8185, f05: 0.8247}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.7980, f05: 0.8052}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4215, f05: 0.4497}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7665, f05: 0.7908}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7925, f05: 0.8072}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8020, f05: 0.8148}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8075, f05: 0.8185}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8195, f05: 0.8274}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8295, f05: 0.8350}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8250, f05: 0.8309}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8040, f05: 0.8108}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.7770, f05: 0.7807}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7670, f05: 0.7909}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7925, f05: 0.8072}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8010, f05: 0.8134}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8080, f05: 0.8198}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8095, f05: 0.8183}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8250, f05: 0.8292}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8275, f05: 0.8337}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8215, f05: 0.8245}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.7930, f05: 0.7977}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7615, f05: 0.7623}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7910, f05: 0.8048}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8010, f05: 0.8140}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8080, f05: 0.8198}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8105, f05: 0.8210}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8165, f05: 0.8223}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8320, f05: 0.8350}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8295, f05: 0.8344}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8180, f05: 0.8202}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7730, f05: 0.7771}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7595, f05: 0.7598}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8010, f05: 0.8134}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8075, f05: 0.8198}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8070, f05: 0.8175}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8140, f05: 0.8232}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8265, f05: 0.8303}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8320, f05: 0.8350}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8270, f05: 0.8280}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8090, f05: 0.8129}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7610, f05: 0.7632}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7595, f05: 0.7605}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8065, f05: 0.8184}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8080, f05: 0.8189}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8105, f05: 0.8220}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8185, f05: 0.8251}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8290, f05: 0.8306}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8265, f05: 0.8306}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8250, f05: 0.8283}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.7985, f05: 0.8029}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7505, f05: 0.7529}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7560, f05: 0.7583}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.7980, f05: 0.8061}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8015, f05: 0.8106}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8120, f05: 0.8221}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8205, f05: 0.8238}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8230, f05: 0.8230}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8175, f05: 0.8202}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8215, f05: 0.8229}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7765, f05: 0.7804}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7440, f05: 0.7455}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7520, f05: 0.7547}
