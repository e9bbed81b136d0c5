# Written by floorwatch train.
feature_version: 1
git_revision: 257fa82  # corrected by hand: the binary was built from 887234c plus the uncommitted changes committed as 257fa82
command: "floorwatch train --data out/v20/data/train/part1 --data out/v20/data/train/part1-k1 --data out/v20/data/train/part1-noisy --data out/v20/data/train/part1-noisy-2 --data out/v20/data/train/part1-pitched --data out/v20/data/train/lab-a --data out/v20/data/train/lab-a-2 --data out/v20/data/train/lab-a-k1 --data out/v20/data/train/lab-a-noisy --data out/v20/data/train/apartments --data out/v20/data/train/apartments-2 --data out/v20/data/train/apartments-k1 --data out/v20/data/train/apartments-k1-2 --data out/v20/data/train/apartments-noisy --data out/v20/data/train/apartments-pitched --out out/v20/models --cv-samples 2000 --seed 1"
trained_at: 2026-12-15T08:57:34Z
training_seconds: 813.1
seed: 1
frames: 8918
frame_stride: 1
datasets:
  - "out/v20/data/train/part1"
  - "out/v20/data/train/part1-k1"
  - "out/v20/data/train/part1-noisy"
  - "out/v20/data/train/part1-noisy-2"
  - "out/v20/data/train/part1-pitched"
  - "out/v20/data/train/lab-a"
  - "out/v20/data/train/lab-a-2"
  - "out/v20/data/train/lab-a-k1"
  - "out/v20/data/train/lab-a-noisy"
  - "out/v20/data/train/apartments"
  - "out/v20/data/train/apartments-2"
  - "out/v20/data/train/apartments-k1"
  - "out/v20/data/train/apartments-k1-2"
  - "out/v20/data/train/apartments-noisy"
  - "out/v20/data/train/apartments-pitched"
sequences: 26
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00, hard_negative_share: 0.00}
cross_validation: {folds: 10, grouped: true, group_frames: 150, select_tolerance: 0.0100, cluster_crossfit_folds: 3}
cluster_decision_offsets: [0]
patch:
  samples: 1263173
  positives: 105467
  used: 12000
  used_positives: 6000
  hard_negatives: 0
  C: 8
  gamma: 0.125
  training_fit: {accuracy: 0.8888, precision: 0.8729, recall: 0.9102, f05: 0.8801}
  cross_validation:
    samples: 2000
    best: {C: 8, gamma: 0.125, accuracy: 0.8815, precision: 0.8644, recall: 0.9050, f05: 0.8722}
    top: {C: 32, gamma: 0.125, f05: 0.8775}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6800, f05: 0.6810}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8020, f05: 0.7797}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8350, f05: 0.8180}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.7865, f05: 0.7514}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.5285, f05: 0.5314}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6530, f05: 0.6566}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7665, f05: 0.7616}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8460, f05: 0.8290}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8620, f05: 0.8572}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8440, f05: 0.8194}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6695, f05: 0.6542}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6480, f05: 0.6518}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7260, f05: 0.7331}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8375, f05: 0.8216}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8730, f05: 0.8616}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8690, f05: 0.8655}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8610, f05: 0.8533}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7845, f05: 0.7472}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6460, f05: 0.6496}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7140, f05: 0.7249}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8140, f05: 0.8104}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8680, f05: 0.8555}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8760, f05: 0.8671}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8735, f05: 0.8675}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8640, f05: 0.8591}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7950}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4555, f05: 0.4242}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6465, f05: 0.6503}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7095, f05: 0.7206}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7765, f05: 0.7829}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8550, f05: 0.8448}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8765, f05: 0.8648}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8815, f05: 0.8722}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8730, f05: 0.8679}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8480, f05: 0.8469}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6455, f05: 0.6492}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7075, f05: 0.7187}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7625, f05: 0.7705}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8275, f05: 0.8248}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8750, f05: 0.8635}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8785, f05: 0.8682}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8840, f05: 0.8775}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8665, f05: 0.8640}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8415, f05: 0.8417}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7070, f05: 0.7180}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7560, f05: 0.7657}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8080, f05: 0.8110}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8570, f05: 0.8471}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8820, f05: 0.8710}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8825, f05: 0.8728}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8785, f05: 0.8720}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8505, f05: 0.8489}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8405, f05: 0.8414}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7545, f05: 0.7644}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8025, f05: 0.8058}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8385, f05: 0.8337}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8745, f05: 0.8629}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8805, f05: 0.8697}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8850, f05: 0.8765}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8750, f05: 0.8688}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8450, f05: 0.8461}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8405, f05: 0.8414}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.7965, f05: 0.8003}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8245, f05: 0.8240}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8580, f05: 0.8490}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8775, f05: 0.8669}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8805, f05: 0.8724}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8835, f05: 0.8769}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8640, f05: 0.8580}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8290, f05: 0.8303}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8405, f05: 0.8414}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8055, f05: 0.8048}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8270, f05: 0.8220}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8705, f05: 0.8623}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8740, f05: 0.8652}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8830, f05: 0.8750}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8755, f05: 0.8687}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8495, f05: 0.8465}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8305, f05: 0.8330}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8405, f05: 0.8414}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8215, f05: 0.7947}
cluster:
  samples: 10415
  positives: 4092
  used: 6000
  used_positives: 3000
  hard_negatives: 0
  C: 0.125
  gamma: 2
  training_fit: {accuracy: 0.8468, precision: 0.8688, recall: 0.8170, f05: 0.8580}
  cross_validation:
    samples: 2000
    best: {C: 0.125, gamma: 2, accuracy: 0.7955, precision: 0.8208, recall: 0.7560, f05: 0.8070}
    top: {C: 0.5, gamma: 2, f05: 0.8158}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6860, f05: 0.6867}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7660, f05: 0.7629}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.7775, f05: 0.7799}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.7720, f05: 0.7805}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6305, f05: 0.6323}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6970, f05: 0.6978}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.7650, f05: 0.7600}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.7820, f05: 0.7828}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.7870, f05: 0.7926}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.7955, f05: 0.8070}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7450, f05: 0.7681}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7005, f05: 0.7020}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.7630, f05: 0.7569}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.7795, f05: 0.7777}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.7855, f05: 0.7880}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8035, f05: 0.8089}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8060, f05: 0.8158}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7840, f05: 0.7943}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7020, f05: 0.7036}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.7640, f05: 0.7580}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7815, f05: 0.7780}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.7845, f05: 0.7857}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.7930, f05: 0.7952}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8030, f05: 0.8083}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8065, f05: 0.8114}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.7840, f05: 0.7890}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.3645, f05: 0.3152}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7010, f05: 0.7026}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.7635, f05: 0.7577}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7795, f05: 0.7751}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.7860, f05: 0.7863}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.7890, f05: 0.7909}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.7985, f05: 0.8020}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8020, f05: 0.8058}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.7950, f05: 0.7986}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.7750, f05: 0.7757}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7015, f05: 0.7029}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.7645, f05: 0.7582}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7775, f05: 0.7727}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.7850, f05: 0.7855}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.7935, f05: 0.7950}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.7975, f05: 0.7996}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.7990, f05: 0.8015}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8005, f05: 0.8029}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.7745, f05: 0.7761}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7740, f05: 0.7742}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.7660, f05: 0.7600}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7780, f05: 0.7730}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.7860, f05: 0.7863}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.7910, f05: 0.7929}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.7940, f05: 0.7973}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.7955, f05: 0.7984}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8015, f05: 0.8048}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.7930, f05: 0.7944}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7700, f05: 0.7709}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7710, f05: 0.7729}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7750, f05: 0.7703}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.7825, f05: 0.7831}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.7875, f05: 0.7884}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.7880, f05: 0.7893}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.7995, f05: 0.8028}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.7930, f05: 0.7949}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8070, f05: 0.8091}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.7860, f05: 0.7870}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7445, f05: 0.7442}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7665, f05: 0.7685}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.7870, f05: 0.7896}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.7885, f05: 0.7905}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.7860, f05: 0.7878}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.7985, f05: 0.8026}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.7945, f05: 0.7971}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.7945, f05: 0.7957}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.7955, f05: 0.7979}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.7790, f05: 0.7780}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7485, f05: 0.7455}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7670, f05: 0.7691}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.7805, f05: 0.7826}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.7795, f05: 0.7811}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.7750, f05: 0.7772}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.7925, f05: 0.7954}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.7890, f05: 0.7906}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.7905, f05: 0.7925}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.7870, f05: 0.7886}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7640, f05: 0.7631}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7355, f05: 0.7347}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7670, f05: 0.7691}
