# facekit robot spec, format 1. Arrays live in robot.npz.
facekit_robot_spec: 1
name: newdefault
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
  - 2.357945346214732e-17
  - -0.03514648141433574
  - -0.016644867573120628
  frame:
    x_axis:
    - 1.0
    - -9.493916704325238e-18
    - 3.0862736470450787e-16
    y_axis:
    - 9.493916704325238e-18
    - 1.0
    - 2.9300824931800047e-33
    z_axis:
    - -3.0862736470450787e-16
    - 0.0
    - 1.0
  translation_bounds_mm:
    x:
    - -0.14
    - 0.14
    y:
    - -3.52
    - 2.19
    z:
    - -15.88
    - 19.43
  rotation_bounds_deg:
    x:
    - -2.31
    - 19.67
    y:
    - -4.94
    - 5.03
    z:
    - -0.01
    - 0.01
- name: eyeball_left
  group: eyeball
  kind: joint
  vertex: -1
  pivot_m:
  - 0.026329456790024734
  - 0.02495056790133338
  - 0.06926781018539575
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
    - -27.79
    - 27.78
    y:
    - -27.65
    - 27.65
    z:
    - -0.03
    - 0.03
- name: eyeball_right
  group: eyeball
  kind: joint
  vertex: -1
  pivot_m:
  - -0.026329456790024644
  - 0.024950567901333404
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
    - -27.79
    - 27.78
    y:
    - -27.66
    - 27.65
    z:
    - -0.03
    - 0.03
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
    - -0.78
    - 2.47
    y:
    - -4.14
    - 9.26
    z:
    - -1.04
    - 0.55
  rotation_bounds_deg:
    x:
    - -1.4
    - 1.98
    y:
    - -2.27
    - 1.91
    z:
    - -2.55
    - 2.41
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
    - -2.46
    - 0.77
    y:
    - -4.13
    - 9.28
    z:
    - -1.05
    - 0.55
  rotation_bounds_deg:
    x:
    - -1.34
    - 1.97
    y:
    - -1.84
    - 2.24
    z:
    - -2.42
    - 2.57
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
    - -1.79
    - 2.61
    y:
    - -3.35
    - 5.31
    z:
    - -5.1
    - 8.21
  rotation_bounds_deg:
    x:
    - -15.11
    - 10.17
    y:
    - -14.11
    - 9.39
    z:
    - -4.62
    - 7.01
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
    - -2.61
    - 1.79
    y:
    - -3.35
    - 5.31
    z:
    - -5.1
    - 8.22
  rotation_bounds_deg:
    x:
    - -15.16
    - 10.21
    y:
    - -9.42
    - 14.15
    z:
    - -7.06
    - 4.66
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
    - -1.7
    - 0.48
    y:
    - -14.08
    - 4.01
    z:
    - -3.0
    - 10.94
  rotation_bounds_deg:
    x:
    - -6.63
    - 26.46
    y:
    - -4.22
    - 15.25
    z:
    - -6.47
    - 23.21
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
    - -0.48
    - 1.68
    y:
    - -14.05
    - 4.01
    z:
    - -2.99
    - 10.92
  rotation_bounds_deg:
    x:
    - -6.59
    - 26.37
    y:
    - -15.16
    - 4.19
    z:
    - -23.1
    - 6.44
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
    - -1.38
    - 0.84
    y:
    - -4.71
    - 7.95
    z:
    - -4.42
    - 7.24
  rotation_bounds_deg:
    x:
    - -14.68
    - 10.05
    y:
    - -6.09
    - 3.86
    z:
    - -7.85
    - 4.78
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
    - -0.83
    - 1.38
    y:
    - -4.67
    - 7.92
    z:
    - -4.37
    - 7.19
  rotation_bounds_deg:
    x:
    - -14.71
    - 10.05
    y:
    - -3.85
    - 6.09
    z:
    - -4.74
    - 7.9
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
    - 0.564174947825385
    - -6.938893903907228e-18
    - -0.82565527203926
    y_axis:
    - 0.08925186850886618
    - 0.9941402184687843
    - 0.06098630986142771
    z_axis:
    - 0.8208171125250133
    - -0.10809822395783386
    - 0.5608690058857432
  translation_bounds_mm:
    x:
    - -0.16
    - 0.7
    y:
    - -0.96
    - 4.28
    z:
    - -1.71
    - 0.38
  rotation_bounds_deg:
    x:
    - -0.61
    - 0.34
    y:
    - -0.17
    - 0.21
    z:
    - -0.12
    - 0.18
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
    - 0.564174947825385
    - 0.0
    - 0.8256552720392599
    y_axis:
    - -0.0892518685088662
    - 0.9941402184687842
    - 0.06098630986142772
    z_axis:
    - -0.8208171125250133
    - -0.1080982239578339
    - 0.5608690058857432
  translation_bounds_mm:
    x:
    - -0.88
    - 0.35
    y:
    - -2.11
    - 5.39
    z:
    - -2.13
    - 0.82
  rotation_bounds_deg:
    x:
    - -0.46
    - 0.21
    y:
    - -0.31
    - 0.22
    z:
    - -0.1
    - 0.05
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
    - -4.29
    - 0.56
    y:
    - -2.13
    - 9.5
    z:
    - -2.85
    - 8.74
  rotation_bounds_deg:
    x:
    - -1.2
    - 1.2
    y:
    - -0.75
    - 3.95
    z:
    - -2.89
    - 1.09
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
    - 0.5581926049647243
    - -2.7755575615628914e-17
    - 0.8297114051058327
    y_axis:
    - -0.37822243113970794
    - 0.8900575486285633
    - 0.2544510811768767
    z_axis:
    - -0.7384908992976583
    - -0.4558481766216824
    - 0.4968235416374946
  translation_bounds_mm:
    x:
    - -0.53
    - 4.26
    y:
    - -1.71
    - 9.16
    z:
    - -2.77
    - 8.59
  rotation_bounds_deg:
    x:
    - -1.2
    - 1.22
    y:
    - -3.9
    - 0.76
    z:
    - -1.05
    - 2.88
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
    - -59.74
    - 56.85
    y:
    - -51.72
    - 36.4
    z:
    - -49.18
    - 55.18
  rotation_bounds_deg:
    x:
    - -19.24
    - 23.92
    y:
    - -74.6
    - 79.57
    z:
    - -61.5
    - 62.91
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
    - -38.27
    - 38.84
    y:
    - -67.71
    - 43.03
    z:
    - -65.9
    - 67.71
  rotation_bounds_deg:
    x:
    - -20.27
    - 24.37
    y:
    - -66.22
    - 67.79
    z:
    - -66.58
    - 67.19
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
    - -61.5
    - 63.8
    y:
    - -26.55
    - 29.41
    z:
    - -47.46
    - 46.3
  rotation_bounds_deg:
    x:
    - -14.44
    - 15.62
    y:
    - -3.47
    - 4.89
    z:
    - -9.08
    - 10.68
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
    - -25.08
    - 26.57
    y:
    - -20.75
    - 22.02
    z:
    - -42.7
    - 41.02
  rotation_bounds_deg:
    x:
    - -14.86
    - 15.81
    y:
    - -5.46
    - 5.03
    z:
    - -10.68
    - 8.8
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
    - -54.65
    - 50.91
    y:
    - -36.32
    - 43.73
    z:
    - -27.69
    - 24.48
  rotation_bounds_deg:
    x:
    - -23.26
    - 19.67
    y:
    - -16.24
    - 18.17
    z:
    - -15.8
    - 21.76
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
    - -28.56
    - 25.55
    y:
    - -26.95
    - 27.08
    z:
    - -23.17
    - 21.28
  rotation_bounds_deg:
    x:
    - -18.52
    - 17.28
    y:
    - -12.86
    - 12.62
    z:
    - -16.09
    - 13.96
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 6.14250763726418e-05
    - -0.08606984607940943
    - 0.00013765666573445175
    translation_m:
    - 0.00013870186539576563
    - -2.5967793516252683e-06
    - 1.2881782244154589e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.011510426929603341
      - 0.0016612726104732508
      - 0.012081705673088404
      translation_m:
      - 0.00022835390259570978
      - 0.00014360675670551458
      - 0.00018275477979048677
    lever_mm: 1.8763220777605465
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.011469144444704532
      - 0.0011201906345262042
      - 0.01252790193153224
      translation_m:
      - 0.0002587114043148137
      - -5.134687157061713e-05
      - -0.00013482343428780153
    lever_mm: 1.7057817255884669
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00942730688964211
      - -0.06940956527870278
      - -0.09649711811631695
      translation_m:
      - -0.010227657735811647
      - 0.002988318397334415
      - 0.00321726554481332
    lever_mm: 64.09467742666153
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.006470425624233986
      - -0.25784656573042825
      - 0.13001275671152981
      translation_m:
      - -0.0038974421123816705
      - 0.005811516585676861
      - 0.012838273331801566
    lever_mm: 84.19761923546002
  command_limits:
  - -0.9999133893542355
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000433071983146
  stroke_mm: 0.279
  rotation_range_deg: 9.862
  servo:
    board: 0
    channel: 0
    min_pulse_us: 1383.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: jaw.a1
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.17729411870077227
    - 0.00013430902710716682
    - -2.3402426717900195e-06
    translation_m:
    - -3.862469274799135e-07
    - -0.0021744314537354187
    - 0.015841874606072958
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.013928094549399887
      - -0.05254134697461828
      - -0.055880603805453025
      translation_m:
      - 0.005203452604073764
      - -0.0031805420733392476
      - 0.006480923337801409
    lever_mm: 31.656986610246804
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.012968784816433244
      - 0.04254268408480048
      - 0.07019285155238246
      translation_m:
      - 0.0017539450456555475
      - 0.01288548111450814
      - 0.004451768522733653
    lever_mm: 48.89604647367416
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.00464773535540958
      - -0.025609686586527344
      - -0.0621596495778809
      translation_m:
      - 0.008525003793540539
      - -0.012423481301810714
      - 0.00695832364756791
    lever_mm: 59.03833251834319
  command_limits:
  - -1.0
  - 0.2250031319048794
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.326488871012117
  stroke_mm: 19.588
  rotation_range_deg: 12.444
  servo:
    board: 0
    channel: 1
    min_pulse_us: 1454.0
    max_pulse_us: 1687.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: jaw.a2
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.16581150089360439
    - -0.0016068703942611633
    - 1.9128235715769495e-05
    translation_m:
    - 3.8306731095453e-07
    - 0.0030240844690930238
    - -0.015851939421131837
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0356248486834794
      - 0.16374352703261164
      - 0.0713764702259097
      translation_m:
      - -0.0015297702264469104
      - 0.0033113881531665187
      - -0.0012715252557987037
    lever_mm: 11.310332293129276
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03851625049454193
      - -0.18366684926901514
      - -0.04835221643320122
      translation_m:
      - 0.0007564552476129327
      - 0.015267431674298811
      - -0.005895591038040105
    lever_mm: 47.9699449580975
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0038406795937394695
      - -0.0025553730790526465
      - -0.02269414051912556
      translation_m:
      - 0.004082872004878488
      - 0.002210232642223011
      - -0.0022077567034975466
    lever_mm: 15.052189817453472
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.005754957846571391
      - -0.003191946901444511
      - 0.03281170528551906
      translation_m:
      - -5.45172525650965e-05
      - -0.0008502105721546266
      - -0.0024936062998343876
    lever_mm: 7.715424032440188
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.003976046855769592
      - 0.0006625281647997741
      - -0.003420341382337954
      translation_m:
      - -0.005053173470754501
      - -0.009597496400282752
      - 0.003229165543329167
    lever_mm: 33.13511591758588
  command_limits:
  - -1.0
  - 0.0014647514933583048
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.97074781731111
  stroke_mm: 16.161
  rotation_range_deg: 9.515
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
    - -0.48047898925084
    - 0.004291021933838933
    - 9.816177357121088e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9994354196952916
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002823698625859
  stroke_mm: 0.0
  rotation_range_deg: 55.045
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
    - 0.004480003772139781
    - 0.47826874955072674
    - 0.00027193280595605207
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999751026166963
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000124488466238
  stroke_mm: 0.0
  rotation_range_deg: 54.807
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
    - -0.4804779230704644
    - -0.004326476985118335
    - -9.813526778279001e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9994358383844737
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002821603997967
  stroke_mm: 0.0
  rotation_range_deg: 55.045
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
    - 0.004540410799918703
    - -0.4782665795990635
    - -0.00027266211305543146
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999751942126153
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00012403047526
  stroke_mm: 0.0
  rotation_range_deg: 54.807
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
    - -0.026150493637446426
    - 0.03459061866183937
    - -0.03289336720213062
    translation_m:
    - -0.000602492339554789
    - -0.00787712792348423
    - -0.0003230120398982418
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.02147897643323614
      - 0.02903354572684419
      - -0.01822811902738567
      translation_m:
      - -0.0011497870575865373
      - -0.0015026547440370919
      - -0.0027233047903681895
    lever_mm: 14.186336870013342
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.001748621250657791
      - -0.019223285671498544
      - 0.009601389543213627
      translation_m:
      - 5.7474023548402525e-06
      - -0.0001718211456867405
      - -0.00014941496052537967
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.4795044631096778
  transmission: rocker
  lever_mm: 33.825391945497685
  half_range_deg: 13.518039653603513
  stroke_mm: 11.698
  rotation_range_deg: 4.614
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1422.0
    max_pulse_us: 1656.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - -0.025976998961724486
    - -0.034366506388760105
    - 0.03285840729146288
    translation_m:
    - 0.0006018838169734422
    - -0.007871342274417005
    - -0.0003241791447542343
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.02161250424284147
      - -0.029103988273982383
      - 0.018251337051820627
      translation_m:
      - 0.0011499633099770633
      - -0.0015072602312730264
      - -0.002723760727713618
    lever_mm: 14.188818551473815
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0016723071711046583
      - 0.01925545366600492
      - -0.00959064435007126
      translation_m:
      - -5.552042269778977e-06
      - -0.0001730804198384308
      - -0.00014984081281670691
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.4786210315430285
  transmission: rocker
  lever_mm: 33.780932635999854
  half_range_deg: 13.526116275465673
  stroke_mm: 11.683
  rotation_range_deg: 4.59
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1344.0
    max_pulse_us: 1577.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.1617596385245148
    - -0.18600207643014258
    - 0.06088871470054983
    translation_m:
    - 0.00114168356710288
    - 0.0026296579353408877
    - 0.004004221124804383
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0802591570097232
      - 0.031120812595508758
      - -0.04313714487116297
      translation_m:
      - 0.0004483772215895209
      - 0.0011731271518461484
      - 0.0014843352975037864
    lever_mm: 9.481599655618592
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.16024743780111653
      - -0.05071196953037209
      - -0.0705041021190701
      translation_m:
      - -0.0002733419517906503
      - 0.0022472854625933216
      - 0.0006051937103134544
    lever_mm: 11.427259526806449
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.06010513501078229
      - -0.010951912530771981
      - 0.019304952347354055
      translation_m:
      - -0.000435584508619292
      - -0.00199476992912368
      - -0.0027420427304655306
    lever_mm: 16.671289839963414
  command_limits:
  - -0.6901345364093497
  - 1.0
  transmission: rocker
  lever_mm: 24.014996543553824
  half_range_deg: 11.833377502887739
  stroke_mm: 8.323
  rotation_range_deg: 24.588
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1363.0
    max_pulse_us: 1596.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.16269584656432473
    - 0.18661820718438302
    - -0.061784276401340696
    translation_m:
    - -0.0011420045639127087
    - 0.0026284056902052193
    - 0.004003030455036794
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.08038416814748199
      - -0.03113879929488222
      - 0.043111648553254306
      translation_m:
      - -0.00044917675108293383
      - 0.0011706974690865871
      - 0.0014820852224144382
    lever_mm: 9.470783074391997
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06037535285912734
      - 0.010968976536526094
      - -0.019525104149916546
      translation_m:
      - 0.0004351945116215354
      - -0.0019896573185560493
      - -0.002735939449846516
    lever_mm: 16.639316387148938
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.1611933468831125
      - 0.05136113753941696
      - 0.07067475893051438
      translation_m:
      - 0.00027461104500495795
      - 0.0022525503172694493
      - 0.000587950706595624
    lever_mm: 11.435822077389911
  command_limits:
  - -0.6908238704308515
  - 1.0
  transmission: rocker
  lever_mm: 24.017029954540217
  half_range_deg: 11.828553138952108
  stroke_mm: 8.324
  rotation_range_deg: 24.72
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1404.0
    max_pulse_us: 1637.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.4545147364329978
    - -0.26367616203121746
    - -0.40099467694704166
    translation_m:
    - 0.0016739868885217019
    - 0.0139126047325738
    - -0.010846837568177874
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.009934205407641564
      - -0.016457906098212387
      - 0.027941507342903845
      translation_m:
      - -0.0018586305080130162
      - -0.0011185413462723316
      - 0.0008518246136831133
    lever_mm: 8.452273031603067
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.029358756819085053
      - 0.02046082632833929
      - 0.020937287135478752
      translation_m:
      - 0.0007109958910264297
      - -0.0033381842628187534
      - -0.0037786474753401665
    lever_mm: 18.467208565609642
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002929416762785271
      - 0.004790468342009192
      - -0.004579450222012453
      translation_m:
      - -2.2969455721054354e-06
      - -1.6727680894118422e-05
      - -1.527722289513687e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.24959163183929667
  transmission: rocker
  lever_mm: 64.26878556960854
  half_range_deg: 16.005228820684113
  stroke_mm: 22.143
  rotation_range_deg: 47.324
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
    - -0.45268572088502546
    - 0.26257531428529607
    - 0.3999426187560326
    translation_m:
    - -0.001661668426051393
    - 0.013906199217986226
    - -0.010846374723984625
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.009420994123302318
      - 0.015445442120288267
      - -0.02852767316558952
      translation_m:
      - 0.0018479837059997405
      - -0.0011512112615924806
      - 0.0008601910900426684
    lever_mm: 8.490440951495966
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0032184318327121092
      - -0.004843890886659888
      - 0.00453439790066229
      translation_m:
      - 6.074779325043658e-06
      - -4.168509854018057e-05
      - -4.640535607122482e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.030024790091332274
      - -0.019781343388540543
      - -0.021556945403893864
      translation_m:
      - -0.0007076433144417142
      - -0.0033212975966833698
      - -0.0037575435351697535
    lever_mm: 18.368811613357188
  command_limits:
  - -1.0
  - 0.24960918386306616
  transmission: rocker
  lever_mm: 64.24619253970164
  half_range_deg: 16.005004011071374
  stroke_mm: 22.136
  rotation_range_deg: 47.158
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
    - -0.01160197799558406
    - 0.006966227847806378
    - 0.016881286970292557
    translation_m:
    - 7.823179771758061e-05
    - -0.0007679602204204894
    - -0.0007690495521132286
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005916138341207079
      - 0.0009155213131049773
      - -0.002155532328505293
      translation_m:
      - 1.8369514942203803e-05
      - -0.00026023349586589746
      - 2.6896815332237067e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.007288119115748175
      - 0.007693104609023962
      - 0.01276138892465203
      translation_m:
      - -5.982896835276606e-05
      - -0.0005323709709961343
      - 0.0002833463667230555
    lever_mm: 2.300986555010328
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.00785881765851959
      - 0.009895455208670316
      - 0.01803336210959266
      translation_m:
      - 0.0006449823805600311
      - -0.005198210501147333
      - 0.0019862316459501976
    lever_mm: 21.26949623943098
  command_limits:
  - -1.0
  - 0.3096845446547
  transmission: rocker
  lever_mm: 4.137112319800169
  half_range_deg: 15.270852879517658
  stroke_mm: 1.427
  rotation_range_deg: 1.624
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1442.0
    max_pulse_us: 1675.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.011188121070466137
    - 0.006996738517964335
    - 0.017118666171716944
    translation_m:
    - 8.223081635265386e-05
    - 0.0007735336677878878
    - 0.0007829418320568544
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00594509893108187
      - 0.0008427995570013274
      - -0.0021039029920062137
      translation_m:
      - 1.7798683984025683e-05
      - 0.00025716494046860874
      - -2.6773046454168128e-05
    lever_mm: 1.0
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.007475397125908277
      - 0.007501459152157353
      - 0.012559850690483631
      translation_m:
      - -5.931193448756126e-05
      - 0.0005302930828889705
      - -0.0002797066810837453
    lever_mm: 2.1954736286220538
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.007963608583708877
      - 0.010067136408294512
      - 0.01823376251402605
      translation_m:
      - 0.0006424401354593414
      - 0.005200187391370635
      - -0.0019984908224061114
    lever_mm: 20.43605760636469
  command_limits:
  - -0.25572892846729733
  - 1.0
  transmission: rocker
  lever_mm: 4.021982275399503
  half_range_deg: 15.927004265491728
  stroke_mm: 1.386
  rotation_range_deg: 1.555
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1449.0
    max_pulse_us: 1682.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.005429073228631629
    - -0.000758810093183208
    - -0.0011788051669420633
    translation_m:
    - -0.0006639258866566766
    - -0.004128559983930284
    - 0.001657425414963815
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0012608589870920484
      - -0.0004612530917479813
      - 0.005094651996889784
      translation_m:
      - 0.00026663754807544897
      - -0.0016028148869557423
      - 0.0005039535717696203
    lever_mm: 5.923224712452428
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0009609477599395212
      - 0.0009817552342915765
      - 0.03225984529351884
      translation_m:
      - 9.120769482829032e-05
      - 0.00029632636116976236
      - 0.00034994672999471204
    lever_mm: 1.6278670254833163
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008579510817593432
      - -0.0004394739752745084
      - 0.011591880287107632
      translation_m:
      - -1.911738984954711e-05
      - -0.002233586851784598
      - -0.0004527312061167004
    lever_mm: 7.935311419294599
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.00321571465763763
      - 0.02427963179965537
      - 0.007078627043765184
      translation_m:
      - 0.0002702010992046822
      - -0.0015519491555848342
      - -0.00012174861485965761
    lever_mm: 5.501207803505488
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.015407020351833604
      - 0.0028166272889891125
      - -0.03269713084850217
      translation_m:
      - -0.0004679112575010061
      - 0.0012695506269550852
      - 0.00041647128482293105
    lever_mm: 4.929102161023802
  command_limits:
  - -1.0
  - 0.19825784585685893
  transmission: rocker
  lever_mm: 15.661436702835557
  half_range_deg: 16.690898431546053
  stroke_mm: 5.39
  rotation_range_deg: 0.385
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1458.0
    max_pulse_us: 1691.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.004845706509290251
    - 0.0010185946478590308
    - 0.0011975673589079338
    translation_m:
    - 0.0006056613551353091
    - -0.0037648306285847067
    - 0.0015093449318733217
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0015960051063786513
      - -0.0006793719567831418
      - -0.003927025776104716
      translation_m:
      - -0.00020825000927482363
      - -0.0013562921594808723
      - 0.00046798307912715193
    lever_mm: 5.049155681330695
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.01671172840826237
      - 0.04391393604174649
      - -0.014474178245408384
      translation_m:
      - -0.00019404823396979674
      - -5.8190170634373076e-05
      - -0.0005946095479370675
    lever_mm: 2.1877189417227982
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.007103852247915134
      - -0.027296000344580722
      - -0.007781530661906861
      translation_m:
      - -0.00026230985373875196
      - -0.0010800521136593323
      - 0.00024464302707453235
    lever_mm: 3.9634694629385283
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0006553979109651972
      - -0.0014490419541805027
      - -0.012314914079935747
      translation_m:
      - 0.00026194918655685675
      - -0.0013467338843247403
      - -0.00010463712252421642
    lever_mm: 4.792004409037331
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0009941832649696775
      - -0.0023838006409379604
      - 0.02564347946830648
      translation_m:
      - 0.0003572333791900758
      - 0.0007122157295119346
      - 0.00045642532147887054
    lever_mm: 3.197976285386326
  command_limits:
  - -1.0
  - 0.1985683935402894
  transmission: rocker
  lever_mm: 14.282723128707607
  half_range_deg: 16.686573839082058
  stroke_mm: 4.915
  rotation_range_deg: 0.35
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1309.0
    max_pulse_us: 1542.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.006681023446444105
    - 0.0636514020035577
    - -0.015125859769335651
    translation_m:
    - -0.0031409000393111735
    - 0.0025458383379823053
    - 0.007837932124350744
  couplings: []
  command_limits:
  - -0.021983766675421047
  - 1.0
  transmission: rocker
  lever_mm: 26.32977487202988
  half_range_deg: 19.569782468327542
  stroke_mm: 9.013
  rotation_range_deg: 3.851
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1277.0
    max_pulse_us: 1510.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.006993521741239107
    - 0.06418111485678744
    - -0.015412776390012848
    translation_m:
    - -0.003143926999234093
    - -0.002544855952157449
    - -0.00784533154383522
  couplings: []
  command_limits:
  - -1.0
  - 0.020448012022861825
  transmission: rocker
  lever_mm: 26.31373504951962
  half_range_deg: 19.59923461495452
  stroke_mm: 9.007
  rotation_range_deg: 3.881
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1277.0
    max_pulse_us: 1510.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.02285884736601155
    - 0.07018635587015805
    - -0.0006467984769650503
    translation_m:
    - -0.010466606704152668
    - -0.002925764175943561
    - -0.0018038688795342696
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03129177355722327
      - 0.20071701440637638
      - -0.07403605071399048
      translation_m:
      - 0.007164865676869848
      - -0.007622191760152176
      - -0.013354469099708204
    lever_mm: 94.25162788988035
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.041243217047091094
      - -0.001271814555281613
      - -0.008624858957682282
      translation_m:
      - 0.012235529840882145
      - -0.002921684100266761
      - -0.00577950889403249
    lever_mm: 76.91544357336132
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.04284434406942395
      - -0.012431069608628192
      - -0.01913966805980945
      translation_m:
      - -0.003839965051898765
      - -0.0028941425057585424
      - -0.004785239769359653
    lever_mm: 37.69079144472696
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.05445312866021379
      - 0.03635467827574308
      - 0.05996364863362579
      translation_m:
      - -0.012486510886145805
      - -0.0008231488244221352
      - -0.002659963211124719
    lever_mm: 71.07903272724786
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.025529836017218307
      - -0.015440137965362994
      - -0.036028135201309874
      translation_m:
      - 0.0024392417877336994
      - -0.0035358441412796683
      - -0.004409398449542573
    lever_mm: 34.20209304696345
  command_limits:
  - -1.0
  - 0.9288415562984185
  transmission: rocker
  lever_mm: 61.207848978230416
  half_range_deg: 10.368918035124356
  stroke_mm: 21.249
  rotation_range_deg: 8.158
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1387.0
    max_pulse_us: 1621.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.02458057442526476
    - -0.3877902677762299
    - -0.2388679706631488
    translation_m:
    - -0.0013675364266623182
    - 0.023606217365652864
    - -0.017208173679885773
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03805238305576117
      - -0.0067247365538120815
      - -0.023128862283532312
      translation_m:
      - -0.0010379132119591812
      - -0.006664297398278132
      - 0.003630688617062922
    lever_mm: 31.179878699905675
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.004320307555983697
      - 0.006586880474062265
      - 0.0019504699653104599
      translation_m:
      - -0.004980011119677209
      - -0.0075137268849175464
      - -0.0012396363979917835
    lever_mm: 37.03876410755401
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.013612379374951541
      - 0.004272668932674348
      - 0.01765239519270587
      translation_m:
      - -0.0066820771219914706
      - 0.0016859325203282265
      - 0.0002042179341448872
    lever_mm: 28.064810298232167
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.008537886392356883
      - 0.008023413866195825
      - -0.00903160983164249
      translation_m:
      - 0.0033677378230304975
      - 0.01798165008364165
      - -0.009806322930546474
    lever_mm: 84.4927804272463
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0019144145594023805
      - -0.004208521302682458
      - -0.0012349920774767334
      translation_m:
      - 0.004304712266095558
      - -0.005709833246380825
      - 0.0028012978178492626
    lever_mm: 31.261608469730202
  command_limits:
  - -1.0
  - 0.40636454651357556
  transmission: rocker
  lever_mm: 119.04307415217025
  half_range_deg: 14.22106384122144
  stroke_mm: 41.129
  rotation_range_deg: 36.753
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1336.0
    max_pulse_us: 1570.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.007996521082851805
    - 0.14785729201666342
    - -0.0553550340209114
    translation_m:
    - -0.015627868325869636
    - -0.0006104209806837228
    - -0.0057862009302050215
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.014894461011647745
      - 0.025357191169658757
      - 0.12439070988600408
      translation_m:
      - 0.015064243259791665
      - -0.004327666953537482
      - -0.00825927537185295
    lever_mm: 98.66666612511771
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.030330179514210652
      - -0.006335702263523708
      - -0.028036721222741583
      translation_m:
      - -0.011064772471478081
      - 0.0015961600174204595
      - 0.0061271735849173165
    lever_mm: 70.99763295701565
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.03985602838246535
      - -0.00518343403853462
      - -0.014271339759868386
      translation_m:
      - 0.004198617563717395
      - 9.848867798907708e-05
      - 0.005958771878788543
    lever_mm: 40.599715037781934
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.04505533311879725
      - -0.03795691454134078
      - -0.03626677666531441
      translation_m:
      - 0.011178447779387177
      - -0.0002821576693086437
      - 0.002695932487314355
    lever_mm: 64.05901950646123
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.043969246844737554
      - 0.022962223300951268
      - 0.050257394908924995
      translation_m:
      - -0.003727714247983543
      - 0.004120045468868414
      - 0.003296283262310441
    lever_mm: 35.978873400257676
  command_limits:
  - -1.0
  - 0.9334685625842595
  transmission: rocker
  lever_mm: 92.87071535288734
  half_range_deg: 10.34410405580536
  stroke_mm: 32.242
  rotation_range_deg: 17.512
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1387.0
    max_pulse_us: 1620.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.01822905026979291
    - -0.17313291123518287
    - -0.19593386278437636
    translation_m:
    - -0.0008772554275446122
    - -0.01014275208430081
    - 0.0052989056656511
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0049924947898764595
      - -0.05245827268554111
      - 0.07700091875107623
      translation_m:
      - 0.001248647216790806
      - -0.0034560829645536753
      - -0.003666740508768376
    lever_mm: 25.276705917367945
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0050082800435902455
      - 0.016406937603090956
      - 0.025059088091951266
      translation_m:
      - -0.002127211701200071
      - -6.875702936939372e-05
      - -0.0012172870811653573
    lever_mm: 11.93837727181233
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0069639017917135625
      - 0.006939020803101786
      - 0.01080904909523668
      translation_m:
      - -0.002760110037343674
      - 0.0028963576584570684
      - -0.00090175009858975
    lever_mm: 19.969557898028405
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.006261735474349381
      - -0.014034061228483477
      - -0.002775744608283053
      translation_m:
      - 0.002508357164375062
      - -0.0010960073845995323
      - 0.0002451871413503828
    lever_mm: 13.381902842949012
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.004347817412805255
      - 0.013030738743960536
      - -0.01110409002343862
      translation_m:
      - 0.0016340980217392016
      - -0.005754965563408898
      - 0.003606015252638817
    lever_mm: 34.01199651744839
  command_limits:
  - -0.6875562337456663
  - 1.0
  transmission: rocker
  lever_mm: 55.88351455529804
  half_range_deg: 11.851456917443514
  stroke_mm: 19.368
  rotation_range_deg: 25.343
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1404.0
    max_pulse_us: 1637.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.032437092827843024
    - -0.1730092377960519
    - -0.06252011415169297
    translation_m:
    - -0.00043649356762031705
    - 0.0010709982215149644
    - 0.0015849986069573748
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.006508044699074112
      - 0.1605915605122416
      - 0.08102330081714205
      translation_m:
      - 0.0007126394652200711
      - 0.000371354861245938
      - 0.0012897815822467053
    lever_mm: 8.107950726525619
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.008398345780692894
      - 0.004110367282729395
      - -0.022388372304526886
      translation_m:
      - -0.00027878410565610167
      - -0.0029316467670512268
      - 0.0009359952102672733
    lever_mm: 16.48677469001864
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.016776065446830482
      - 0.006985420207523209
      - 0.010109506109550557
      translation_m:
      - 0.00020968891605140625
      - -0.0032930654546454345
      - 0.0008804673353718097
    lever_mm: 18.221546441001927
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.03608022436337075
      - -0.02786493142439767
      - -0.00987885722611425
      translation_m:
      - -2.1689060672713722e-05
      - 0.0017607977515802994
      - -0.0009615154121737693
    lever_mm: 10.70472066059662
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.03706874499383114
      - 0.045299311198451604
      - 0.0066980779462403805
      translation_m:
      - 0.00023467835711302653
      - 0.002080589445486983
      - -0.0011477177476591149
    lever_mm: 12.739540675457821
  command_limits:
  - -0.8514099471244853
  - 1.0
  transmission: rocker
  lever_mm: 10.468621709416364
  half_range_deg: 10.802577803507521
  stroke_mm: 3.633
  rotation_range_deg: 19.815
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1374.0
    max_pulse_us: 1608.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - 0.06362261602912457
    - -0.003268406300368585
    - -0.006498013066404345
    translation_m:
    - -0.0009397234255769482
    - 0.00017976066354397096
    - -0.0025644259849665974
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.12815649708533844
      - -0.25767528414233015
      - -0.18976532926048933
      translation_m:
      - -0.0028647490373211316
      - -0.0022968883441630804
      - -0.005111468011203058
    lever_mm: 32.20609454009042
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08523585508105756
      - -0.023435070662972717
      - 0.19004694908616812
      translation_m:
      - 0.0017440208212376506
      - 0.002718920582916332
      - 0.00394262905996572
    lever_mm: 26.08222362946317
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.03130908520924335
      - 0.028503105259624403
      - -0.03163178549763644
      translation_m:
      - -0.004670809702237303
      - -0.001839840453893672
      - -0.0026244836040158308
    lever_mm: 28.988025334267984
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.03666958162567547
      - 0.05331068747671385
      - 0.00017090337879518413
      translation_m:
      - 0.0007273117662530918
      - -0.004080464293602213
      - -0.0007313093786007839
    lever_mm: 21.537536735084203
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.01500256918648428
      - -0.03115922391991486
      - 0.004445470428667374
      translation_m:
      - 0.0021301757022696615
      - 0.00023330296868903853
      - 0.0012365661038811343
    lever_mm: 12.660628927719754
  command_limits:
  - -0.7747680449888737
  - 1.0
  transmission: rocker
  lever_mm: 14.006426710099218
  half_range_deg: 11.269078264323483
  stroke_mm: 4.858
  rotation_range_deg: 6.512
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1397.0
    max_pulse_us: 1631.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - -0.04707220336578947
    - -0.003880414455793795
    - -0.012129399228762727
    translation_m:
    - -0.0020371556761465373
    - 0.0012682094001640757
    - 0.0011592935885803282
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.1316460509494302
      - -0.1227130511686552
      - 0.2816664959357987
      translation_m:
      - -0.0010801263996206075
      - -0.0025641382137653527
      - -0.0033961148541931225
    lever_mm: 23.26780871961569
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.13656148624537795
      - -0.04383954666490009
      - -0.26453004989916207
      translation_m:
      - -0.0004746262788900468
      - 0.002604777287248847
      - 0.0032779715927032725
    lever_mm: 22.33164120593913
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.04748729411822735
      - 0.005713175487416966
      - -0.033378899050454984
      translation_m:
      - -0.0030652194764591765
      - 0.003853929965725058
      - 0.0011161405410781344
    lever_mm: 26.75946585899817
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01328872078213197
      - -0.02163986805922212
      - -0.01679452454207873
      translation_m:
      - 0.0009336952716411756
      - -0.000277600648321124
      - -0.0012388582620910058
    lever_mm: 8.352181546485333
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.03412794046654179
      - 0.023723388837785492
      - 0.020439744108085616
      translation_m:
      - 0.0016202277084036354
      - 0.004614552274681159
      - 0.00021922316332720988
    lever_mm: 25.945791152689598
  command_limits:
  - -1.0
  - 0.8388803942185106
  transmission: rocker
  lever_mm: 14.123995656281377
  half_range_deg: 10.876183172587265
  stroke_mm: 4.901
  rotation_range_deg: 5.138
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1393.0
    max_pulse_us: 1626.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.18301195660363304
    - 0.08017226173373872
    - 0.1290689319660436
    translation_m:
    - -0.004248581672788869
    - 0.0031850309409580794
    - 0.001275054455539635
  couplings:
  - control_point: nose_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0030975260169820197
      - -0.00421950992229562
      - 0.0004811834180846442
      translation_m:
      - -0.0002673945608429325
      - 0.001618440576033557
      - -0.0006177177931407425
    lever_mm: 9.290146939596386
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03754697459743754
      - 0.0637453891442255
      - -0.20134526215274742
      translation_m:
      - 0.007838475402302217
      - -0.007609728356788466
      - -0.015716938075999214
    lever_mm: 101.44787594387216
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.027654257402926513
      - 0.0016004338060044464
      - 0.004542278146273743
      translation_m:
      - 0.018308823201866765
      - -0.005212970843199966
      - -0.014090339108153296
    lever_mm: 125.52626790336957
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.058726952825576335
      - -0.005387361112519134
      - 0.031190124871927065
      translation_m:
      - -0.0024465683308681333
      - -0.0044146103556618795
      - -0.01578541222720993
    lever_mm: 87.83643071059294
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.01184747174815199
      - -0.02811995659474424
      - -0.03477255917510265
      translation_m:
      - -0.0013610612038097328
      - -0.0022256266929478728
      - -0.00732985054678779
    lever_mm: 41.23601029699907
  command_limits:
  - -0.8389853035071845
  - 1.0
  transmission: rocker
  lever_mm: 28.942787739704897
  half_range_deg: 10.87556271486096
  stroke_mm: 10.042
  rotation_range_deg: 25.063
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1393.0
    max_pulse_us: 1626.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.1547509437269647
    - -0.054372970229369745
    - -0.09536750062218899
    translation_m:
    - -0.012018159022605585
    - -0.0019597494035326806
    - 0.00040867330106908716
  couplings:
  - control_point: nose_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005172710364420177
      - 0.0028433807573762485
      - 0.0019182227563543483
      translation_m:
      - 2.6794958812338774e-05
      - 0.00014324469693257738
      - -4.598714198496127e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.04284892761706099
      - 0.2706897848120981
      - -0.04508013565611259
      translation_m:
      - -0.013630216391405655
      - 0.0062244627835834196
      - 0.010722404893657429
    lever_mm: 102.6735130056628
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0425967660382817
      - -0.016263192464283486
      - -0.03108492597271808
      translation_m:
      - 0.012295069208268951
      - -0.004105835082543633
      - -0.015337594360684185
    lever_mm: 111.90197269863287
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.027298262698747345
      - -0.008553691418111659
      - -0.01116876509734524
      translation_m:
      - -0.002299692451085776
      - -0.0028913229526872433
      - -0.010818788580279008
    lever_mm: 63.704385504603835
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.006849581780059485
      - 0.027442799775190117
      - 0.02405939420273633
      translation_m:
      - -0.012386282659826796
      - 0.0038992462240796237
      - -0.00395581466797063
    lever_mm: 75.64339463033602
  command_limits:
  - -0.9345899562777782
  - 1.0
  transmission: rocker
  lever_mm: 67.89247497563873
  half_range_deg: 10.338108049770263
  stroke_mm: 23.571
  rotation_range_deg: 21.031
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1380.0
    max_pulse_us: 1613.0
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
