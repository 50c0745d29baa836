# facekit robot spec, format 1. Arrays live in robot.npz.
facekit_robot_spec: 1
name: default
units:
  length: m
  bounds: mm and deg
  commands: dimensionless, 0 = neutral
arrays: robot.npz
control_rate_hz: 25.0
servo_model:
  seconds_per_60deg: 0.12
  time_constant_s: 0.0
  delay_s: 0.0
head_pivot_m:
- 0.0
- -0.113878
- -0.03152525
frame:
  up:
  - 0.0
  - 1.0
  - 0.0
  forward:
  - 0.0
  - 0.0
  - 1.0
counts:
  vertices: 3425
  blendshapes: 51
  control_points: 21
  actuators: 31
control_points:
- name: jaw
  group: jaw
  kind: joint
  vertex: -1
  pivot_m:
  - 4.706264994214725e-17
  - -0.03514648141433571
  - -0.016644867573120736
  frame:
    x_axis:
    - 1.0
    - -3.2036484938839856e-16
    - 4.641029908025468e-16
    y_axis:
    - 3.2036484938839856e-16
    - 1.0
    - 1.4868228474916323e-31
    z_axis:
    - -4.641029908025468e-16
    - 0.0
    - 1.0
  translation_bounds_mm:
    x:
    - -0.16
    - 0.15
    y:
    - -1.38
    - 0.48
    z:
    - -7.42
    - 8.42
  rotation_bounds_deg:
    x:
    - -2.33
    - 19.7
    y:
    - -5.01
    - 5.01
    z:
    - -0.02
    - 0.03
- name: eyeball_left
  group: eyeball
  kind: joint
  vertex: -1
  pivot_m:
  - 0.02632945679002474
  - 0.024950567901333376
  - 0.06926781018539574
  frame:
    x_axis:
    - 1.0
    - 0.0
    - 0.0
    y_axis:
    - 0.0
    - 1.0
    - 0.0
    z_axis:
    - 0.0
    - 0.0
    - 1.0
  translation_bounds_mm:
    x:
    - 0.0
    - 0.0
    y:
    - 0.0
    - 0.0
    z:
    - 0.0
    - 0.0
  rotation_bounds_deg:
    x:
    - -29.9
    - 29.88
    y:
    - -29.84
    - 29.85
    z:
    - -0.02
    - 0.02
- name: eyeball_right
  group: eyeball
  kind: joint
  vertex: -1
  pivot_m:
  - -0.026329456790024634
  - 0.024950567901333362
  - 0.0692678101853957
  frame:
    x_axis:
    - 1.0
    - 0.0
    - 0.0
    y_axis:
    - 0.0
    - 1.0
    - 0.0
    z_axis:
    - 0.0
    - 0.0
    - 1.0
  translation_bounds_mm:
    x:
    - 0.0
    - 0.0
    y:
    - 0.0
    - 0.0
    z:
    - 0.0
    - 0.0
  rotation_bounds_deg:
    x:
    - -29.88
    - 29.86
    y:
    - -29.89
    - 29.89
    z:
    - -0.01
    - 0.01
- name: brow_left_0
  group: brow
  kind: skin
  vertex: 702
  pivot_m:
  - 0.038563
  - 0.043892
  - 0.085959
  frame:
    x_axis:
    - 0.8267095085118767
    - 0.0
    - -0.5626289972406786
    y_axis:
    - 0.008277172043382333
    - 0.9998917785754101
    - 0.012162218558610249
    z_axis:
    - 0.5625681087290816
    - -0.014711598733759481
    - 0.8266200408311435
  translation_bounds_mm:
    x:
    - -0.92
    - 2.72
    y:
    - -6.42
    - 8.73
    z:
    - -0.6
    - 2.06
  rotation_bounds_deg:
    x:
    - -6.3
    - 3.01
    y:
    - -3.63
    - 7.49
    z:
    - -1.63
    - 2.64
- name: brow_right_0
  group: brow
  kind: skin
  vertex: 2236
  pivot_m:
  - -0.038563
  - 0.043892
  - 0.085959
  frame:
    x_axis:
    - 0.8267095085118766
    - 0.0
    - 0.5626289972406786
    y_axis:
    - -0.008277172043382335
    - 0.9998917785754101
    - 0.012162218558610249
    z_axis:
    - -0.5625681087290816
    - -0.014711598733759483
    - 0.8266200408311434
  translation_bounds_mm:
    x:
    - -3.11
    - 1.58
    y:
    - -6.33
    - 8.99
    z:
    - -2.35
    - 2.7
  rotation_bounds_deg:
    x:
    - -6.27
    - 2.74
    y:
    - -7.02
    - 3.21
    z:
    - -2.52
    - 1.35
- name: brow_left_1
  group: brow
  kind: skin
  vertex: 730
  pivot_m:
  - 0.01136
  - 0.051628
  - 0.092871
  frame:
    x_axis:
    - 0.9855098785596376
    - -1.3877787807814457e-17
    - -0.16961803931589597
    y_axis:
    - -0.12281641215409211
    - 0.6897198183516057
    - -0.7135844036122317
    z_axis:
    - 0.11698892326611529
    - 0.7240763579713317
    - 0.6797256944238661
  translation_bounds_mm:
    x:
    - -1.81
    - 1.82
    y:
    - -3.09
    - 3.55
    z:
    - -4.36
    - 4.93
  rotation_bounds_deg:
    x:
    - -1.23
    - 1.07
    y:
    - -4.54
    - 3.94
    z:
    - -1.02
    - 1.18
- name: brow_right_1
  group: brow
  kind: skin
  vertex: 2264
  pivot_m:
  - -0.01136
  - 0.051628
  - 0.092871
  frame:
    x_axis:
    - 0.9855098785596375
    - 0.0
    - 0.169618039315896
    y_axis:
    - 0.12281641215409216
    - 0.6897198183516055
    - -0.7135844036122319
    z_axis:
    - -0.11698892326611528
    - 0.7240763579713319
    - 0.679725694423866
  translation_bounds_mm:
    x:
    - -1.8
    - 1.78
    y:
    - -3.07
    - 3.55
    z:
    - -4.42
    - 5.01
  rotation_bounds_deg:
    x:
    - -1.17
    - 1.01
    y:
    - -3.41
    - 3.93
    z:
    - -1.33
    - 1.15
- name: eyelid_left_0
  group: eyelid
  kind: skin
  vertex: 1489
  pivot_m:
  - 0.03344
  - 0.031924
  - 0.08302
  frame:
    x_axis:
    - 0.9794400957185566
    - 0.0
    - -0.2017352197778677
    y_axis:
    - 0.08655389507383651
    - 0.9032821562403666
    - 0.42022585530319434
    z_axis:
    - 0.1822238243105766
    - -0.4290470209869239
    - 0.8847107615689289
  translation_bounds_mm:
    x:
    - -2.14
    - 0.6
    y:
    - -11.14
    - 3.11
    z:
    - -2.04
    - 7.35
  rotation_bounds_deg:
    x:
    - -5.51
    - 20.23
    y:
    - -3.68
    - 13.27
    z:
    - -6.3
    - 22.79
- name: eyelid_right_0
  group: eyelid
  kind: skin
  vertex: 3023
  pivot_m:
  - -0.03344
  - 0.031924
  - 0.08302
  frame:
    x_axis:
    - 0.9794400957185566
    - 0.0
    - 0.2017352197778677
    y_axis:
    - -0.08655389507383651
    - 0.9032821562403666
    - 0.42022585530319434
    z_axis:
    - -0.1822238243105766
    - -0.4290470209869239
    - 0.8847107615689289
  translation_bounds_mm:
    x:
    - -1.04
    - 2.36
    y:
    - -11.2
    - 2.84
    z:
    - -1.95
    - 7.87
  rotation_bounds_deg:
    x:
    - -6.27
    - 25.85
    y:
    - -13.42
    - 4.21
    z:
    - -22.84
    - 7.2
- name: eyelid_left_1
  group: eyelid
  kind: skin
  vertex: 1499
  pivot_m:
  - 0.023714
  - 0.02038
  - 0.088345
  frame:
    x_axis:
    - 0.6727015171251264
    - -2.7755575615628914e-17
    - -0.7399139604423971
    y_axis:
    - -0.509606622902935
    - 0.7250106283005836
    - -0.4633148807718771
    z_axis:
    - 0.5364454853487155
    - 0.6887376778216747
    - 0.4877157495896437
  translation_bounds_mm:
    x:
    - -0.06
    - 0.02
    y:
    - -0.11
    - 0.32
    z:
    - -0.13
    - 0.37
  rotation_bounds_deg:
    x:
    - -0.09
    - 0.26
    y:
    - -0.33
    - 0.92
    z:
    - -0.79
    - 0.28
- name: eyelid_right_1
  group: eyelid
  kind: skin
  vertex: 3033
  pivot_m:
  - -0.023714
  - 0.02038
  - 0.088345
  frame:
    x_axis:
    - 0.6727015171251266
    - 5.551115123125783e-17
    - 0.7399139604423971
    y_axis:
    - 0.509606622902935
    - 0.7250106283005836
    - -0.4633148807718772
    z_axis:
    - -0.5364454853487155
    - 0.6887376778216747
    - 0.4877157495896438
  translation_bounds_mm:
    x:
    - -0.12
    - 0.55
    y:
    - -0.68
    - 3.08
    z:
    - -0.79
    - 3.56
  rotation_bounds_deg:
    x:
    - -0.86
    - 0.19
    y:
    - -0.18
    - 0.8
    z:
    - -0.2
    - 0.9
- name: nose_left_0
  group: nose
  kind: skin
  vertex: 537
  pivot_m:
  - 0.008598
  - -0.006747
  - 0.113757
  frame:
    x_axis:
    - 0.5641749478253849
    - 0.0
    - -0.8256552720392599
    y_axis:
    - 0.08925186850886616
    - 0.9941402184687843
    - 0.06098630986142769
    z_axis:
    - 0.8208171125250132
    - -0.10809822395783385
    - 0.5608690058857431
  translation_bounds_mm:
    x:
    - -0.05
    - 0.67
    y:
    - -0.29
    - 4.12
    z:
    - -1.65
    - 0.12
  rotation_bounds_deg:
    x:
    - -0.29
    - 0.03
    y:
    - -0.01
    - 0.02
    z:
    - -0.01
    - 0.02
- name: nose_right_0
  group: nose
  kind: skin
  vertex: 2071
  pivot_m:
  - -0.008598
  - -0.006747
  - 0.113757
  frame:
    x_axis:
    - 0.5641749478253849
    - 0.0
    - 0.8256552720392599
    y_axis:
    - -0.08925186850886618
    - 0.9941402184687843
    - 0.06098630986142771
    z_axis:
    - -0.8208171125250132
    - -0.10809822395783389
    - 0.5608690058857431
  translation_bounds_mm:
    x:
    - -0.67
    - 0.05
    y:
    - -0.29
    - 4.12
    z:
    - -1.65
    - 0.12
  rotation_bounds_deg:
    x:
    - -0.29
    - 0.02
    y:
    - -0.02
    - 0.01
    z:
    - -0.03
    - 0.01
- name: cheek_left_0
  group: cheek
  kind: skin
  vertex: 461
  pivot_m:
  - 0.050845
  - -0.027955
  - 0.083529
  frame:
    x_axis:
    - 0.5581926049647243
    - 0.0
    - -0.8297114051058327
    y_axis:
    - 0.3782224311397079
    - 0.8900575486285633
    - 0.25445108117687665
    z_axis:
    - 0.7384908992976584
    - -0.45584817662168237
    - 0.49682354163749465
  translation_bounds_mm:
    x:
    - -8.76
    - 4.42
    y:
    - -32.86
    - 44.04
    z:
    - -6.46
    - 11.73
  rotation_bounds_deg:
    x:
    - -1.96
    - 2.6
    y:
    - -2.05
    - 4.85
    z:
    - -11.3
    - 8.18
- name: cheek_right_0
  group: cheek
  kind: skin
  vertex: 1995
  pivot_m:
  - -0.050845
  - -0.027955
  - 0.083529
  frame:
    x_axis:
    - 0.5581926049647244
    - 0.0
    - 0.8297114051058329
    y_axis:
    - -0.378222431139708
    - 0.8900575486285635
    - 0.2544510811768767
    z_axis:
    - -0.7384908992976583
    - -0.4558481766216824
    - 0.4968235416374946
  translation_bounds_mm:
    x:
    - -1.69
    - 4.98
    y:
    - -25.37
    - 27.37
    z:
    - -5.82
    - 13.27
  rotation_bounds_deg:
    x:
    - -1.53
    - 1.68
    y:
    - -3.87
    - 0.9
    z:
    - -3.84
    - 4.54
- name: mouth_left_0
  group: mouth
  kind: skin
  vertex: 1403
  pivot_m:
  - 0.009217
  - -0.051251
  - 0.10245
  frame:
    x_axis:
    - 0.8809111780122666
    - 0.0
    - -0.47328162488421327
    y_axis:
    - 0.07924900327925029
    - 0.9858812890551321
    - 0.14750484524325544
    z_axis:
    - 0.46659949842695553
    - -0.1674457640282111
    - 0.868473847721808
  translation_bounds_mm:
    x:
    - -49.77
    - 61.41
    y:
    - -50.15
    - 26.47
    z:
    - -84.85
    - 83.44
  rotation_bounds_deg:
    x:
    - -36.95
    - 41.45
    y:
    - -90.0
    - 89.46
    z:
    - -49.13
    - 52.66
- name: mouth_right_0
  group: mouth
  kind: skin
  vertex: 2937
  pivot_m:
  - -0.009217
  - -0.051251
  - 0.10245
  frame:
    x_axis:
    - 0.8809111780122666
    - 0.0
    - 0.47328162488421327
    y_axis:
    - -0.07924900327925029
    - 0.9858812890551321
    - 0.14750484524325544
    z_axis:
    - -0.46659949842695553
    - -0.1674457640282111
    - 0.868473847721808
  translation_bounds_mm:
    x:
    - -47.88
    - 34.43
    y:
    - -46.13
    - 30.5
    z:
    - -37.31
    - 41.65
  rotation_bounds_deg:
    x:
    - -35.07
    - 38.06
    y:
    - -77.18
    - 68.73
    z:
    - -65.28
    - 59.51
- name: mouth_left_1
  group: mouth
  kind: skin
  vertex: 1413
  pivot_m:
  - 0.011386
  - -0.04366
  - 0.103233
  frame:
    x_axis:
    - 0.8765101633962581
    - -6.938893903907228e-18
    - -0.4813833539530268
    y_axis:
    - -0.052371366155407044
    - 0.994064374464059
    - -0.09535858340178584
    z_axis:
    - 0.47852604262472626
    - 0.10879347140972688
    - 0.8713075272878914
  translation_bounds_mm:
    x:
    - -47.09
    - 37.49
    y:
    - -64.23
    - 74.65
    z:
    - -32.12
    - 37.53
  rotation_bounds_deg:
    x:
    - -12.78
    - 15.31
    y:
    - -9.71
    - 11.49
    z:
    - -11.23
    - 9.25
- name: mouth_right_1
  group: mouth
  kind: skin
  vertex: 2947
  pivot_m:
  - -0.011386
  - -0.04366
  - 0.103233
  frame:
    x_axis:
    - 0.8765101633962581
    - 6.938893903907228e-18
    - 0.4813833539530268
    y_axis:
    - 0.052371366155407044
    - 0.994064374464059
    - -0.09535858340178584
    z_axis:
    - -0.47852604262472626
    - 0.10879347140972688
    - 0.8713075272878914
  translation_bounds_mm:
    x:
    - -38.52
    - 43.67
    y:
    - -55.06
    - 64.78
    z:
    - -29.67
    - 36.8
  rotation_bounds_deg:
    x:
    - -15.19
    - 15.38
    y:
    - -19.1
    - 17.03
    z:
    - -9.34
    - 9.25
- name: mouth_left_2
  group: mouth
  kind: skin
  vertex: 1375
  pivot_m:
  - 0.019666
  - -0.046543
  - 0.095691
  frame:
    x_axis:
    - 0.7244435749214613
    - 0.0
    - -0.6893341038676478
    y_axis:
    - 0.20230707074547852
    - 0.9559646355454491
    - 0.21261106441773117
    z_axis:
    - 0.6589790253728848
    - -0.29348188289306154
    - 0.6925424380730371
  translation_bounds_mm:
    x:
    - -40.86
    - 48.11
    y:
    - -42.02
    - 45.27
    z:
    - -33.53
    - 38.2
  rotation_bounds_deg:
    x:
    - -16.87
    - 17.0
    y:
    - -17.61
    - 16.89
    z:
    - -21.34
    - 21.57
- name: mouth_right_2
  group: mouth
  kind: skin
  vertex: 2909
  pivot_m:
  - -0.019666
  - -0.046543
  - 0.095691
  frame:
    x_axis:
    - 0.7244435749214613
    - 0.0
    - 0.6893341038676478
    y_axis:
    - -0.20230707074547852
    - 0.9559646355454491
    - 0.21261106441773117
    z_axis:
    - -0.6589790253728848
    - -0.29348188289306154
    - 0.6925424380730371
  translation_bounds_mm:
    x:
    - -52.39
    - 45.45
    y:
    - -32.6
    - 41.73
    z:
    - -31.33
    - 34.99
  rotation_bounds_deg:
    x:
    - -13.57
    - 14.06
    y:
    - -17.15
    - 18.94
    z:
    - -24.49
    - 20.51
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.29675231036282673
    - 0.001146074944073488
    - 0.00012444502918037558
    translation_m:
    - -6.770970934727284e-06
    - 0.00045797563429188204
    - -0.007332986145577423
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.025131278673138132
      - -0.06138907877314019
      - 0.007131221530435813
      translation_m:
      - 0.006200302312432205
      - -0.005178301254982815
      - 0.00193199126989026
    lever_mm: 27.453483889291054
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.01039010865420713
      - -0.009907881239427778
      - -0.03530912614734379
      translation_m:
      - -0.009555309162522906
      - -0.0028802655138621324
      - -0.008167457366808805
    lever_mm: 42.624210732323526
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0011636735554113266
      - 0.039195202044972156
      - 0.037020762876637026
      translation_m:
      - -0.0006673387049469359
      - 0.016618889570338715
      - -0.0015672985269231676
    lever_mm: 55.21694240024814
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.006715545610065583
      - -0.046501507725881464
      - -0.03471715907041844
      translation_m:
      - 0.005555409051209343
      - 0.018067404288847254
      - -0.007749008724563497
    lever_mm: 67.5221432758465
  command_limits:
  - -0.13565950525438805
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.6109123442946
  stroke_mm: 8.344
  rotation_range_deg: 19.309
  servo:
    board: 0
    channel: 0
    min_pulse_us: 1468.0
    max_pulse_us: 1701.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: jaw.a1
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 9.769774134198454e-05
    - 0.08630326667268179
    - -0.0002693864226314951
    translation_m:
    - -0.00014132286240937513
    - 1.5696032334346406e-05
    - -5.108629732236337e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0014811833839038604
      - 0.000971251344798953
      - 0.016713213710845956
      translation_m:
      - 0.0004741981696297503
      - -0.003835596175538253
      - 0.0005903673365987069
    lever_mm: 22.508447918581997
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.028446265102699663
      - 0.3650595022815193
      - -0.019875901194452483
      translation_m:
      - 0.006370808536002206
      - 0.002991338410765237
      - 0.01844426291843445
    lever_mm: 113.65533300333455
  command_limits:
  - -1.0
  - 0.999443077274957
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002785389248501
  stroke_mm: 0.302
  rotation_range_deg: 9.887
  servo:
    board: 0
    channel: 1
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: jaw.a2
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.046825823354105685
    - 0.0008755700280546507
    - -4.3071084864518104e-05
    translation_m:
    - 3.3025241416461616e-06
    - 0.0013008202552486495
    - -0.007372850262881294
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004127682507392067
      - 0.016904778818498147
      - 0.05512816898918601
      translation_m:
      - 0.0015369791278350838
      - 0.003742109746436326
      - -0.002006227608483702
    lever_mm: 13.248949704033162
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.057114797554157694
      - -0.07360069051378247
      - -0.09138183764530122
      translation_m:
      - -0.0016314554970158922
      - -0.000939371087521099
      - -0.0017549759178904923
    lever_mm: 7.55138082800877
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.007319655188765687
      - 0.016028179519425208
      - 0.0503165901111833
      translation_m:
      - 0.0018915111834091384
      - -0.0033287897901938244
      - 0.0011234118845928006
    lever_mm: 11.707043951855264
  command_limits:
  - -0.9999999999999999
  - 0.0036499548679871253
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.9272663770813
  stroke_mm: 7.514
  rotation_range_deg: 2.693
  servo:
    board: 0
    channel: 2
    min_pulse_us: 1273.0
    max_pulse_us: 1506.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyeball_left.a0
  module: face
  control_point: eyeball_left
  pose_per_unit:
    rotation_rad:
    - -0.476413043230447
    - 0.0460499326536595
    - 0.00011706624701825926
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9991195305876117
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.004404285981487
  stroke_mm: 0.0
  rotation_range_deg: 54.823
  servo:
    board: 0
    channel: 3
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyeball_left.a1
  module: face
  control_point: eyeball_left
  pose_per_unit:
    rotation_rad:
    - 0.04541047357200116
    - 0.47478008878989386
    - -9.730982132457291e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999957275469922
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000021362310674
  stroke_mm: 0.0
  rotation_range_deg: 54.654
  servo:
    board: 0
    channel: 4
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: eyeball_right.a0
  module: face
  control_point: eyeball_right
  pose_per_unit:
    rotation_rad:
    - -0.4757261980914535
    - -0.04638340113310388
    - -9.875641073665227e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9991557074903854
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.004223245375291
  stroke_mm: 0.0
  rotation_range_deg: 54.75
  servo:
    board: 0
    channel: 5
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyeball_right.a1
  module: face
  control_point: eyeball_right
  pose_per_unit:
    rotation_rad:
    - -0.0456617564743854
    - 0.47522017195204486
    - 6.430564526854079e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999807967908912
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00009601696746
  stroke_mm: 0.0
  rotation_range_deg: 54.706
  servo:
    board: 0
    channel: 6
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: brow_left_0.a0
  module: face
  control_point: brow_left_0
  pose_per_unit:
    rotation_rad:
    - 0.025347248191546528
    - -0.031808900767872954
    - 0.044709770503667215
    translation_m:
    - 0.0006384251029131412
    - 0.008174777376034215
    - 8.457445540151849e-05
  couplings: []
  command_limits:
  - -0.5278923893775291
  - 1.0
  transmission: rocker
  lever_mm: 36.206740030648405
  half_range_deg: 13.089927104190956
  stroke_mm: 12.529
  rotation_range_deg: 5.291
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1349.0
    max_pulse_us: 1582.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - -0.024160122454290972
    - -0.029547131701407527
    - 0.04281998620525505
    translation_m:
    - 0.00059350740524487
    - -0.008138571088317855
    - -3.5615675580138676e-05
  couplings: []
  command_limits:
  - -1.0
  - 0.5333722598262891
  transmission: rocker
  lever_mm: 36.15778640203525
  half_range_deg: 13.043147136537957
  stroke_mm: 12.513
  rotation_range_deg: 5.04
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1350.0
    max_pulse_us: 1583.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.020745778955608946
    - -0.058760862720660924
    - 0.0031523772633640975
    translation_m:
    - 0.0010432674496741276
    - 0.003299732609139011
    - 0.004661992889606304
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0016684533853915543
      - 0.022303393541631775
      - -0.015039587934782588
      translation_m:
      - 0.0008878706475170535
      - 0.0002458794704388672
      - -0.00030985478928895053
    lever_mm: 5.234517074255591
  command_limits:
  - -0.868918813050882
  - 1.0
  transmission: rocker
  lever_mm: 31.267683372157475
  half_range_deg: 10.701374431215323
  stroke_mm: 10.851
  rotation_range_deg: 6.681
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1376.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.01858919759105734
    - 0.04618037803440004
    - -0.008018328427416661
    translation_m:
    - -0.0010259817807828757
    - 0.00329901806012646
    - 0.004737711680457722
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0005510911302792057
      - -0.020430140034118686
      - 0.017395259679479563
      translation_m:
      - -0.0008966681785092118
      - 0.00024807050840957396
      - -0.0003058550459846541
    lever_mm: 5.264305258006461
  command_limits:
  - -0.8654302180574159
  - 1.0
  transmission: rocker
  lever_mm: 31.51919442724194
  half_range_deg: 10.721387380990963
  stroke_mm: 10.938
  rotation_range_deg: 5.389
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1391.0
    max_pulse_us: 1625.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.34986570264821304
    - -0.22898913542893778
    - -0.39342493785559635
    translation_m:
    - 0.002116585911933416
    - 0.011014356361472879
    - -0.007266859566925731
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.09521634515830824
      - -0.11255630640954772
      - 0.004601883151693364
      translation_m:
      - -0.0020519341031309513
      - 0.0020903862867814684
      - -0.0019491691200026657
    lever_mm: 12.755070802052337
  command_limits:
  - -1.0
  - 0.2490280091885577
  transmission: rocker
  lever_mm: 48.448192409358455
  half_range_deg: 16.01245116432031
  stroke_mm: 16.692
  rotation_range_deg: 41.087
  servo:
    board: 0
    channel: 11
    min_pulse_us: 1450.0
    max_pulse_us: 1683.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_0.a0
  module: face
  control_point: eyelid_right_0
  pose_per_unit:
    rotation_rad:
    - -0.3473636188464771
    - 0.23065960366366411
    - 0.3924159470574757
    translation_m:
    - -0.002246825452871101
    - 0.011185739691095584
    - -0.007383721914106383
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08313043961556488
      - 0.09890704064414382
      - -0.0003719994599592656
      translation_m:
      - 0.0023586133433368774
      - 0.0018990402698487708
      - -0.0022760633076098413
    lever_mm: 13.733042523689491
  command_limits:
  - -1.0
  - 0.24905689680264403
  transmission: rocker
  lever_mm: 49.26771854798307
  half_range_deg: 16.01208083570598
  stroke_mm: 16.975
  rotation_range_deg: 40.978
  servo:
    board: 0
    channel: 12
    min_pulse_us: 1317.0
    max_pulse_us: 1550.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_1.a0
  module: face
  control_point: eyelid_left_1
  pose_per_unit:
    rotation_rad:
    - -0.004369884324077606
    - -0.016016177786489325
    - 0.013619579315236552
    translation_m:
    - 5.489091896004141e-05
    - -0.00031162601524052365
    - -0.0003636502114513814
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.003459951964103574
      - 0.0034459222421511673
      - 0.00018978520577969302
      translation_m:
      - 6.740914671124109e-05
      - -3.3081917586159646e-05
      - 6.827506326990367e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.008933080761105711
      - 0.007196337846199659
      - 0.011902725705259375
      translation_m:
      - -6.559963526325725e-05
      - -0.00035726595138061757
      - 0.0002241081600799216
    lever_mm: 1.6690996323149998
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008888057397035723
      - 0.0050578827139856385
      - 0.023890677233217427
      translation_m:
      - 0.000952593104263796
      - -0.005535132024209342
      - 0.0012415612753833016
    lever_mm: 22.494365812356037
  command_limits:
  - -1.0
  - 0.3499084553634683
  transmission: rocker
  lever_mm: 1.8850953438138636
  half_range_deg: 14.815819488007369
  stroke_mm: 0.651
  rotation_range_deg: 1.661
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1437.0
    max_pulse_us: 1670.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - -0.014975510846298185
    - 0.013864599275391772
    - 0.015573495660034756
    translation_m:
    - 0.0005425831397765353
    - 0.0030757165232810518
    - 0.003558640986875508
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.013336701827337802
      - -0.007769193446283242
      - -0.0009941979452186985
      translation_m:
      - 0.0006706375926390896
      - 0.00037177164489472103
      - -0.0017564638756459464
    lever_mm: 6.794812152490681
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.10378504246288371
      - 0.016010963824512534
      - 0.027764073823344892
      translation_m:
      - -0.0004704968645645267
      - 5.203050827477938e-05
      - 0.0004837781361997209
    lever_mm: 2.3996431765050525
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0031621197175411503
      - 0.002520676144069584
      - 0.008455185958989671
      translation_m:
      - 0.0006245380969991552
      - 0.00278265176495657
      - -0.0007419290143991657
    lever_mm: 10.447452155069378
  command_limits:
  - -0.22076504077739492
  - 1.0
  transmission: rocker
  lever_mm: 16.78652942086679
  half_range_deg: 16.38316902265141
  stroke_mm: 5.78
  rotation_range_deg: 1.796
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1454.0
    max_pulse_us: 1688.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.005059402653763836
    - -0.00030120244110699027
    - -0.000302150558995168
    translation_m:
    - -0.0006692220713010032
    - -0.004117133671739998
    - 0.001644016430391784
  couplings: []
  command_limits:
  - -1.0
  - 0.06987356885248752
  transmission: rocker
  lever_mm: 13.988507039786633
  half_range_deg: 18.693797643259252
  stroke_mm: 4.797
  rotation_range_deg: 0.311
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1480.0
    max_pulse_us: 1713.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.004940103198827182
    - 0.00029845145236578825
    - 0.0004484132090456813
    translation_m:
    - 0.0006690420838795344
    - -0.004117044745537937
    - 0.0016440976830592688
  couplings: []
  command_limits:
  - -1.0
  - 0.06971921898613742
  transmission: rocker
  lever_mm: 13.986315459868827
  half_range_deg: 18.696494972723478
  stroke_mm: 4.796
  rotation_range_deg: 0.305
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1287.0
    max_pulse_us: 1520.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - 0.018452177617048003
    - 0.04344319563865378
    - -0.06669460129346602
    translation_m:
    - -0.005089093461932374
    - 0.01693353058036282
    - 0.002779218418630794
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.020046124789058546
      - -0.05652988375090448
      - -0.046500946561154395
      translation_m:
      - -0.0005863128703915114
      - -0.015613949060970241
      - 0.010230224955243858
    lever_mm: 58.504131507702645
  command_limits:
  - -0.0743340244769946
  - 1.0
  transmission: rocker
  lever_mm: 56.06922064308175
  half_range_deg: 18.616184114373894
  stroke_mm: 19.229
  rotation_range_deg: 5.029
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1288.0
    max_pulse_us: 1521.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - -0.018735646498758418
    - 0.002114763560103263
    - -0.0571092896755259
    translation_m:
    - -0.003770217292051917
    - -0.017837913986448847
    - 0.0020245801570108585
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.019057409056940148
      - -0.021429920379180838
      - -0.048926038533866664
      translation_m:
      - -0.0016718589725666002
      - 0.0132501100909552
      - -0.005011783035805996
    lever_mm: 44.253307736954895
  command_limits:
  - -1.0
  - 0.06357707771517751
  transmission: rocker
  lever_mm: 56.90913738600343
  half_range_deg: 18.804466943726233
  stroke_mm: 19.51
  rotation_range_deg: 3.665
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1286.0
    max_pulse_us: 1519.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.03293050540368558
    - 0.16700627088164613
    - -0.06865609915614168
    translation_m:
    - -0.013758097649050779
    - 0.0028726444056675587
    - 0.01611709619880169
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.002140905011478049
      - 0.006688687136537483
      - 0.03793072786657508
      translation_m:
      - 0.0007598864292967984
      - -0.008005180808170989
      - 0.0016801364730473728
    lever_mm: 40.97894778221035
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.07492405861980031
      - -0.03695018859884172
      - 0.09677089483885483
      translation_m:
      - 0.0029313709124589773
      - -0.002752499048265408
      - 0.0013175754518109702
    lever_mm: 21.10826002551701
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.04906334370352658
      - -0.019556039275839782
      - -0.026517379056318506
      translation_m:
      - 0.007909172412996688
      - -0.00877570434353455
      - -0.005299518849399535
    lever_mm: 64.59047506998024
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05129192999108413
      - 0.037134692522737316
      - -0.015107370495050104
      translation_m:
      - -0.008468549855783743
      - -0.008837797278210458
      - -0.005500541603398819
    lever_mm: 66.94134461020164
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.038217230627278845
      - 0.04558542830691957
      - 0.10261995536469574
      translation_m:
      - -0.010212282335012255
      - 4.246600770683998e-05
      - -0.004745118987954597
    lever_mm: 56.17426784788335
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.007548511859054346
      - -0.035461857530302204
      - -0.03057706348728057
      translation_m:
      - 0.011760443007247713
      - -0.0031514605079782988
      - -0.005138148177545123
    lever_mm: 65.92272814109411
  command_limits:
  - -1.0
  - 0.7294886778026279
  transmission: rocker
  lever_mm: 106.67500242171549
  half_range_deg: 11.564111553138732
  stroke_mm: 36.984
  rotation_range_deg: 18.188
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1401.0
    max_pulse_us: 1634.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.01752723561817658
    - -0.09889405980220485
    - -0.15581777360805457
    translation_m:
    - -0.005368152651305902
    - 0.022680842781079253
    - 0.001512038578939751
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008731662908537802
      - 0.0074745383077851795
      - 0.017869529834907204
      translation_m:
      - 0.0007404161507488044
      - -0.0031881768661904705
      - 0.0009861669483933948
    lever_mm: 13.883229251917632
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.054202214605692446
      - -0.0202419367417403
      - -0.08705603895984981
      translation_m:
      - -0.0015656039422101784
      - 0.001999588559625919
      - 0.0009154480210667525
    lever_mm: 10.96382043453144
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.004353228826728722
      - -0.035986393352597526
      - 0.012936506532316415
      translation_m:
      - 0.00196617015130441
      - -0.006941855466218557
      - -0.004643493302303354
    lever_mm: 34.846716473052986
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0027870020883440185
      - 0.02869933729689681
      - -0.0059052993109879335
      translation_m:
      - -0.0061303662699825345
      - -0.0008673831857998314
      - -0.003167773268293694
    lever_mm: 28.245783719987195
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004510239667327115
      - 0.045026945060349134
      - 0.012979558861647913
      translation_m:
      - -0.0020382796291664633
      - 0.017898605343617275
      - -0.008599212994931561
    lever_mm: 81.07092978208829
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0011033041110106367
      - -0.021216660817552083
      - 0.021659789822455984
      translation_m:
      - 0.006217353614521633
      - 0.0004962251475889309
      - -0.0032663960351558743
    lever_mm: 28.59475087935642
  command_limits:
  - -1.0
  - 0.40310565576585344
  transmission: rocker
  lever_mm: 94.85911961759045
  half_range_deg: 14.254094064700675
  stroke_mm: 32.772
  rotation_range_deg: 14.903
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1336.0
    max_pulse_us: 1569.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.09931599700383344
    - 0.12863253050577467
    - 0.11417691217244275
    translation_m:
    - 0.01852742549976691
    - -0.005943230334640807
    - -0.004923746030761877
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.000432418142986349
      - 0.004407578265952703
      - -0.0019104528747853466
      translation_m:
      - 0.00017161350753535745
      - 0.0005723496301497292
      - -0.0006529734438488845
    lever_mm: 4.793171490722574
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.1267386619335189
      - -0.23711858445726874
      - -0.1372596788223459
      translation_m:
      - -0.010916317486643616
      - 9.605089771911636e-05
      - -0.0117972236818572
    lever_mm: 87.04272922325822
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0366902646230562
      - 0.020245010247913597
      - 0.012032768119844333
      translation_m:
      - 0.00812175676421929
      - -0.012743329939528817
      - -0.0028799782747732016
    lever_mm: 83.30699457083047
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05041600241660849
      - -0.04621708921872457
      - 0.016280607663637543
      translation_m:
      - -0.006059437219587572
      - -0.009950451587339508
      - -0.002890674805750295
    lever_mm: 65.00350881668219
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.015128649209566272
      - 0.02027298228297192
      - 0.06056651778703509
      translation_m:
      - -0.011221442074237909
      - 0.0015317167492812376
      - -0.006128927413471156
    lever_mm: 69.73662840482646
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.056465288982599664
      - 0.006148641964418501
      - -0.10632775612567857
      translation_m:
      - 0.011848737198974352
      - -0.005583475598497099
      - -0.003826881756032591
    lever_mm: 73.89810144833356
  command_limits:
  - -1.0
  - 0.8794737053988988
  transmission: rocker
  lever_mm: 108.69006054603626
  half_range_deg: 10.641276833269242
  stroke_mm: 37.722
  rotation_range_deg: 21.388
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1391.0
    max_pulse_us: 1624.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.04079796021334789
    - 0.1824372133843377
    - 0.41938774363450704
    translation_m:
    - 0.0036835481970360347
    - 0.025109309796144143
    - -0.00954518255575524
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0024510962141278854
      - -0.0016970465447300326
      - 0.007607300867977986
      translation_m:
      - 0.00023963028739492067
      - 0.0036743853677047894
      - -0.0006513348267880409
    lever_mm: 14.842187995203563
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.024087990567392244
      - 0.008802049406866887
      - -0.11015429712692898
      translation_m:
      - 0.0017130235982407585
      - 0.000677230428780439
      - 0.0008166980663024369
    lever_mm: 7.997771818695213
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.00664044570633033
      - 0.00810511422174567
      - 0.02582679256846583
      translation_m:
      - 0.0027424201721492894
      - 0.00034704744506334676
      - 0.0020204801228744284
    lever_mm: 13.590417107182098
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.00894667057817281
      - -0.007870699089147844
      - -0.015881359528576815
      translation_m:
      - 0.0036992821732157277
      - -0.0062235364350100965
      - -0.00015520647449491644
    lever_mm: 28.743364400417736
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0035490067744732997
      - -0.007035469121094512
      - -0.02537670778717175
      translation_m:
      - -0.002281355494624622
      - -0.0027464998547510793
      - 0.0033353961222573805
    lever_mm: 19.39332319191544
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.01149663737180445
      - -0.017404298386998186
      - -0.020593978606020077
      translation_m:
      - -0.00021620100218546954
      - 0.017933881454776736
      - -0.008192010340588411
    lever_mm: 78.26241585938257
  command_limits:
  - -1.0
  - 0.370577102753218
  transmission: rocker
  lever_mm: 107.61957002984316
  half_range_deg: 14.592393204164846
  stroke_mm: 37.162
  rotation_range_deg: 36.058
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1332.0
    max_pulse_us: 1566.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.05418312286516775
    - -0.32885936518692854
    - 0.10148024898500206
    translation_m:
    - -0.003499575437064698
    - 0.0024460031612274736
    - 0.009052984865524395
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010516685285687128
      - -0.00172526260009564
      - 0.0028899659462651994
      translation_m:
      - 0.00021637225386860286
      - -0.00045007905271257393
      - -5.696819031913234e-05
    lever_mm: 2.2070339889755637
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.09284987441790551
      - 0.13444889291487086
      - -0.10191299519386565
      translation_m:
      - 0.003171696617938949
      - 0.0003573505764675316
      - 0.005950098695628219
    lever_mm: 29.648538269303568
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.010037551532201669
      - 0.04295282521871907
      - -0.014281404481403618
      translation_m:
      - -0.005423155422328699
      - 0.0036489439855756584
      - 0.004840148811929873
    lever_mm: 35.713838219036845
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02484498174065546
      - -0.003911363985382653
      - -0.003909280223415729
      translation_m:
      - 0.001837581630806526
      - 0.0025218193459981566
      - 0.004969820897013917
    lever_mm: 25.76713466810025
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.05843388978810324
      - -0.05590644842690395
      - 0.00858643996791104
      translation_m:
      - 0.003996249083775467
      - -0.0018889024035916495
      - 0.0032393147306578403
    lever_mm: 24.06297532963562
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.007744664366299055
      - 0.11482232727785235
      - -0.004568176590596825
      translation_m:
      - 0.0007087702591517999
      - 0.00044048699237291217
      - 0.0023342771573657372
    lever_mm: 10.885108896512998
  command_limits:
  - -0.5192992594577812
  - 1.0
  transmission: rocker
  lever_mm: 43.95093915083776
  half_range_deg: 13.163963501922424
  stroke_mm: 15.207
  rotation_range_deg: 30.328
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1348.0
    max_pulse_us: 1581.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.0873574298759863
    - -0.009317127172044968
    - 0.04256119709278246
    translation_m:
    - 0.005968987423049468
    - -0.006478035862142806
    - 0.00035192194563459027
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0023538879353827854
      - 0.00024641034842926056
      - 0.003239024654851674
      translation_m:
      - -5.339775066427572e-05
      - 0.0004257887349658138
      - -9.827930434349699e-05
    lever_mm: 2.308667028334688
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.21659980033497644
      - 0.39864087769942486
      - 0.1373608846707353
      translation_m:
      - 1.0438933017578385e-05
      - 0.0032577944864407597
      - 0.013663549827479646
    lever_mm: 73.66268539113686
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.046461956076862126
      - 0.10932783036176912
      - -0.09900651406043842
      translation_m:
      - 0.0005899534564518453
      - -0.0005616082275870573
      - -0.005187316540794872
    lever_mm: 27.536533469040148
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.054955695669829004
      - -0.02823800202175146
      - 0.06338923989639199
      translation_m:
      - 0.003165434694497763
      - -0.004408592476287264
      - -0.0022721728952595998
    lever_mm: 30.85540066548946
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.015008987773176462
      - -0.09719799642134999
      - 0.016568718950759193
      translation_m:
      - -0.0032501067049634973
      - 0.004358675639706983
      - 0.0002612294941790503
    lever_mm: 28.545624742758438
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0688664521195495
      - 0.009074278477565487
      - -0.02457982310816186
      translation_m:
      - 0.0005393025121664459
      - 0.0006020337280155005
      - -0.003448332396304517
    lever_mm: 18.573788281358336
  command_limits:
  - -1.0
  - 0.8193534536808801
  transmission: rocker
  lever_mm: 46.23141592353437
  half_range_deg: 10.992916170047328
  stroke_mm: 16.039
  rotation_range_deg: 10.176
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1372.0
    max_pulse_us: 1606.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.06350687874463724
    - 0.017280192031140274
    - 0.02033191603781837
    translation_m:
    - 0.006436455275794765
    - 0.009232448185760928
    - 0.0025785907292275507
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0005288951069470998
      - -0.002840560473611824
      - -0.005590867330779745
      translation_m:
      - -0.00030611883880433076
      - -0.003171649897227984
      - 0.0010149401989534982
    lever_mm: 18.806217128369543
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07895336173296312
      - 0.10119125609476036
      - -0.1806215436349775
      translation_m:
      - 0.007029395562188089
      - -0.0007743661800433902
      - 0.008235029631365999
    lever_mm: 61.043957919539224
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.15953981195615638
      - 0.11116430894941468
      - 0.22026679326035067
      translation_m:
      - -0.004605437112164771
      - 0.00262475617469123
      - -0.0016591362412913294
    lever_mm: 31.236433895159742
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06169590870072575
      - -0.012363530041923745
      - 0.04521346973406619
      translation_m:
      - -0.002091532996700877
      - 0.00990307483902369
      - 0.004645668917075709
    lever_mm: 62.62938101328326
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.07246268225297778
      - 0.027080301150806348
      - -0.008128597121827215
      translation_m:
      - 0.005426042972101358
      - -0.004412141305731986
      - 0.006427332482515347
    lever_mm: 53.4157304991892
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.023372916963207268
      - -0.07989760754892915
      - 0.03402123316100183
      translation_m:
      - -0.004282669235522238
      - -0.0013513539579566006
      - 0.0009840480336495352
    lever_mm: 25.854006346075312
  command_limits:
  - -0.9525874729699254
  - 1.0
  transmission: rocker
  lever_mm: 64.93198640157573
  half_range_deg: 10.242818965533766
  stroke_mm: 22.545
  rotation_range_deg: 7.706
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1381.0
    max_pulse_us: 1614.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.10329326292046206
    - 0.02121479413146175
    - 0.10443423412921167
    translation_m:
    - 0.0019977243120911053
    - 0.005727612717476881
    - -0.0019227423473204667
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0013377676302846996
      - 0.008953307381576037
      - 0.02610050868423702
      translation_m:
      - 0.0004806675988233176
      - -0.005115831852937583
      - 0.0012930527253173407
    lever_mm: 28.92514337901589
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.08979447046411644
      - -0.002149593420199885
      - -0.037461475069442744
      translation_m:
      - -0.0010587776429837883
      - 0.005885289679188536
      - 0.009857647064823344
    lever_mm: 62.94052604925985
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04309751309883369
      - -0.25458062800432935
      - 0.01513831748858135
      translation_m:
      - 0.0038129286882622126
      - -0.003270281347592693
      - 0.00169774642984787
    lever_mm: 28.946125851792637
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.004546779285543203
      - 0.023011770998024133
      - 0.005114868943544872
      translation_m:
      - 0.007619851012573489
      - -0.014070416818654312
      - -0.007973253334286584
    lever_mm: 97.59525302448559
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019296178211193147
      - 0.10046929404563254
      - 0.030423284487624793
      translation_m:
      - -0.007583571477698534
      - -0.012125632210341547
      - -0.011144235590572028
    lever_mm: 98.9784798993822
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0017059335594524615
      - -0.040188645732755233
      - -0.032629637328942425
      translation_m:
      - 0.011519718123424356
      - -0.0023522355823513566
      - -0.006522179620613982
    lever_mm: 73.39856289680914
  command_limits:
  - -1.0
  - 0.8948095098313427
  transmission: rocker
  lever_mm: 34.7383778215404
  half_range_deg: 10.555150740076348
  stroke_mm: 12.058
  rotation_range_deg: 16.112
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1377.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.07870222529414207
    - -0.006128353879962588
    - 0.11088002975138025
    translation_m:
    - 0.0031241018813032433
    - 0.0002080489562799016
    - -0.00021456903997333704
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002904363893459147
      - -0.00044004825140467503
      - -8.798668790636292e-05
      translation_m:
      - 7.78295811765489e-06
      - -0.0006956453831467743
      - 0.0005017881432109047
    lever_mm: 4.547371770864824
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.03613243481049827
      - -0.1625526163240951
      - 0.05355053011720752
      translation_m:
      - 0.008201863371548917
      - -0.0021507777861925685
      - 0.002855822149676337
    lever_mm: 47.43234117849934
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.10815160198754806
      - -0.2605288155404056
      - -0.09462422779754454
      translation_m:
      - -3.312140836820676e-05
      - 0.0017357442005901354
      - 0.006724600949605961
    lever_mm: 36.81844932675693
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.009739530890675573
      - 0.04692177354655528
      - 0.020742509403995052
      translation_m:
      - -0.006241439498870697
      - 0.014247356847275834
      - 0.0073964572372177545
    lever_mm: 91.3083582282257
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019318841303481268
      - 0.07983350917588265
      - 0.010300582574755001
      translation_m:
      - 0.0037980501776174428
      - 0.012633663905487782
      - 0.004902357084382246
    lever_mm: 74.60965106578756
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01667953105768726
      - -0.007015179290003511
      - -0.05734290479704698
      translation_m:
      - 0.009295669387388607
      - -0.003429752521039374
      - 0.006521097348209987
    lever_mm: 62.88269256114847
  command_limits:
  - -1.0
  - 0.8394404655537163
  transmission: rocker
  lever_mm: 16.637635865628887
  half_range_deg: 10.872871601190699
  stroke_mm: 5.773
  rotation_range_deg: 14.345
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1393.0
    max_pulse_us: 1626.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: neck.yaw
  module: neck
  control_point: ''
  pose_per_unit:
    rotation_rad:
    - 0.0
    - 0.7853981633974483
    - 0.0
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 45.0
  stroke_mm: 0.0
  rotation_range_deg: 90.0
  servo:
    board: 1
    channel: 12
    min_pulse_us: 995.0
    max_pulse_us: 2005.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 90.9
- name: neck.pitch
  module: neck
  control_point: ''
  pose_per_unit:
    rotation_rad:
    - 0.4363323129985824
    - 0.0
    - 0.0
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 25.0
  stroke_mm: 0.0
  rotation_range_deg: 50.0
  servo:
    board: 1
    channel: 13
    min_pulse_us: 1217.0
    max_pulse_us: 1783.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 50.940000000000005
- name: neck.roll
  module: neck
  control_point: ''
  pose_per_unit:
    rotation_rad:
    - 0.0
    - 0.0
    - 0.3490658503988659
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 20.0
  stroke_mm: 0.0
  rotation_range_deg: 40.0
  servo:
    board: 1
    channel: 14
    min_pulse_us: 1272.0
    max_pulse_us: 1728.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 41.04
regions:
  eye:
    vertices: 488
    control_points:
    - eyeball_left
    - eyeball_right
    - eyelid_left_0
    - eyelid_right_0
    - eyelid_left_1
    - eyelid_right_1
    blendshapes:
    - eyeBlinkLeft
    - eyeLookDownLeft
    - eyeLookInLeft
    - eyeLookOutLeft
    - eyeLookUpLeft
    - eyeSquintLeft
    - eyeWideLeft
    - eyeBlinkRight
    - eyeLookDownRight
    - eyeLookInRight
    - eyeLookOutRight
    - eyeLookUpRight
    - eyeSquintRight
    - eyeWideRight
  brow:
    vertices: 110
    control_points:
    - brow_left_0
    - brow_right_0
    - brow_left_1
    - brow_right_1
    blendshapes:
    - browDownLeft
    - browDownRight
    - browInnerUp
    - browOuterUpLeft
    - browOuterUpRight
  nose:
    vertices: 28
    control_points:
    - nose_left_0
    - nose_right_0
    blendshapes:
    - noseSneerLeft
    - noseSneerRight
  cheek:
    vertices: 104
    control_points:
    - cheek_left_0
    - cheek_right_0
    blendshapes:
    - cheekPuff
    - cheekSquintLeft
    - cheekSquintRight
  mouth:
    vertices: 177
    control_points:
    - mouth_left_0
    - mouth_right_0
    - mouth_left_1
    - mouth_right_1
    - mouth_left_2
    - mouth_right_2
    blendshapes:
    - mouthClose
    - mouthFunnel
    - mouthPucker
    - mouthLeft
    - mouthRight
    - mouthSmileLeft
    - mouthSmileRight
    - mouthFrownLeft
    - mouthFrownRight
    - mouthDimpleLeft
    - mouthDimpleRight
    - mouthStretchLeft
    - mouthStretchRight
    - mouthRollLower
    - mouthRollUpper
    - mouthShrugLower
    - mouthShrugUpper
    - mouthPressLeft
    - mouthPressRight
    - mouthLowerDownLeft
    - mouthLowerDownRight
    - mouthUpperUpLeft
    - mouthUpperUpRight
  jaw:
    vertices: 986
    control_points:
    - jaw
    blendshapes:
    - jawForward
    - jawLeft
    - jawRight
    - jawOpen
  static:
    vertices: 1532
    control_points: []
    blendshapes: []
