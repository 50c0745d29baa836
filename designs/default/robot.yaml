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
    - -0.15
    - 0.16
    y:
    - -1.58
    - 0.61
    z:
    - -8.53
    - 9.71
  rotation_bounds_deg:
    x:
    - -2.29
    - 19.79
    y:
    - -5.03
    - 4.98
    z:
    - -0.02
    - 0.02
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
    - -29.2
    - 29.19
    y:
    - -29.1
    - 29.1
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
    - -29.21
    - 29.2
    y:
    - -29.14
    - 29.14
    z:
    - -0.02
    - 0.02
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
    - -1.33
    - 2.99
    y:
    - -7.48
    - 9.41
    z:
    - -1.5
    - 2.07
  rotation_bounds_deg:
    x:
    - -4.84
    - 1.79
    y:
    - -6.46
    - 10.21
    z:
    - -3.53
    - 5.61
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
    - -3.02
    - 1.33
    y:
    - -7.5
    - 9.22
    z:
    - -1.57
    - 2.2
  rotation_bounds_deg:
    x:
    - -6.25
    - 2.91
    y:
    - -11.02
    - 7.1
    z:
    - -6.08
    - 3.8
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
    - -2.26
    - 2.4
    y:
    - -3.77
    - 4.78
    z:
    - -5.01
    - 6.3
  rotation_bounds_deg:
    x:
    - -6.56
    - 9.31
    y:
    - -8.03
    - 8.74
    z:
    - -4.42
    - 4.58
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
    - -2.46
    - 2.33
    y:
    - -3.79
    - 4.85
    z:
    - -5.12
    - 6.53
  rotation_bounds_deg:
    x:
    - -6.17
    - 9.57
    y:
    - -8.45
    - 7.55
    z:
    - -4.72
    - 4.6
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
    - -2.57
    - 1.07
    y:
    - -12.63
    - 3.88
    z:
    - -3.11
    - 9.25
  rotation_bounds_deg:
    x:
    - -8.36
    - 26.28
    y:
    - -5.05
    - 16.36
    z:
    - -8.95
    - 26.29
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
    - -1.05
    - 2.58
    y:
    - -12.6
    - 3.86
    z:
    - -2.84
    - 9.08
  rotation_bounds_deg:
    x:
    - -8.96
    - 28.18
    y:
    - -16.3
    - 4.66
    z:
    - -26.71
    - 8.92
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
    - -0.78
    - 0.31
    y:
    - -1.12
    - 2.77
    z:
    - -2.06
    - 4.14
  rotation_bounds_deg:
    x:
    - -4.35
    - 5.61
    y:
    - -2.3
    - 1.29
    z:
    - -1.08
    - 1.24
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
    - -0.24
    - 0.74
    y:
    - -1.0
    - 2.79
    z:
    - -2.0
    - 4.29
  rotation_bounds_deg:
    x:
    - -4.32
    - 5.4
    y:
    - -1.56
    - 2.83
    z:
    - -1.58
    - 1.22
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
    - -0.58
    - 1.17
    y:
    - -1.98
    - 5.77
    z:
    - -2.36
    - 0.62
  rotation_bounds_deg:
    x:
    - -0.63
    - 0.64
    y:
    - -0.36
    - 0.6
    z:
    - -1.17
    - 0.73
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
    - -1.33
    - 0.78
    y:
    - -3.2
    - 6.77
    z:
    - -3.14
    - 1.49
  rotation_bounds_deg:
    x:
    - -1.07
    - 2.04
    y:
    - -0.66
    - 0.25
    z:
    - -0.55
    - 0.52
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
    - -6.21
    - 3.01
    y:
    - -16.65
    - 22.83
    z:
    - -2.59
    - 8.15
  rotation_bounds_deg:
    x:
    - -1.69
    - 1.52
    y:
    - -2.06
    - 4.39
    z:
    - -5.28
    - 4.21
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
    - -2.11
    - 5.08
    y:
    - -27.29
    - 31.99
    z:
    - -6.51
    - 12.29
  rotation_bounds_deg:
    x:
    - -2.83
    - 2.64
    y:
    - -3.65
    - 1.46
    z:
    - -4.08
    - 4.78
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
    - -28.43
    - 31.81
    y:
    - -46.74
    - 22.2
    z:
    - -26.31
    - 28.15
  rotation_bounds_deg:
    x:
    - -15.68
    - 16.9
    y:
    - -40.88
    - 39.29
    z:
    - -65.62
    - 51.75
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
    - -35.71
    - 34.24
    y:
    - -48.03
    - 24.61
    z:
    - -35.83
    - 38.14
  rotation_bounds_deg:
    x:
    - -15.06
    - 16.49
    y:
    - -40.33
    - 41.61
    z:
    - -54.94
    - 69.2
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
    - -40.61
    - 36.5
    y:
    - -42.93
    - 41.01
    z:
    - -30.45
    - 34.64
  rotation_bounds_deg:
    x:
    - -23.1
    - 19.11
    y:
    - -37.58
    - 34.16
    z:
    - -21.91
    - 22.39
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
    - -26.94
    - 32.16
    y:
    - -44.82
    - 42.63
    z:
    - -21.21
    - 26.93
  rotation_bounds_deg:
    x:
    - -16.54
    - 15.91
    y:
    - -33.22
    - 36.47
    z:
    - -36.58
    - 28.95
- name: mouth_left_2
  group: mouth
  kind: skin
  vertex: 1435
  pivot_m:
  - 0.023663
  - -0.043196
  - 0.093083
  frame:
    x_axis:
    - 0.7196193466643352
    - 0.0
    - -0.6943687751522207
    y_axis:
    - 0.14541324000807956
    - 0.97782623692539
    - 0.1507011612784843
    z_axis:
    - 0.6789720064455882
    - -0.20941788457610558
    - 0.7036626777674947
  translation_bounds_mm:
    x:
    - -57.85
    - 66.75
    y:
    - -47.7
    - 65.81
    z:
    - -42.1
    - 38.39
  rotation_bounds_deg:
    x:
    - -21.5
    - 19.14
    y:
    - -15.57
    - 15.56
    z:
    - -15.94
    - 22.22
- name: mouth_right_2
  group: mouth
  kind: skin
  vertex: 2969
  pivot_m:
  - -0.023663
  - -0.043196
  - 0.093083
  frame:
    x_axis:
    - 0.7196193466643354
    - -1.3877787807814457e-17
    - 0.6943687751522207
    y_axis:
    - -0.14541324000807956
    - 0.97782623692539
    - 0.15070116127848432
    z_axis:
    - -0.6789720064455882
    - -0.20941788457610558
    - 0.7036626777674948
  translation_bounds_mm:
    x:
    - -63.32
    - 54.78
    y:
    - -30.41
    - 44.61
    z:
    - -48.65
    - 40.67
  rotation_bounds_deg:
    x:
    - -21.95
    - 19.5
    y:
    - -17.19
    - 19.35
    z:
    - -22.37
    - 18.44
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.29054254538647906
    - -0.0006909732195350721
    - -9.825336888841203e-06
    translation_m:
    - 2.516649178764018e-06
    - 0.0006009762920729216
    - -0.008511697821101843
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.04873867633034623
      - 0.11898298220546423
      - -0.1958407449844288
      translation_m:
      - 0.0014054052935544845
      - -0.01767525427407508
      - 0.0008951073729133471
    lever_mm: 58.73377442744573
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03343583304553209
      - -0.1272836316558956
      - 0.18899339853749686
      translation_m:
      - 0.003914821904248603
      - -0.01748595062995704
      - 0.0031422869591321498
    lever_mm: 60.18491167462963
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008952970091171865
      - -0.06712804800872163
      - 0.0487454089637978
      translation_m:
      - 0.007951336300266548
      - -0.005226864918920704
      - -0.009372167614606625
    lever_mm: 44.18509410397376
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.014080662546268179
      - 0.08817052997849764
      - -0.16382183775661302
      translation_m:
      - -0.0039917371568692515
      - -0.0013628850016086482
      - -0.0020412631496214318
    lever_mm: 15.502407342966414
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.02384493487041014
      - -0.025616449777438367
      - 0.03528700010823353
      translation_m:
      - -0.01581101929101448
      - 0.02647718795083933
      - 0.004548788720512846
    lever_mm: 103.12687785984315
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.024465453075828265
      - 0.02069634252023676
      - -0.02633019146397392
      translation_m:
      - 0.009737956073603074
      - 0.007388529772029612
      - -0.011898801604338658
    lever_mm: 56.43483199397198
  command_limits:
  - -0.13674078238440185
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.59416070042675
  stroke_mm: 9.7
  rotation_range_deg: 18.923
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
    - 7.346234460571306e-05
    - -0.08679732269130222
    - 0.00021812728600599496
    translation_m:
    - 0.00014718391852617795
    - -2.0934916595908536e-06
    - 9.206848284633707e-06
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00041014223757009083
      - 0.030667120334343056
      - -0.0676210255646629
      translation_m:
      - -0.006169882750309554
      - 0.002194021907550993
      - -0.0013829048073444373
    lever_mm: 38.53680644090105
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.036244749210145887
      - 0.09238848080520852
      - -0.13272708674133546
      translation_m:
      - -0.006557395848897629
      - 0.0008090343761699304
      - -0.0036916455694226235
    lever_mm: 43.5790360980747
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.007072985637468799
      - -0.004004514521272356
      - 0.00029859742185027547
      translation_m:
      - 0.0055916413449292835
      - 0.006643553506765457
      - -0.001597516448508724
    lever_mm: 50.83824501031646
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0888850774722704
      - -0.11559972391798874
      - 0.10703692278664151
      translation_m:
      - 0.001887415058994475
      - 0.007642829722784442
      - -0.002662490109472766
    lever_mm: 47.85129105398034
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0384830632357312
      - -0.05741775671879778
      - -0.003741748512774307
      translation_m:
      - -0.003974006965178866
      - -0.002626050229567874
      - 0.006158348091872046
    lever_mm: 44.82854006767451
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.05905648872570757
      - -0.04247642483264791
      - -0.019328513458837456
      translation_m:
      - 0.003919098668644087
      - 0.0010625726374142589
      - -0.002084439274184248
    lever_mm: 26.281281115586847
  command_limits:
  - -0.9997111679061971
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.001444369059085
  stroke_mm: 0.295
  rotation_range_deg: 9.945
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
    - 0.05471929820086175
    - -0.0001300089451784504
    - -1.5634358049314533e-07
    translation_m:
    - 4.937094965403416e-07
    - -0.001491316255383122
    - 0.008527784271256068
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.042428737044731955
      - -0.18898511924665995
      - -0.17748757778437121
      translation_m:
      - -0.0012206006725337796
      - -0.001974302232265765
      - 0.0031920221804690725
    lever_mm: 11.54747113828571
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.04923129221600141
      - 0.19134952052171664
      - 0.16344192977764285
      translation_m:
      - 0.0007042248853829454
      - -0.001645816743936224
      - 0.0023271146679431794
    lever_mm: 8.590233004452879
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.02210452592354524
      - 0.03321924978385294
      - 0.03033879388300586
      translation_m:
      - -0.00044605242588412257
      - 0.0011877605713178961
      - 0.0011384498497900959
    lever_mm: 4.987488365245929
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0033877155668652578
      - 0.0029796770964835096
      - -0.1008664666994249
      translation_m:
      - 0.00017310622427345207
      - -0.0005681737044013885
      - -0.0005896639987143039
    lever_mm: 2.4487801218128302
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0008451529270735599
      - 0.030649863711392694
      - -0.01755296358333533
      translation_m:
      - 0.0030596037165734414
      - -0.0007263347829902487
      - -0.0015395379889444906
    lever_mm: 10.244118475202576
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.005112650634062135
      - -0.028925681059392444
      - 0.03708894518211953
      translation_m:
      - -0.002225713061573059
      - 0.002766898617883875
      - 6.426347174599096e-06
    lever_mm: 10.389596698153047
  command_limits:
  - -0.0007211607831030115
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.985587178299724
  stroke_mm: 8.663
  rotation_range_deg: 3.137
  servo:
    board: 0
    channel: 2
    min_pulse_us: 1494.0
    max_pulse_us: 1728.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: eyeball_left.a0
  module: face
  control_point: eyeball_left
  pose_per_unit:
    rotation_rad:
    - -0.4794026184594275
    - 0.03074363443427341
    - 0.00019872607421682315
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9994539432165438
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00273102956589
  stroke_mm: 0.0
  rotation_range_deg: 55.033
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
    - 0.03022662883564999
    - 0.47701820229828384
    - -4.7146775118596785e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999824397844688
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000087801848565
  stroke_mm: 0.0
  rotation_range_deg: 54.771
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
    - 0.4792766030195592
    - 0.03104967773745651
    - 0.0001835062067287432
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.999365750463586
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003172253682283
  stroke_mm: 0.0
  rotation_range_deg: 55.019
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
    - 0.030490043344821884
    - -0.47747599581711386
    - -5.866414872080857e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999853706086133
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000073147491985
  stroke_mm: 0.0
  rotation_range_deg: 54.826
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
    - -0.0017168223655287633
    - -0.02861371713366725
    - 0.07943490388156421
    translation_m:
    - 0.0008254293856109873
    - 0.007937910479912253
    - -9.165969824690382e-05
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0003831438925337132
      - 0.008947372498686197
      - 0.0014741822562302767
      translation_m:
      - 5.4077907842764035e-06
      - -3.0158283407539527e-05
      - 4.0616473159519234e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.008039903360429083
      - -0.022041465755157506
      - -0.020001184217376625
      translation_m:
      - 0.0006853408930653224
      - -0.00022655140071785096
      - 3.9130610905184214e-05
    lever_mm: 3.218424270464795
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.001250045409183266
      - -0.003033878514365951
      - -0.00013629575926585793
      translation_m:
      - -0.00017705613112842448
      - -9.485705489232642e-05
      - 3.493438674476565e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06540887758819493
      - -0.0022758035932655446
      - -0.006250116010473617
      translation_m:
      - -0.0007109105208237253
      - -0.0009925283563992126
      - 0.0005022197882100382
    lever_mm: 5.877532164417294
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.004159700924326093
      - -0.01466914852346478
      - 0.0037109571547117044
      translation_m:
      - -0.0001014710621403229
      - 0.00028704531173884143
      - 0.00020409781745445692
    lever_mm: 1.6319029041695252
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0017596739779936993
      - 0.0009457098230904166
      - -0.00037226282362900494
      translation_m:
      - 5.726255232618868e-06
      - 2.8454175026340137e-05
      - 5.7553893669728e-06
    lever_mm: 1.0
  command_limits:
  - -0.5408706848555604
  - 1.0
  transmission: rocker
  lever_mm: 35.53449010393343
  half_range_deg: 12.97967454152376
  stroke_mm: 12.298
  rotation_range_deg: 7.456
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1350.0
    max_pulse_us: 1584.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.006084923342339805
    - -0.027025117975769473
    - 0.07802835651997357
    translation_m:
    - 0.0008475027382480389
    - -0.008010633833885375
    - 5.754159523301515e-05
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0005435820004814256
      - 0.009009250183945454
      - 0.001984989070036423
      translation_m:
      - 8.970045134456548e-06
      - 1.7455412676689473e-05
      - -4.0325105511979414e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0015520028149526703
      - -0.0026961323272279487
      - 0.00045616971099019475
      translation_m:
      - -0.00018050916165383369
      - 9.029431912906416e-05
      - -4.525338253276525e-05
    lever_mm: 1.0
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0006539403616217677
      - -0.02131733424630092
      - -0.02498631974113909
      translation_m:
      - 0.0006819750592565798
      - 0.00022543052065346187
      - -5.321004958684701e-05
    lever_mm: 3.2105344970070346
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.06747651758871526
      - 0.0005468625391099975
      - 0.007328384323957321
      translation_m:
      - -0.0007492362398770143
      - 0.0010500124174308552
      - -0.0005185332583678391
    lever_mm: 6.197136991559752
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0006704117413279659
      - -0.0005394826586211069
      - 0.0009707555763725101
      translation_m:
      - -4.69703706713309e-06
      - 1.658661352516686e-05
      - 4.844387556830536e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0027089790239662142
      - 0.0010590723146769378
      - -0.0009198496509314515
      translation_m:
      - -6.453229073549017e-06
      - -1.2871948312551741e-05
      - 0.00011984949804000496
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.5427581814222401
  transmission: rocker
  lever_mm: 35.90850981164663
  half_range_deg: 12.963794482400589
  stroke_mm: 12.428
  rotation_range_deg: 7.319
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1350.0
    max_pulse_us: 1584.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.08579228689924026
    - -0.05049653033528034
    - 0.04721933847048888
    translation_m:
    - 0.0008326787275510149
    - 0.0031856573174667262
    - 0.004700131698172335
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0007684918992687316
      - 0.018364060079796213
      - 0.006243819836103496
      translation_m:
      - 0.00043869198308170356
      - -0.0004447976419179117
      - 0.0009871130907434004
    lever_mm: 6.3633399047878
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00243242603256501
      - -0.02653994781798116
      - -0.0005059992782171143
      translation_m:
      - -5.743193759490577e-05
      - 2.9853641934760655e-05
      - -0.00014646394605779699
    lever_mm: 1.0
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.00316685322491586
      - 0.044524231813387584
      - 0.00942748558125256
      translation_m:
      - 0.0006312055220916086
      - 0.0003222912577830809
      - -0.0003031014864594023
    lever_mm: 4.198760535869563
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.015591624281863219
      - -0.011893377263591833
      - 0.03871449920364343
      translation_m:
      - -0.0003242130175760104
      - 0.00025584932518998437
      - -0.0007019107690892435
    lever_mm: 4.436164484280561
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.05411957802592809
      - -0.010662951946469686
      - -0.014224310465291256
      translation_m:
      - 7.922109652871093e-05
      - -0.0003558464131337044
      - -0.0011312261550126457
    lever_mm: 6.474023299355648
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.012256072069954115
      - -0.0050513453209068936
      - 0.0025490576228736506
      translation_m:
      - 4.163494430738626e-06
      - -3.5105755883914106e-05
      - -5.93679785602209e-05
    lever_mm: 1.0
  command_limits:
  - -0.8906260177443147
  - 1.0
  transmission: rocker
  lever_mm: 31.259651743686828
  half_range_deg: 10.578506702167244
  stroke_mm: 10.85
  rotation_range_deg: 11.935
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1377.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.07620550740522725
    - 0.04262087010792494
    - -0.04423850910762719
    translation_m:
    - -0.0008253989457567585
    - 0.0032690072407253936
    - 0.0047987459023494175
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.003173388005937446
      - 0.026714672961961214
      - 0.0015925171318351805
      translation_m:
      - 7.091351525373469e-05
      - -4.099203755992834e-05
      - -0.00015111658723132655
    lever_mm: 1.0
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.005788378402206527
      - -0.018008491006302373
      - -0.002798949277916329
      translation_m:
      - -0.00043465104345557755
      - -0.00047699256413276316
      - 0.0009803483086230093
    lever_mm: 6.372487490702463
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.003664989576858067
      - -0.04571874198046684
      - -0.008899524327694782
      translation_m:
      - -0.000636782664406009
      - 0.0003542936774000776
      - -0.000290285274166748
    lever_mm: 4.25888638504011
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.015694813429936248
      - 0.006651155459759084
      - -0.040573181646984716
      translation_m:
      - 0.0002897143211781342
      - 0.00011396582942980814
      - -0.000540015460956968
    lever_mm: 3.3843597840513175
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.00964434204752751
      - 0.000891402991832033
      - -0.0005575126005033951
      translation_m:
      - -2.1035247848747464e-05
      - 5.2359859276824646e-05
      - 3.528597327769363e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05154460683255589
      - 0.013680908745307429
      - 0.01422830812634866
      translation_m:
      - -3.5938448205433536e-05
      - -0.0001938144805532955
      - -0.0008611058233497945
    lever_mm: 4.796298844959729
  command_limits:
  - -0.884429661877695
  - 1.0
  transmission: rocker
  lever_mm: 31.842769774645106
  half_range_deg: 10.613290803367782
  stroke_mm: 11.052
  rotation_range_deg: 10.568
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1390.0
    max_pulse_us: 1623.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.37755782503835456
    - -0.271838845822152
    - -0.4128824088444961
    translation_m:
    - 0.0015293758565990473
    - 0.011322337831636746
    - -0.008080105024533678
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07452046125517024
      - -0.1029618012682545
      - 0.00740640468329481
      translation_m:
      - -0.0016264237846087643
      - 0.0025588449958699397
      - -0.0008179658271402888
    lever_mm: 11.391828547441522
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0007879114018708444
      - 0.007396096633322652
      - 0.0017704890637315338
      translation_m:
      - 1.2016382953706867e-05
      - -5.851698766581828e-05
      - 6.249325458043863e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06386113727448421
      - -0.05037407041964357
      - -0.012997685311388826
      translation_m:
      - 0.00017020500120578828
      - -0.0009616973195921958
      - -0.001209410504948921
    lever_mm: 5.639032387425829
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0020624498388879227
      - -0.008195406169888486
      - -0.002491093716940833
      translation_m:
      - -0.0002422520260404247
      - -0.00011210536904073749
      - 0.00016720351411950512
    lever_mm: 1.1425886763341404
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.028914376022809128
      - 0.007893780106295826
      - -0.0009997042490541232
      translation_m:
      - 0.0005175903795569214
      - -0.0018233321707604104
      - -0.0025292437914489975
    lever_mm: 11.465233427763646
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0032571525276718053
      - -0.0015214726577038363
      - 0.00209118297443621
      translation_m:
      - 5.545766465877142e-06
      - 3.88319408645719e-05
      - 2.0911245643897096e-05
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.24984866806220765
  transmission: rocker
  lever_mm: 50.76237420875336
  half_range_deg: 16.001937283342016
  stroke_mm: 17.49
  rotation_range_deg: 44.544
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
    - -0.38429393552863783
    - 0.27611351535746836
    - 0.41395797734656575
    translation_m:
    - -0.0015110315942374261
    - 0.011330707422054827
    - -0.008045815794478455
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0015370084283249812
      - -0.007116607388137133
      - -0.0021853026598743688
      translation_m:
      - -1.3755124983516158e-05
      - -2.6924855210162847e-05
      - 5.8934317010206146e-05
    lever_mm: 1.0
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08799062210484833
      - 0.11445418198993199
      - -0.012832184915274821
      translation_m:
      - 0.001622775842305773
      - 0.0022232821570597246
      - -0.000930872036576419
    lever_mm: 10.529049696882181
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0003540482675986742
      - 0.0077519713453302825
      - 0.0013605092277379856
      translation_m:
      - 0.0002288385852163454
      - -9.27410836796272e-05
      - 0.00017197922831776983
    lever_mm: 1.0903729242809594
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.06245026826071936
      - 0.05339790213114499
      - 0.012198230713757136
      translation_m:
      - -0.00022875598927961545
      - -0.0008176131152627989
      - -0.0010158193564319842
    lever_mm: 4.797313730813605
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.001587043878565746
      - 0.0019173742964017477
      - -0.0021490942342251356
      translation_m:
      - 5.305488618451228e-06
      - -2.4124189226189356e-05
      - -4.377045778520025e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.019876311891158398
      - -0.014544861711593736
      - 0.005032419095415039
      translation_m:
      - -0.0004771658663173952
      - -0.0016157258375620123
      - -0.0022873631616225497
    lever_mm: 10.294082788532904
  command_limits:
  - -1.0
  - 0.24846768346228038
  transmission: rocker
  lever_mm: 50.653458083463654
  half_range_deg: 16.01963772465101
  stroke_mm: 17.452
  rotation_range_deg: 44.973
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
    - -0.005837673056406401
    - 0.0037807404328147527
    - -0.0009929723782158878
    translation_m:
    - 5.689877185269785e-05
    - -0.0002511028064272429
    - -0.0002914946417633818
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0065506832938525324
      - 0.0075541812767057626
      - -0.005131596687075134
      translation_m:
      - -1.1691574933319194e-06
      - -0.0003465190031250795
      - 7.970755920912699e-05
    lever_mm: 1.3460329707317944
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0012828875390260613
      - 0.00040826141763712886
      - 0.0010628211771171558
      translation_m:
      - -3.720557992327226e-06
      - 7.149756681846773e-05
      - -5.182753709358125e-06
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.00959411019978179
      - -0.00020235454399990076
      - 0.0010316564137529294
      translation_m:
      - -3.744123685700027e-05
      - 3.4958272006603425e-05
      - 5.534399843968981e-06
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0017786174421507894
      - 0.00588685040705215
      - 0.012145255982030274
      translation_m:
      - -1.2657628591457971e-05
      - -0.00025434707079703396
      - 0.00011005468411432813
    lever_mm: 1.050210188604485
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004974150329773614
      - 0.000959990589615429
      - 0.013015370796066553
      translation_m:
      - 0.0008393544127667092
      - -0.004830233561043351
      - 0.0011101657942270558
    lever_mm: 19.02905090138662
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0009389123507421601
      - -0.0027866230873505498
      - 0.0006368177543943043
      translation_m:
      - -1.3821946198175824e-05
      - -6.994945992426865e-05
      - 1.903358036789668e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.30572725150920005
  transmission: rocker
  lever_mm: 1.4722833860901596
  half_range_deg: 15.317134552321995
  stroke_mm: 0.508
  rotation_range_deg: 0.526
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1442.0
    max_pulse_us: 1676.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.010069631846667558
    - 0.013483834271334153
    - -0.004662518419688797
    translation_m:
    - 0.00020992133424376736
    - 0.0009153853495267815
    - 0.0011108362867157857
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0007447392009340194
      - 0.0002044380217641761
      - 0.00027646947401383247
      translation_m:
      - -2.561405607051536e-06
      - 8.640908498023005e-06
      - -6.958705087149929e-06
    lever_mm: 1.0
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.016406605749654763
      - 0.017811748867997444
      - -0.01779354294496213
      translation_m:
      - -3.1721052201250345e-05
      - -0.0003002871772489766
      - -0.0001730348242980156
    lever_mm: 1.340292621789601
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.031248298562132956
      - 3.2097988335264786e-05
      - -0.003132931879664405
      translation_m:
      - -8.689521727417681e-05
      - 0.00015514496095762854
      - 0.0003115067489454088
    lever_mm: 1.3813678126478313
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.026033961008659193
      - 0.005697801222571492
      - 0.01291847596129634
      translation_m:
      - 2.2500773288528417e-05
      - 0.00035550899111456833
      - 2.9994458012812448e-05
    lever_mm: 1.3767184802106627
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0024310091860710106
      - -0.007468397966819233
      - 0.005924301621873631
      translation_m:
      - 0.00039324684589109543
      - -0.0008428809451325991
      - -0.0005048132148898569
    lever_mm: 4.075560089184636
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.005515812105165881
      - 0.0014137176529592501
      - 0.006641661260397844
      translation_m:
      - 0.0007095827837089645
      - 0.005090444992736056
      - -0.001888660373173695
    lever_mm: 21.08779223784537
  command_limits:
  - -0.32890518138809843
  - 1.0
  transmission: rocker
  lever_mm: 5.602030461609198
  half_range_deg: 15.04998270765198
  stroke_mm: 1.933
  rotation_range_deg: 1.33
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1439.0
    max_pulse_us: 1673.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.005270924867701962
    - 0.003158576700370962
    - 0.006524559230974085
    translation_m:
    - -0.0007201422229465713
    - -0.0044650940867527866
    - 0.0018003132380361225
  couplings:
  - control_point: nose_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0021961844163926516
      - 0.0002161768001578098
      - 0.001368068206196244
      translation_m:
      - -0.0001600275492442967
      - 0.00043558242379037617
      - -4.6018783825016746e-05
    lever_mm: 1.4230297257183808
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.000640589788643596
      - 0.002676152035017675
      - 0.004437986821177982
      translation_m:
      - -1.22306626998458e-05
      - 1.3590052595339381e-05
      - 3.629692722322371e-05
    lever_mm: 1.0
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008685211859089412
      - -0.0008220774291316884
      - 0.001963579016635685
      translation_m:
      - -1.350288031768897e-05
      - 0.00027413055354958945
      - -1.2613088926767074e-05
    lever_mm: 1.0
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.001756441579107624
      - 0.0012397593834876754
      - -0.005134788519603292
      translation_m:
      - 3.658801819918563e-05
      - -0.00016906051141571873
      - 2.515871091259976e-05
    lever_mm: 1.0
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0026346287753729707
      - -0.0017259351093792247
      - -0.0002397699211730673
      translation_m:
      - 7.532070477641341e-06
      - -2.5823114019992497e-05
      - -2.9575664602243214e-05
    lever_mm: 1.0
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0015830151362592549
      - -0.0004598930674701913
      - 0.0029325109881031316
      translation_m:
      - -3.841416198223368e-05
      - -2.204819717521785e-05
      - -3.076678231669983e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.045525480830714914
  transmission: rocker
  lever_mm: 14.85492681847272
  half_range_deg: 19.129136847156648
  stroke_mm: 5.09
  rotation_range_deg: 0.537
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1485.0
    max_pulse_us: 1718.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.000472093895995221
    - -0.003776631666258093
    - -0.002975047134533848
    translation_m:
    - 0.00070343040885189
    - -0.0044282415908318
    - 0.0017865707374213708
  couplings:
  - control_point: nose_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0015505222958890933
      - 0.0025644010187323126
      - -0.00015963190279719033
      translation_m:
      - 0.0001635644092302082
      - 0.00044340820512990916
      - -2.253354008172951e-05
    lever_mm: 1.4919968645795685
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0014595874391015707
      - -0.0014321319388030079
      - -0.0036560496131669952
      translation_m:
      - 2.3799752478503343e-05
      - 6.395576469744314e-06
      - -2.368257051537082e-05
    lever_mm: 1.0
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.00361751928828241
      - -0.003146192535358199
      - 0.004327564637873657
      translation_m:
      - -3.158187030739896e-05
      - -0.00019955990729033098
      - -6.694883975288643e-06
    lever_mm: 1.0
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.008229917318609897
      - -0.003707348317163476
      - -0.002525571495549245
      translation_m:
      - 4.520695643423062e-05
      - 0.00027361989866258273
      - -9.447199404100775e-05
    lever_mm: 1.0
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004436420674762934
      - 6.02068925949786e-05
      - -0.0023978131504349604
      translation_m:
      - 3.1450371818454564e-05
      - 1.0479123246287288e-05
      - -2.1778197912079927e-05
    lever_mm: 1.0
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.005295472175218676
      - 0.004257302141437419
      - 0.0021398270648678836
      translation_m:
      - 1.8066355265897104e-05
      - -6.176058731384173e-06
      - 0.00019921253954222398
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.08171208406205344
  transmission: rocker
  lever_mm: 15.219785507907227
  half_range_deg: 18.489208260386487
  stroke_mm: 5.221
  rotation_range_deg: 0.299
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1289.0
    max_pulse_us: 1522.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - 0.003334175992821032
    - 0.051684055647213734
    - -0.056609459817782364
    translation_m:
    - -0.004398832845714878
    - 0.01373580000979311
    - 0.002597920342241184
  couplings:
  - control_point: nose_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01049220075889876
      - 0.004748485670121061
      - 0.011563074450173625
      translation_m:
      - 0.0004121897605580408
      - 0.0012002904021897302
      - -0.00053039182384202
    lever_mm: 4.218276771669521
  - control_point: nose_right_0
    pose_per_unit:
      rotation_rad:
      - -0.014068558653758542
      - -0.001449465426192225
      - 0.005503995320756377
      translation_m:
      - 0.0005277076969883573
      - -0.0022795473025420416
      - 0.001227609822224866
    lever_mm: 8.10343880824714
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.020429451035095584
      - -0.014939281144523815
      - -0.04990236923084401
      translation_m:
      - -0.0010566282729607026
      - -0.020152464083788218
      - 0.010883964174505427
    lever_mm: 70.31582105453856
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.004420945868462357
      - 0.010847563450960107
      - 0.006730625541966712
      translation_m:
      - 9.390514515279934e-05
      - 2.0805404461317467e-05
      - 0.001195109292170287
    lever_mm: 3.677003586734078
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.015631631967967338
      - -0.024561952061956906
      - 0.008017805278314635
      translation_m:
      - 0.0037208031211258086
      - 0.0008648041521183487
      - -0.0036039727374540783
    lever_mm: 16.106032460116868
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.003866358307138052
      - -0.07823374441963261
      - 0.01089227684091289
      translation_m:
      - -0.008129132917674036
      - -0.003172026965904115
      - -0.015523634706983232
    lever_mm: 54.61370622149252
  command_limits:
  - -0.050937622764411356
  - 1.0
  transmission: rocker
  lever_mm: 44.94407448823977
  half_range_deg: 19.03062519295058
  stroke_mm: 15.402
  rotation_range_deg: 4.62
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1283.0
    max_pulse_us: 1516.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - -0.017631203997454156
    - 0.020808375973138914
    - -0.05725092429875308
    translation_m:
    - -0.0038524198076386475
    - -0.02224310286434318
    - 0.0036823622337640717
  couplings:
  - control_point: nose_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0035302397210669224
      - -0.005361558866325825
      - 0.013218115313965653
      translation_m:
      - 0.0003583338976972567
      - 0.001263541209829837
      - -0.0004804764559324351
    lever_mm: 4.296707470601026
  - control_point: nose_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03465285127787636
      - 0.009484389778385057
      - 0.0076325560076762
      translation_m:
      - 0.0005866028936079826
      - -0.002203301872364405
      - 0.001282113460315017
    lever_mm: 8.03673996242386
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01104081889909438
      - 0.009701961837803724
      - -0.04619544922048151
      translation_m:
      - -0.0015991496340855712
      - 0.011647442934513927
      - -0.004588165943880599
    lever_mm: 38.77420266584832
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.012184000153826806
      - 0.013022224502526963
      - -0.0036015510147087166
      translation_m:
      - 0.00015797996404997517
      - 0.0001421883613162513
      - -0.001156434707969313
    lever_mm: 3.612509754625201
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.002245299011201755
      - -0.03273071864539311
      - 0.0030627107873868594
      translation_m:
      - 0.003188739500050778
      - 0.0010439462120900305
      - -0.0018768813146529616
    lever_mm: 11.811890740735352
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.023587198559532934
      - -0.10062861034701624
      - 0.02525287586408489
      translation_m:
      - -0.008031905843361588
      - -0.0030735002006079073
      - -0.014392971850338804
    lever_mm: 51.51293736955177
  command_limits:
  - -1.0
  - 0.052923038592525326
  transmission: rocker
  lever_mm: 70.27319721315924
  half_range_deg: 18.99474060965996
  stroke_mm: 24.083
  rotation_range_deg: 3.826
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1283.0
    max_pulse_us: 1517.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.08758661615678767
    - 0.09512717376216986
    - 0.265325103555684
    translation_m:
    - -0.006430814770675319
    - -0.013239084647814689
    - 0.0014216533369718716
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00199465849485965
      - 0.0012980661540643596
      - -0.002864863704328532
      translation_m:
      - 6.260294345590579e-05
      - 0.0001177589413326754
      - -0.00010913598715100755
    lever_mm: 1.0
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03998813273271331
      - -0.10789018325308253
      - -0.07459515361576659
      translation_m:
      - -0.005018218217248862
      - -0.008790936916882071
      - 0.007181213282408959
    lever_mm: 59.81404885679732
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.050038014887572195
      - -0.06575800715307703
      - -0.08840517087112125
      translation_m:
      - -0.0058316418997746535
      - -0.003872330162184117
      - 0.0014205379970846695
    lever_mm: 34.424731999673995
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002560450117157227
      - 0.04088425797350912
      - -0.025266129149278393
      translation_m:
      - -0.0037909469265412065
      - -0.006149769992883482
      - 0.0024592120048292725
    lever_mm: 36.779191414950716
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0014411637962155424
      - -0.020632729392115783
      - 0.06155867904212279
      translation_m:
      - 0.0022247247931351014
      - -0.004097149923602615
      - -0.005616625737309219
    lever_mm: 35.179432522222605
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010247870055060997
      - -0.033320569286615
      - 0.012013738397951031
      translation_m:
      - -0.00040500646322701606
      - -0.0007148363878565271
      - 0.003067664678114212
    lever_mm: 15.305483363047097
  command_limits:
  - -0.6700793313235823
  - 1.0
  transmission: rocker
  lever_mm: 71.26413562409363
  half_range_deg: 11.975479023591932
  stroke_mm: 24.695
  rotation_range_deg: 28.243
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1361.0
    max_pulse_us: 1595.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.04123556052194889
    - -0.02528395003787681
    - -0.3145759759640057
    translation_m:
    - 0.00421786483358356
    - -0.009054550437641518
    - -0.002233943163611112
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.004216528634124226
      - 0.002207811831207438
      - 0.001211297620728387
      translation_m:
      - -3.6404350233920274e-05
      - -3.7558678412083612e-06
      - -2.9594546448713964e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.037406332650231335
      - 0.020947989709848614
      - 0.1557144056534279
      translation_m:
      - 0.0036444983922521612
      - -0.005353447928492536
      - 0.001587618232909987
    lever_mm: 32.57130284400404
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.051491075290186275
      - 0.06455803511397092
      - -0.026409330317072408
      translation_m:
      - 0.0049995243433061595
      - 0.006683461511673948
      - -0.001886762248396312
    lever_mm: 41.798933071604516
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.004176313038878841
      - -0.021906401783970186
      - 0.18562056134260327
      translation_m:
      - 0.0013036684195635213
      - 0.008964770122467084
      - -0.0025599725224305972
    lever_mm: 45.983846476169134
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.009067354048194023
      - 0.044013625655003295
      - 0.008644691141593715
      translation_m:
      - -0.004809049977015257
      - -0.002096255015771367
      - 0.006269307152947848
    lever_mm: 39.93099383026874
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0020471511774407085
      - 0.007350940430585222
      - -0.06903805845408262
      translation_m:
      - 0.004061523970527548
      - -0.003469790597640687
      - -0.0006627098750080418
    lever_mm: 26.293471528545485
  command_limits:
  - -0.6930321588067156
  - 1.0
  transmission: rocker
  lever_mm: 49.99756431951399
  half_range_deg: 11.813124692265985
  stroke_mm: 17.329
  rotation_range_deg: 30.874
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1404.0
    max_pulse_us: 1637.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.16654141552330298
    - -0.20616143012991556
    - 0.019343564649065535
    translation_m:
    - -0.0005765751069942431
    - -0.005788631150927666
    - 0.007647349054709659
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.007936542883808427
      - -0.007573658010534932
      - 0.0008463115821563819
      translation_m:
      - -0.0002869214710716579
      - -0.0012958236961532912
      - 0.0005003519804846151
    lever_mm: 6.550095076254536
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.007048493823432082
      - 0.1275808565474643
      - -0.023643518907853513
      translation_m:
      - 0.001168110347644305
      - -0.0003055276254109651
      - 0.008694612312696796
    lever_mm: 40.53678722510459
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00211784853545763
      - -0.0029751499902545293
      - 0.06829302457801553
      translation_m:
      - 0.004909122758483893
      - -0.0011767524168232646
      - 0.002507609461949984
    lever_mm: 26.030109799439003
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.007423233343087532
      - -0.07883220250437531
      - -0.005488670497444383
      translation_m:
      - 0.008631449991440115
      - -0.004906781216351194
      - 0.007327573008637913
    lever_mm: 56.98507109926273
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.051627163256286614
      - 0.007634269660028332
      - 0.05259175099128948
      translation_m:
      - 0.001838567898237831
      - 0.0016725431289523623
      - -0.005362446982890861
    lever_mm: 27.29435906505258
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0354355282321598
      - -0.004840831461187105
      - -0.009831716781950028
      translation_m:
      - -0.006879289096629777
      - -6.978774297058152e-05
      - -0.002569471021640537
    lever_mm: 33.91355753677803
  command_limits:
  - -0.5992071409577998
  - 1.0
  transmission: rocker
  lever_mm: 44.3716435304554
  half_range_deg: 12.50619728224923
  stroke_mm: 15.366
  rotation_range_deg: 24.348
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1356.0
    max_pulse_us: 1589.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.10266392797264003
    - -0.08316590130314505
    - -0.01445985067940902
    translation_m:
    - 0.0010051920100833194
    - -0.0051146028351326915
    - -0.005725429176477293
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0036932352817784634
      - -0.005375426930271298
      - 0.005003835315907206
      translation_m:
      - 0.00013264742345295822
      - -0.0009771582436158164
      - -9.113794169440123e-05
    lever_mm: 4.483172531212654
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01869661422096111
      - 0.03570546138984486
      - 0.006592786907473486
      translation_m:
      - 0.003517733549253139
      - -0.0021451576193165242
      - 0.0005141569688932049
    lever_mm: 18.796786292620734
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0053628257691135765
      - 0.06723621757339544
      - 0.014551263143004957
      translation_m:
      - 0.0014698260511039668
      - -0.0032142303136524926
      - -0.005221600106209691
    lever_mm: 28.54395430975172
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.012101899001060738
      - -0.11083752202059617
      - 0.020948131606267177
      translation_m:
      - 0.0058338253752165566
      - -0.0055757908275527275
      - -0.0054763065847059835
    lever_mm: 44.149752923205924
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.04073898687371492
      - 0.010464038223225424
      - -0.02662428116559427
      translation_m:
      - -0.0028817471734050135
      - 0.00271437371625556
      - 4.2255125924565745e-05
    lever_mm: 17.922540179989642
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.029673409809882013
      - -0.013152602326467526
      - 0.05635257473000457
      translation_m:
      - -0.0026887116204290383
      - 0.0010480225005999812
      - 5.171873673365745e-06
    lever_mm: 13.063728626028759
  command_limits:
  - -1.0
  - 0.5671805339983135
  transmission: rocker
  lever_mm: 35.05125532473423
  half_range_deg: 12.761771580313363
  stroke_mm: 12.134
  rotation_range_deg: 11.935
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1353.0
    max_pulse_us: 1586.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.18447006177389907
    - -0.030649268006166564
    - 0.10130521766117134
    translation_m:
    - 0.018187978277662824
    - -0.0014626393526543872
    - 0.005790442255256445
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.008483957798794552
      - -0.00515780936674038
      - -0.00816499859339766
      translation_m:
      - -0.00044375815415743583
      - 0.0005612694834639928
      - -0.0003174336331507514
    lever_mm: 3.894171199011835
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.023683617860607548
      - 0.0340336501222627
      - -0.06029940773872077
      translation_m:
      - 0.0016731128720018163
      - -7.452325928775365e-05
      - 0.0029683513312067597
    lever_mm: 16.955699348861938
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.035991592972257826
      - -0.1705960367468805
      - 0.021417951321992812
      translation_m:
      - 0.0033876269229391317
      - -0.00147876998301915
      - 0.00460095745138865
    lever_mm: 29.361253502081144
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.014838996021344425
      - -0.0267419514225533
      - 0.034061833438598456
      translation_m:
      - -0.006351362558448073
      - -0.0022393688121303476
      - 0.0032813384610190966
    lever_mm: 37.26950386056023
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.002891682329035315
      - 0.09969126016173586
      - 0.008467137008741576
      translation_m:
      - 0.003951556431916725
      - -0.003366784467983282
      - 0.00020689325381796606
    lever_mm: 25.847126112582792
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.002618725564370634
      - 0.04389210570899301
      - -0.024859980868461154
      translation_m:
      - -0.001686896991722364
      - -0.00013172526562003106
      - -0.00021013179945220275
    lever_mm: 8.482425838111391
  command_limits:
  - -0.7247512744184058
  - 1.0
  transmission: rocker
  lever_mm: 95.23746465819747
  half_range_deg: 11.595874893175015
  stroke_mm: 33.018
  rotation_range_deg: 21.017
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1366.0
    max_pulse_us: 1599.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a1
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.02527589578961633
    - 0.003980729337998944
    - -0.04226621685305164
    translation_m:
    - 0.008229589011935526
    - 0.019637365311458994
    - -0.003161538044612237
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004749951785678604
      - 0.011087963702530219
      - 0.003746493638611653
      translation_m:
      - -0.0001356437001192957
      - 0.0017046682491948682
      - -0.00011629843026911831
    lever_mm: 7.667702128526616
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.01673521266791773
      - -0.007193957506503892
      - 0.18570301012816492
      translation_m:
      - 0.0011010595957320361
      - 0.0007126969270798101
      - -0.0008691517474682831
    lever_mm: 7.038842298628943
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.07338172530385041
      - -0.03361705867969398
      - -0.0711921340054631
      translation_m:
      - 0.00018676093691587163
      - -0.0003192755815735524
      - 0.00014385278457026355
    lever_mm: 1.7754443295248565
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.022091342947645295
      - 0.03398156625996696
      - -0.04404334674111394
      translation_m:
      - -0.0028636978833612462
      - -0.006292324901172536
      - 9.40331679313452e-05
    lever_mm: 30.93001697685522
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.048751663600199384
      - 0.030585011464195438
      - 0.0616565567471095
      translation_m:
      - 0.0007384413044570455
      - 0.00171630867624845
      - -0.0011466802308989614
    lever_mm: 9.807075536610062
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.013382403960859521
      - -0.01691209760485516
      - -0.0009494250953190099
      translation_m:
      - -0.0006901678843759187
      - -0.0004988407555839265
      - 0.0005436805172145884
    lever_mm: 4.519756887392065
  command_limits:
  - -0.5483714184077622
  - 1.0
  transmission: rocker
  lever_mm: 96.29554790480373
  half_range_deg: 12.916797457141525
  stroke_mm: 33.329
  rotation_range_deg: 4.383
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1416.0
    max_pulse_us: 1649.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.1739461553287082
    - 0.020474696229520313
    - -0.09447703928958144
    translation_m:
    - -0.015232794819520352
    - -0.0050383528933987546
    - 0.006946321413929283
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0074581003726345305
      - 0.006287399709695214
      - 0.006694554513538954
      translation_m:
      - 0.00016109536846414818
      - -0.0013650452533382114
      - 1.8057189306097253e-05
    lever_mm: 7.044971416746318
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.030195959021751706
      - 0.13620365818744098
      - 0.0152450550072375
      translation_m:
      - -0.0024666635720312436
      - 0.00014412252738490945
      - 0.002098062813758523
    lever_mm: 16.612387113920835
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.019918635820263587
      - 0.013652855274266794
      - 0.02620271919041426
      translation_m:
      - -0.0015548981442122236
      - 0.0012584144639728612
      - 0.0013287902348091455
    lever_mm: 12.307396625580324
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0310249447009497
      - -0.08644507185334671
      - -0.0425363697699285
      translation_m:
      - -0.0019930536163606035
      - 0.002100252230086857
      - -0.0025068342483659557
    lever_mm: 19.627722640405956
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.011085992825617138
      - -0.04990249397858874
      - -0.011559888804517419
      translation_m:
      - 0.004841613421592561
      - 0.004569448374894829
      - 0.0021546104077601897
    lever_mm: 35.86139378458377
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.012945010596455787
      - -0.048274369222609165
      - 0.03191129760545237
      translation_m:
      - -0.0015367566080404195
      - 0.0008111197397804143
      - 0.002107782299738003
    lever_mm: 13.999970105609794
  command_limits:
  - -0.7774750609218862
  - 1.0
  transmission: rocker
  lever_mm: 89.6026425549254
  half_range_deg: 11.251915956349348
  stroke_mm: 31.077
  rotation_range_deg: 20.267
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1369.0
    max_pulse_us: 1603.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_right_2.a1
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.03607029600066406
    - 0.02413307722496913
    - 0.04945085333156327
    translation_m:
    - -0.007582474535352622
    - 0.020984049988657136
    - -0.004238650131880568
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.005937400389347951
      - -0.012232699495577053
      - -0.007205982113021788
      translation_m:
      - 3.376304754577948e-05
      - 0.0013519523274984106
      - 4.1762666880542986e-07
    lever_mm: 5.902130456029012
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.06378084754262318
      - 0.04908189663624581
      - 0.05136666199459183
      translation_m:
      - 0.0002055514246558007
      - 0.00010997809717213638
      - 0.0002569643952107787
    lever_mm: 1.5142035638950593
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.013404130610438901
      - -0.01306540729183174
      - -0.167135171078548
      translation_m:
      - -0.0009167807756559721
      - 0.0012983360827861165
      - -0.0010904616141967991
    lever_mm: 8.412154004733361
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.04950154369112324
      - -0.03443082287000229
      - -0.08448160540501619
      translation_m:
      - -0.00044076409878206864
      - 0.0027439510389987713
      - -0.0008019128840650282
    lever_mm: 12.623699271403956
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.03365061088275398
      - -0.04870485307754409
      - 0.054251675734831785
      translation_m:
      - 0.002844462822417924
      - -0.006332021490763795
      - 0.00031689568963026244
    lever_mm: 30.32648866438984
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.006718092613232406
      - 0.003909802650944779
      - -0.0014543441493160662
      translation_m:
      - 0.0006463659336282965
      - -0.0009234380871888376
      - 0.00048222059174335484
    lever_mm: 5.350577827434881
  command_limits:
  - -0.5098847866088985
  - 1.0
  transmission: rocker
  lever_mm: 99.11711620452364
  half_range_deg: 13.24604378915472
  stroke_mm: 34.291
  rotation_range_deg: 5.692
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1419.0
    max_pulse_us: 1653.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.0014922394315500746
    - -0.12165653794323165
    - -0.1836068428244211
    translation_m:
    - 0.008208696381918843
    - -0.0041306744445630894
    - -0.012197593836870685
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0033081155348195818
      - -0.0003292551097856491
      - 0.0042352595911428524
      translation_m:
      - -0.0001384973522715676
      - -0.0009096883229097361
      - 3.6875232941906414e-05
    lever_mm: 3.731906649225732
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.006695059964011107
      - 0.13138093163589998
      - 0.2024188090782891
      translation_m:
      - -0.01120337196763794
      - -0.00379705608379749
      - -0.014652004738007558
    lever_mm: 76.31186313225935
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.013263624960848305
      - 0.06397369198709207
      - 0.06416094641119856
      translation_m:
      - -0.00596779837828674
      - 0.004001364716396742
      - 0.00785579232051729
    lever_mm: 43.142327151921975
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01328934366469093
      - -0.0870239318498731
      - -0.019054261350935076
      translation_m:
      - 0.004030113409890094
      - 0.001483727036318965
      - 0.002096542935610991
    lever_mm: 19.366451269841807
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.016586750983977935
      - -0.012913652827844633
      - 0.03128560801312504
      translation_m:
      - 0.015116868472347871
      - -0.01592665461994618
      - -0.005462897880160365
    lever_mm: 91.6975793599974
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.01675514625052472
      - 0.025572406082845906
      - -0.025054303734983453
      translation_m:
      - -0.010454221512101866
      - -0.0033231503891633135
      - 0.006847937255189441
    lever_mm: 52.40452325976076
  command_limits:
  - -0.39994746451633806
  - 1.0
  transmission: rocker
  lever_mm: 61.88747634552503
  half_range_deg: 14.286250382195389
  stroke_mm: 21.38
  rotation_range_deg: 17.667
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1336.0
    max_pulse_us: 1569.0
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
