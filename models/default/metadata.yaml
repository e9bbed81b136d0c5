# Written by floorwatch train.
feature_version: 1
git_revision: b1fb8f7-dirty
command: "floorwatch train --data out/v27/data/train/part1 --data out/v27/data/train/part1-k1 --data out/v27/data/train/part1-noisy --data out/v27/data/train/part1-noisy-2 --data out/v27/data/train/part1-pitched --data out/v27/data/train/lab-a --data out/v27/data/train/lab-a-2 --data out/v27/data/train/lab-a-k1 --data out/v27/data/train/lab-a-noisy --data out/v27/data/train/apartments --data out/v27/data/train/apartments-2 --data out/v27/data/train/apartments-k1 --data out/v27/data/train/apartments-k1-2 --data out/v27/data/train/apartments-noisy --data out/v27/data/train/apartments-pitched --out out/v33/models --cv-samples 2000 --neg-ratio 2.000000 --cluster-neg-ratio 1.000000 --max-patch-positives 8000 --max-cluster-positives 8000 --cluster-offsets 0,0.5,1 --config out/v33/detector.yaml --seed 1"
trained_at: 2026-12-16T21:46:40Z
training_seconds: 1077.2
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
detector: {"preprocess":{"outlier_window_stddev_mul":0.05},"classifier":{"min_positive_neighbours":3}}
patch:
  samples: 1096184
  positives: 118117
  used: 24000
  used_positives: 8000
  hard_negatives: 0
  C: 0.5
  gamma: 0.5
  training_fit: {accuracy: 0.8921, precision: 0.8360, recall: 0.8415, f05: 0.8371}
  cross_validation:
    samples: 2000
    best: {C: 0.5, gamma: 0.5, accuracy: 0.8600, precision: 0.8103, recall: 0.7568, f05: 0.7990}
    top: {C: 32, gamma: 0.03125, f05: 0.8070}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.7385, f05: 0.5861}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8180, f05: 0.7624}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.7110, f05: 0.4463}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.6855, f05: 0.2899}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8330, f05: 0.7610}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8485, f05: 0.7957}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8310, f05: 0.7942}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.6690, f05: 0.1081}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8190, f05: 0.7371}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8555, f05: 0.7883}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8600, f05: 0.7990}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8560, f05: 0.8060}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.7565, f05: 0.6452}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6680, f05: 0.0853}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7980, f05: 0.7122}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8475, f05: 0.7759}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8635, f05: 0.7948}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8640, f05: 0.7983}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8580, f05: 0.7928}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8220, f05: 0.7588}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6680, f05: 0.0853}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7750, f05: 0.6750}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8290, f05: 0.7486}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8595, f05: 0.7881}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8685, f05: 0.8015}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8660, f05: 0.7967}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8530, f05: 0.7850}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7553}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.6670, f05: 0.0000}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6680, f05: 0.0853}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7615, f05: 0.6490}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8170, f05: 0.7347}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8485, f05: 0.7741}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8725, f05: 0.8070}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8700, f05: 0.8006}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8535, f05: 0.7798}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8405, f05: 0.7658}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7550}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.6680, f05: 0.0853}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7620, f05: 0.6501}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8070, f05: 0.7213}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8365, f05: 0.7595}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8600, f05: 0.7894}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8730, f05: 0.8058}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8685, f05: 0.7986}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8555, f05: 0.7832}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8330, f05: 0.7520}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7550}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.7595, f05: 0.6449}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8030, f05: 0.7155}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8225, f05: 0.7418}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8475, f05: 0.7719}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8720, f05: 0.8056}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8730, f05: 0.8046}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8585, f05: 0.7843}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8395, f05: 0.7601}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8325, f05: 0.7508}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7550}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8010, f05: 0.7140}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8170, f05: 0.7341}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8340, f05: 0.7561}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8540, f05: 0.7815}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8740, f05: 0.8069}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8685, f05: 0.7966}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8575, f05: 0.7870}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8245, f05: 0.7391}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8325, f05: 0.7508}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7550}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8045, f05: 0.7136}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8235, f05: 0.7384}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8420, f05: 0.7641}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8645, f05: 0.7951}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8680, f05: 0.7972}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8655, f05: 0.7926}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8510, f05: 0.7792}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.8220, f05: 0.7354}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.8325, f05: 0.7508}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.8210, f05: 0.7550}
cluster:
  samples: 37067
  positives: 13686
  used: 16000
  used_positives: 8000
  hard_negatives: 0
  C: 0.125
  gamma: 2
  training_fit: {accuracy: 0.8556, precision: 0.8685, recall: 0.8380, f05: 0.8622}
  cross_validation:
    samples: 2000
    best: {C: 0.125, gamma: 2, accuracy: 0.8350, precision: 0.8587, recall: 0.8020, f05: 0.8467}
    top: {C: 2048, gamma: 0.03125, f05: 0.8543}
    groups: 60
    grouped: true
    grid:
      - {log2c: -5.00, log2g: -15.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -5.00, log2g: -13.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -5.00, log2g: -11.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -5.00, log2g: -9.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -5.00, log2g: -7.00, accuracy: 0.4480, f05: 0.4167}
      - {log2c: -5.00, log2g: -5.00, accuracy: 0.7955, f05: 0.8229}
      - {log2c: -5.00, log2g: -3.00, accuracy: 0.8185, f05: 0.8344}
      - {log2c: -5.00, log2g: -1.00, accuracy: 0.8240, f05: 0.8391}
      - {log2c: -5.00, log2g: 1.00, accuracy: 0.8285, f05: 0.8408}
      - {log2c: -5.00, log2g: 3.00, accuracy: 0.7515, f05: 0.7562}
      - {log2c: -3.00, log2g: -15.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.4500, f05: 0.4186}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7950, f05: 0.8221}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8185, f05: 0.8344}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8240, f05: 0.8362}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8305, f05: 0.8403}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8350, f05: 0.8467}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.8085, f05: 0.8002}
      - {log2c: -1.00, log2g: -15.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.4500, f05: 0.4186}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7945, f05: 0.8217}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8190, f05: 0.8344}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8255, f05: 0.8383}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8310, f05: 0.8371}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8395, f05: 0.8468}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8395, f05: 0.8501}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8275, f05: 0.8245}
      - {log2c: 1.00, log2g: -15.00, accuracy: 0.4455, f05: 0.4119}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.4500, f05: 0.4186}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7945, f05: 0.8217}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8190, f05: 0.8344}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8200, f05: 0.8319}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8300, f05: 0.8389}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8365, f05: 0.8412}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8430, f05: 0.8506}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8415, f05: 0.8503}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8230, f05: 0.8269}
      - {log2c: 3.00, log2g: -15.00, accuracy: 0.4510, f05: 0.4194}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7940, f05: 0.8210}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8190, f05: 0.8344}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8215, f05: 0.8333}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8245, f05: 0.8340}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8320, f05: 0.8385}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8450, f05: 0.8493}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8430, f05: 0.8476}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8310, f05: 0.8357}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8045, f05: 0.8044}
      - {log2c: 5.00, log2g: -15.00, accuracy: 0.7935, f05: 0.8206}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8190, f05: 0.8344}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8220, f05: 0.8337}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8255, f05: 0.8358}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8285, f05: 0.8351}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8395, f05: 0.8425}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8445, f05: 0.8464}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8415, f05: 0.8470}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8160, f05: 0.8194}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.7860, f05: 0.7845}
      - {log2c: 7.00, log2g: -15.00, accuracy: 0.8190, f05: 0.8348}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8210, f05: 0.8323}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8240, f05: 0.8344}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8265, f05: 0.8344}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8350, f05: 0.8405}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8450, f05: 0.8475}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8435, f05: 0.8458}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8375, f05: 0.8394}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.7920, f05: 0.7928}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.7875, f05: 0.7871}
      - {log2c: 9.00, log2g: -15.00, accuracy: 0.8205, f05: 0.8316}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8260, f05: 0.8365}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8290, f05: 0.8371}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8295, f05: 0.8364}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8420, f05: 0.8441}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8455, f05: 0.8457}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8495, f05: 0.8515}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8320, f05: 0.8350}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.7810, f05: 0.7793}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.7885, f05: 0.7878}
      - {log2c: 11.00, log2g: -15.00, accuracy: 0.8225, f05: 0.8323}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8255, f05: 0.8337}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8285, f05: 0.8368}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8330, f05: 0.8392}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8435, f05: 0.8444}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8515, f05: 0.8543}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8450, f05: 0.8471}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8115, f05: 0.8138}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.7720, f05: 0.7713}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.7855, f05: 0.7851}
      - {log2c: 13.00, log2g: -15.00, accuracy: 0.8235, f05: 0.8299}
      - {log2c: 13.00, log2g: -13.00, accuracy: 0.8140, f05: 0.8219}
      - {log2c: 13.00, log2g: -11.00, accuracy: 0.8275, f05: 0.8351}
      - {log2c: 13.00, log2g: -9.00, accuracy: 0.8300, f05: 0.8327}
      - {log2c: 13.00, log2g: -7.00, accuracy: 0.8445, f05: 0.8443}
      - {log2c: 13.00, log2g: -5.00, accuracy: 0.8500, f05: 0.8533}
      - {log2c: 13.00, log2g: -3.00, accuracy: 0.8400, f05: 0.8414}
      - {log2c: 13.00, log2g: -1.00, accuracy: 0.7945, f05: 0.7957}
      - {log2c: 13.00, log2g: 1.00, accuracy: 0.7700, f05: 0.7688}
      - {log2c: 13.00, log2g: 3.00, accuracy: 0.7845, f05: 0.7841}
