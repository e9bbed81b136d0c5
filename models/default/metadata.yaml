# Written by floorwatch train.
feature_version: 1
git_revision: 63c588a
command: "floorwatch train --data out/d/train/part1 --data out/d/train/lab-a --data out/d/train/apartments --out out/models-v1 --stride 2 --seed 1"
trained_at: 2026-12-14T23:32:26Z
training_seconds: 807.6
seed: 1
frames: 1159
frame_stride: 2
datasets:
  - "out/d/train/part1"
  - "out/d/train/lab-a"
  - "out/d/train/apartments"
sequences: 6
labels: {patch_positive_fraction: 0.50, patch_negative_fraction: 0.10, negatives_per_positive: 1.00}
patch:
  samples: 121323
  positives: 15611
  used: 12000
  used_positives: 6000
  C: 2048
  gamma: 0.0078125
  training_fit: {accuracy: 0.9234, precision: 0.9108, recall: 0.9388, f05: 0.9162}
  cross_validation:
    samples: 2000
    best: {C: 2048, gamma: 0.0078125, accuracy: 0.9175, precision: 0.9049, recall: 0.9330, f05: 0.9104}
    grid:
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.7450, f05: 0.7732}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.7460, f05: 0.7742}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.7480, f05: 0.7760}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.7950, f05: 0.8054}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.8270, f05: 0.8260}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.8665, f05: 0.8581}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8900, f05: 0.8842}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8685, f05: 0.8493}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7205, f05: 0.6915}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.7450, f05: 0.7732}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.7460, f05: 0.7742}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.7925, f05: 0.8035}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.8245, f05: 0.8243}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.8550, f05: 0.8475}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8915, f05: 0.8838}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8980, f05: 0.8908}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8960, f05: 0.8876}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8185, f05: 0.7796}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.7450, f05: 0.7732}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.7935, f05: 0.8049}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.8210, f05: 0.8219}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.8485, f05: 0.8424}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8835, f05: 0.8734}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.9075, f05: 0.9015}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.9065, f05: 0.9014}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8975, f05: 0.8951}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8570, f05: 0.8304}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.7930, f05: 0.8045}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.8200, f05: 0.8213}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.8435, f05: 0.8379}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8710, f05: 0.8601}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.9015, f05: 0.8940}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.9110, f05: 0.9047}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.9040, f05: 0.8987}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8855, f05: 0.8828}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8545, f05: 0.8277}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.8190, f05: 0.8199}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.8440, f05: 0.8385}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8595, f05: 0.8479}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8945, f05: 0.8855}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.9105, f05: 0.9032}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.9140, f05: 0.9081}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.9005, f05: 0.8947}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8785, f05: 0.8763}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8540, f05: 0.8272}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.8440, f05: 0.8385}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8585, f05: 0.8470}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8850, f05: 0.8735}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.9035, f05: 0.8951}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.9170, f05: 0.9093}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.9080, f05: 0.9009}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8860, f05: 0.8860}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8735, f05: 0.8721}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8540, f05: 0.8272}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8590, f05: 0.8476}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8775, f05: 0.8661}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8995, f05: 0.8896}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.9085, f05: 0.9012}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.9150, f05: 0.9086}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.9015, f05: 0.8957}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8690, f05: 0.8702}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8735, f05: 0.8721}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8540, f05: 0.8272}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8760, f05: 0.8656}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8875, f05: 0.8772}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.9020, f05: 0.8934}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.9175, f05: 0.9104}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.9145, f05: 0.9075}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8955, f05: 0.8919}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8685, f05: 0.8707}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8735, f05: 0.8721}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8540, f05: 0.8272}
cluster:
  samples: 985
  positives: 678
  used: 985
  used_positives: 678
  C: 2048
  gamma: 0.03125
  training_fit: {accuracy: 0.9157, precision: 0.9381, recall: 0.9395, f05: 0.9384}
  cross_validation:
    samples: 985
    best: {C: 2048, gamma: 0.03125, accuracy: 0.8924, precision: 0.9231, recall: 0.9204, f05: 0.9225}
    grid:
      - {log2c: -3.00, log2g: -13.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -3.00, log2g: -11.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -3.00, log2g: -9.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -3.00, log2g: -7.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -3.00, log2g: -5.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -3.00, log2g: -3.00, accuracy: 0.7787, f05: 0.8059}
      - {log2c: -3.00, log2g: -1.00, accuracy: 0.8376, f05: 0.8609}
      - {log2c: -3.00, log2g: 1.00, accuracy: 0.8528, f05: 0.8813}
      - {log2c: -3.00, log2g: 3.00, accuracy: 0.7289, f05: 0.7622}
      - {log2c: -1.00, log2g: -13.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -1.00, log2g: -11.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -1.00, log2g: -9.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -1.00, log2g: -7.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: -1.00, log2g: -5.00, accuracy: 0.7838, f05: 0.8107}
      - {log2c: -1.00, log2g: -3.00, accuracy: 0.8426, f05: 0.8671}
      - {log2c: -1.00, log2g: -1.00, accuracy: 0.8650, f05: 0.8977}
      - {log2c: -1.00, log2g: 1.00, accuracy: 0.8761, f05: 0.9127}
      - {log2c: -1.00, log2g: 3.00, accuracy: 0.8437, f05: 0.8735}
      - {log2c: 1.00, log2g: -13.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 1.00, log2g: -11.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 1.00, log2g: -9.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 1.00, log2g: -7.00, accuracy: 0.7868, f05: 0.8132}
      - {log2c: 1.00, log2g: -5.00, accuracy: 0.8396, f05: 0.8675}
      - {log2c: 1.00, log2g: -3.00, accuracy: 0.8619, f05: 0.8928}
      - {log2c: 1.00, log2g: -1.00, accuracy: 0.8822, f05: 0.9165}
      - {log2c: 1.00, log2g: 1.00, accuracy: 0.8904, f05: 0.9204}
      - {log2c: 1.00, log2g: 3.00, accuracy: 0.8711, f05: 0.9034}
      - {log2c: 3.00, log2g: -13.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 3.00, log2g: -11.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 3.00, log2g: -9.00, accuracy: 0.7888, f05: 0.8148}
      - {log2c: 3.00, log2g: -7.00, accuracy: 0.8386, f05: 0.8665}
      - {log2c: 3.00, log2g: -5.00, accuracy: 0.8558, f05: 0.8884}
      - {log2c: 3.00, log2g: -3.00, accuracy: 0.8782, f05: 0.9108}
      - {log2c: 3.00, log2g: -1.00, accuracy: 0.8904, f05: 0.9204}
      - {log2c: 3.00, log2g: 1.00, accuracy: 0.8812, f05: 0.9134}
      - {log2c: 3.00, log2g: 3.00, accuracy: 0.8670, f05: 0.8954}
      - {log2c: 5.00, log2g: -13.00, accuracy: 0.6883, f05: 0.7341}
      - {log2c: 5.00, log2g: -11.00, accuracy: 0.7909, f05: 0.8165}
      - {log2c: 5.00, log2g: -9.00, accuracy: 0.8386, f05: 0.8670}
      - {log2c: 5.00, log2g: -7.00, accuracy: 0.8518, f05: 0.8850}
      - {log2c: 5.00, log2g: -5.00, accuracy: 0.8569, f05: 0.8925}
      - {log2c: 5.00, log2g: -3.00, accuracy: 0.8822, f05: 0.9165}
      - {log2c: 5.00, log2g: -1.00, accuracy: 0.8944, f05: 0.9198}
      - {log2c: 5.00, log2g: 1.00, accuracy: 0.8670, f05: 0.9044}
      - {log2c: 5.00, log2g: 3.00, accuracy: 0.8650, f05: 0.8958}
      - {log2c: 7.00, log2g: -13.00, accuracy: 0.7909, f05: 0.8165}
      - {log2c: 7.00, log2g: -11.00, accuracy: 0.8386, f05: 0.8670}
      - {log2c: 7.00, log2g: -9.00, accuracy: 0.8518, f05: 0.8844}
      - {log2c: 7.00, log2g: -7.00, accuracy: 0.8548, f05: 0.8899}
      - {log2c: 7.00, log2g: -5.00, accuracy: 0.8751, f05: 0.9090}
      - {log2c: 7.00, log2g: -3.00, accuracy: 0.8904, f05: 0.9183}
      - {log2c: 7.00, log2g: -1.00, accuracy: 0.8883, f05: 0.9161}
      - {log2c: 7.00, log2g: 1.00, accuracy: 0.8701, f05: 0.9043}
      - {log2c: 7.00, log2g: 3.00, accuracy: 0.8670, f05: 0.8954}
      - {log2c: 9.00, log2g: -13.00, accuracy: 0.8376, f05: 0.8661}
      - {log2c: 9.00, log2g: -11.00, accuracy: 0.8508, f05: 0.8840}
      - {log2c: 9.00, log2g: -9.00, accuracy: 0.8487, f05: 0.8849}
      - {log2c: 9.00, log2g: -7.00, accuracy: 0.8589, f05: 0.8959}
      - {log2c: 9.00, log2g: -5.00, accuracy: 0.8853, f05: 0.9177}
      - {log2c: 9.00, log2g: -3.00, accuracy: 0.8934, f05: 0.9201}
      - {log2c: 9.00, log2g: -1.00, accuracy: 0.8792, f05: 0.9126}
      - {log2c: 9.00, log2g: 1.00, accuracy: 0.8619, f05: 0.8991}
      - {log2c: 9.00, log2g: 3.00, accuracy: 0.8660, f05: 0.8950}
      - {log2c: 11.00, log2g: -13.00, accuracy: 0.8518, f05: 0.8844}
      - {log2c: 11.00, log2g: -11.00, accuracy: 0.8508, f05: 0.8864}
      - {log2c: 11.00, log2g: -9.00, accuracy: 0.8518, f05: 0.8874}
      - {log2c: 11.00, log2g: -7.00, accuracy: 0.8751, f05: 0.9096}
      - {log2c: 11.00, log2g: -5.00, accuracy: 0.8924, f05: 0.9225}
      - {log2c: 11.00, log2g: -3.00, accuracy: 0.8873, f05: 0.9130}
      - {log2c: 11.00, log2g: -1.00, accuracy: 0.8599, f05: 0.9002}
      - {log2c: 11.00, log2g: 1.00, accuracy: 0.8579, f05: 0.8942}
      - {log2c: 11.00, log2g: 3.00, accuracy: 0.8660, f05: 0.8950}
