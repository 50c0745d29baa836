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
    - -0.15
    - 0.15
    y:
    - -2.91
    - 1.72
    z:
    - -13.87
    - 16.45
  rotation_bounds_deg:
    x:
    - -2.43
    - 19.69
    y:
    - -5.06
    - 5.08
    z:
    - -0.02
    - 0.02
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
    - -32.53
    - 32.52
    y:
    - -32.4
    - 32.4
    z:
    - -0.04
    - 0.04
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
    - -32.52
    - 32.51
    y:
    - -32.39
    - 32.4
    z:
    - -0.04
    - 0.04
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
    - -1.21
    - 3.61
    y:
    - -8.32
    - 11.1
    z:
    - -1.04
    - 0.76
  rotation_bounds_deg:
    x:
    - -4.44
    - 2.74
    y:
    - -3.82
    - 4.48
    z:
    - -5.09
    - 6.23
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
    - -3.66
    - 1.23
    y:
    - -8.18
    - 11.1
    z:
    - -1.04
    - 0.75
  rotation_bounds_deg:
    x:
    - -4.44
    - 2.85
    y:
    - -4.41
    - 3.86
    z:
    - -6.45
    - 5.37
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
    - -3.28
    - 3.28
    y:
    - -4.07
    - 5.07
    z:
    - -6.02
    - 7.36
  rotation_bounds_deg:
    x:
    - -8.41
    - 6.46
    y:
    - -9.78
    - 7.04
    z:
    - -4.31
    - 6.15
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
    - -3.35
    - 3.24
    y:
    - -4.34
    - 5.55
    z:
    - -6.35
    - 7.96
  rotation_bounds_deg:
    x:
    - -8.35
    - 5.78
    y:
    - -7.33
    - 10.53
    z:
    - -6.22
    - 4.45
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
    - -2.52
    - 0.77
    y:
    - -14.53
    - 4.08
    z:
    - -2.92
    - 10.86
  rotation_bounds_deg:
    x:
    - -8.73
    - 33.79
    y:
    - -5.29
    - 20.89
    z:
    - -11.27
    - 31.85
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
    - -0.78
    - 2.54
    y:
    - -14.62
    - 4.12
    z:
    - -2.95
    - 10.92
  rotation_bounds_deg:
    x:
    - -8.72
    - 33.68
    y:
    - -20.83
    - 5.28
    z:
    - -31.72
    - 11.18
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
    - -1.04
    - 0.43
    y:
    - -1.87
    - 4.71
    z:
    - -3.54
    - 6.36
  rotation_bounds_deg:
    x:
    - -7.95
    - 7.91
    y:
    - -4.61
    - 2.57
    z:
    - -2.7
    - 1.71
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
    - -0.38
    - 0.95
    y:
    - -2.6
    - 5.38
    z:
    - -5.12
    - 7.84
  rotation_bounds_deg:
    x:
    - -8.06
    - 8.8
    y:
    - -2.5
    - 4.8
    z:
    - -2.7
    - 3.45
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
    - -0.29
    - 0.57
    y:
    - -2.08
    - 4.14
    z:
    - -1.81
    - 0.91
  rotation_bounds_deg:
    x:
    - -0.76
    - 1.51
    y:
    - -0.79
    - 0.4
    z:
    - -1.06
    - 0.53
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
    - -0.39
    - 0.21
    y:
    - -1.88
    - 3.52
    z:
    - -1.68
    - 0.9
  rotation_bounds_deg:
    x:
    - -0.41
    - 0.77
    y:
    - -0.27
    - 0.51
    z:
    - -0.31
    - 0.58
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
    - -5.56
    - 2.77
    y:
    - -7.24
    - 10.83
    z:
    - -6.2
    - 12.18
  rotation_bounds_deg:
    x:
    - -1.97
    - 1.97
    y:
    - -1.86
    - 5.13
    z:
    - -3.27
    - 2.45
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
    - -1.9
    - 5.31
    y:
    - -6.48
    - 10.51
    z:
    - -2.94
    - 10.44
  rotation_bounds_deg:
    x:
    - -3.45
    - 3.01
    y:
    - -7.49
    - 3.16
    z:
    - -1.73
    - 2.78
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
    - -31.75
    - 34.25
    y:
    - -58.16
    - 40.94
    z:
    - -97.99
    - 100.0
  rotation_bounds_deg:
    x:
    - -25.09
    - 27.26
    y:
    - -83.68
    - 89.33
    z:
    - -64.54
    - 68.38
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
    - -27.9
    - 27.08
    y:
    - -60.75
    - 39.77
    z:
    - -55.87
    - 53.23
  rotation_bounds_deg:
    x:
    - -24.02
    - 23.97
    y:
    - -80.11
    - 80.09
    z:
    - -73.12
    - 57.9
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
    - -20.7
    - 22.48
    y:
    - -82.19
    - 88.52
    z:
    - -32.72
    - 30.28
  rotation_bounds_deg:
    x:
    - -13.49
    - 13.89
    y:
    - -10.19
    - 12.05
    z:
    - -9.07
    - 8.25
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
    - -26.36
    - 26.49
    y:
    - -83.46
    - 88.57
    z:
    - -42.66
    - 37.49
  rotation_bounds_deg:
    x:
    - -12.81
    - 15.3
    y:
    - -12.85
    - 11.0
    z:
    - -8.39
    - 10.22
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
    - -34.61
    - 36.77
    y:
    - -31.88
    - 38.56
    z:
    - -18.66
    - 17.56
  rotation_bounds_deg:
    x:
    - -22.09
    - 18.91
    y:
    - -11.36
    - 15.57
    z:
    - -19.53
    - 25.55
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
    - -35.51
    - 38.33
    y:
    - -49.55
    - 58.48
    z:
    - -41.14
    - 40.62
  rotation_bounds_deg:
    x:
    - -21.9
    - 19.98
    y:
    - -13.03
    - 10.31
    z:
    - -22.01
    - 20.84
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 8.553495998242227e-05
    - -0.08624960022268836
    - 0.0001876238919911282
    translation_m:
    - 0.00013635149000292574
    - -4.035850996682446e-06
    - 2.749435114302707e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.021850373270586275
      - 0.0038560347935268544
      - 0.016230481167080424
      translation_m:
      - 0.0006884592574003508
      - 0.00013059844296329584
      - -0.00042204217021681235
    lever_mm: 4.710655281525883
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03186410393665793
      - 0.024175738769538012
      - 0.009123046313527306
      translation_m:
      - 0.0005650683355400266
      - -0.00010342273971347424
      - -5.279113137275141e-05
    lever_mm: 3.322011710221605
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.006995177739860434
      - -0.0997463639971103
      - 0.047993756321583106
      translation_m:
      - -0.003832968254762654
      - -0.005908641494580125
      - -0.019943779919725794
    lever_mm: 121.7998237988701
  command_limits:
  - -0.9999500463727077
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00024977437503
  stroke_mm: 0.278
  rotation_range_deg: 9.883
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
    - -0.22170274116673913
    - -0.002373079480549881
    - 6.4802961852866525e-06
    translation_m:
    - 7.490339150323427e-06
    - -0.0017066977275810157
    - 0.013803416976874509
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.00133767682969499
      - 0.00563112457009897
      - -0.03528849026070561
      translation_m:
      - -0.0022058999254170393
      - 0.0014984777099557602
      - -0.0009804375885139893
    lever_mm: 9.823385825315446
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.01144619343693564
      - 0.06670216627973669
      - 0.049543591038025095
      translation_m:
      - 0.003678697010671892
      - 0.0014831381133376407
      - 0.008352436382848858
    lever_mm: 31.968647989521394
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.00033093219855535953
      - -0.021712685140426496
      - -0.025484396599532704
      translation_m:
      - 0.002210378117253035
      - -0.01171150418059731
      - 0.0004736930999376632
    lever_mm: 41.23898863012907
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0011888819120132136
      - -0.016344919237663253
      - 0.017702835273048948
      translation_m:
      - -0.010077510161922302
      - -0.015688033681334472
      - 0.0038425590489563457
    lever_mm: 65.82149028484085
  command_limits:
  - -1.0
  - 0.18962335824335083
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.81204379639356
  stroke_mm: 16.546
  rotation_range_deg: 15.112
  servo:
    board: 0
    channel: 1
    min_pulse_us: 1459.0
    max_pulse_us: 1692.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: jaw.a2
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.12170026291163279
    - -0.0016088473263171721
    - -6.462334285414214e-05
    translation_m:
    - 9.297994270532106e-06
    - -0.0025756590256026226
    - 0.013801792828055263
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.03948248992970446
      - -0.14531318869204268
      - -0.06786300989204085
      translation_m:
      - -0.001939870889179899
      - -0.0037793065015136124
      - -0.0019161942784286807
    lever_mm: 13.65434451306712
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.020233837959309695
      - 0.13610636534389609
      - 0.06445198943100015
      translation_m:
      - 0.006054687932708956
      - -0.009645767954013637
      - 0.006345318511871163
    lever_mm: 38.1977479536206
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0012768740892398355
      - 0.01872449894971834
      - 0.03138100016363801
      translation_m:
      - 0.0011410773147395121
      - 0.005855600551141601
      - -0.002735922203216026
    lever_mm: 19.229808379116808
  command_limits:
  - -0.002191945150573987
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.956256979290632
  stroke_mm: 14.071
  rotation_range_deg: 6.989
  servo:
    board: 0
    channel: 2
    min_pulse_us: 1494.0
    max_pulse_us: 1727.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyeball_left.a0
  module: face
  control_point: eyeball_left
  pose_per_unit:
    rotation_rad:
    - -0.448269825563878
    - 0.11921874303289817
    - 0.0002060985282043733
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9997612862119597
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.001193711417889
  stroke_mm: 0.0
  rotation_range_deg: 53.147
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
    - 0.11941443417744733
    - 0.4462438377691043
    - 0.00042600865432290203
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999302889089327
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000348567604851
  stroke_mm: 0.0
  rotation_range_deg: 52.933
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
    - -0.4484687948135066
    - -0.1189058621806319
    - -0.00020578594678398582
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9997602410228639
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.001198938613829
  stroke_mm: 0.0
  rotation_range_deg: 53.16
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
    - 0.11903544356749272
    - -0.4464477405582144
    - -0.00042420325433562846
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999050049625684
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000474997748372
  stroke_mm: 0.0
  rotation_range_deg: 52.944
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
    - -0.03409036963313845
    - -0.021788935855814425
    - 0.08445130668735897
    translation_m:
    - 0.0008754005761606428
    - 0.00948031956672884
    - 0.00040310123059358703
  couplings:
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.032047079204277906
      - 0.0030527894878776274
      - -0.06252772727846333
      translation_m:
      - -0.0010804605810237932
      - -0.003523903500032122
      - 0.0015120728678315648
    lever_mm: 15.823986857000085
  command_limits:
  - -0.37155632079029816
  - 1.0
  transmission: rocker
  lever_mm: 37.84951711214897
  half_range_deg: 14.581975013957788
  stroke_mm: 13.07
  rotation_range_deg: 7.359
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1332.0
    max_pulse_us: 1566.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.03366312792298271
    - -0.021440833039367318
    - 0.08603846205266426
    translation_m:
    - 0.000897242179790937
    - -0.00946556224640157
    - -0.00040946092962460977
  couplings:
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.032233467524812556
      - 0.0035288747932672015
      - -0.06122319406761923
      translation_m:
      - -0.001123307132828281
      - 0.0036117759683210134
      - -0.001602241805017594
    lever_mm: 16.31755698523356
  command_limits:
  - -1.0
  - 0.3716928765046992
  transmission: rocker
  lever_mm: 37.80404363955577
  half_range_deg: 14.58052333913355
  stroke_mm: 13.054
  rotation_range_deg: 7.454
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1332.0
    max_pulse_us: 1566.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.13781272544541046
    - -0.14964131933446997
    - 0.028813857462116007
    translation_m:
    - 0.002019955282822218
    - 0.00450778027677421
    - 0.0064061433065426545
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.02944436285414907
      - -0.03325200054124705
      - -0.020708226440554076
      translation_m:
      - 0.0004180703197105001
      - 0.0004998194603692759
      - 0.00016241143493824002
    lever_mm: 3.3404667615022636
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0005982853937280142
      - 0.026335835776301806
      - -0.07834957860239959
      translation_m:
      - 0.0018403016723576445
      - -0.0010057247508219033
      - -0.0016735880347075486
    lever_mm: 13.346500705971163
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.11492851955430669
      - 0.04064442305751896
      - 0.048701484258049155
      translation_m:
      - -0.00010096403112384771
      - -0.0011021560852244585
      - -0.003389933379782161
    lever_mm: 17.738380463977137
  command_limits:
  - -0.7245123715751427
  - 1.0
  transmission: rocker
  lever_mm: 40.23897149811317
  half_range_deg: 11.597481311040008
  stroke_mm: 13.95
  rotation_range_deg: 20.301
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1366.0
    max_pulse_us: 1599.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.14502818388582023
    - 0.15734472565998966
    - -0.030177728786609084
    translation_m:
    - -0.0020127958239067323
    - 0.00481835619072322
    - 0.0067455363955374855
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.031648473918319604
      - 0.034451456174431315
      - 0.02459291070184924
      translation_m:
      - -0.00044260506353881277
      - 0.0005502626409034883
      - 0.00014330718360772602
    lever_mm: 3.517278072136727
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.012731030896254469
      - -0.020879451428577157
      - 0.07844680946476432
      translation_m:
      - -0.001813491622648328
      - -0.0008022724055435512
      - -0.0013699851393969339
    lever_mm: 11.764919286722526
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.11364756043355007
      - -0.04608527523538268
      - -0.04088497399055334
      translation_m:
      - -0.00017944235241216166
      - 0.0002639594202468822
      - -0.0015822674695454254
    lever_mm: 7.878975488730741
  command_limits:
  - -0.6918054702089842
  - 1.0
  transmission: rocker
  lever_mm: 41.63950104259362
  half_range_deg: 11.821690112829257
  stroke_mm: 14.432
  rotation_range_deg: 20.948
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
    - -0.5576435793255913
    - -0.3614477917201383
    - -0.5325020616492742
    translation_m:
    - 0.0014363950247741606
    - 0.010998318987904085
    - -0.009344369156849145
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.022000080216167665
      - -0.04594918085727132
      - 0.03671086807412946
      translation_m:
      - -0.002308095436592114
      - 0.004425843265014095
      - 0.0007669466832799743
    lever_mm: 18.348085523033813
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0001535692612819731
      - 0.009681899381194807
      - 0.006142566891345838
      translation_m:
      - 0.0003509084458345509
      - -0.0011089014294341352
      - -0.0015567116061424243
    lever_mm: 7.060161497553334
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.002048407175340359
      - -0.0028895576431950763
      - -0.011511064035177671
      translation_m:
      - -0.00040781758688314493
      - 0.0030194099940419345
      - -0.0008166313208782724
    lever_mm: 11.460469020435083
  command_limits:
  - -1.0
  - 0.2518575793189799
  transmission: rocker
  lever_mm: 52.69319619934299
  half_range_deg: 15.976258266439665
  stroke_mm: 18.156
  rotation_range_deg: 61.08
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
    - 0.555451375346542
    - -0.3599039561667416
    - -0.5307553748275396
    translation_m:
    - 0.0014155300003825552
    - -0.011005531034263744
    - 0.009317353685818194
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.021826769140905866
      - -0.04508358121664107
      - 0.03711169335653482
      translation_m:
      - -0.002314162723219048
      - -0.004271834418969982
      - -0.0007821309169414569
    lever_mm: 17.882424842232076
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0010353054729496398
      - 0.009774432509945152
      - 0.007943270297898325
      translation_m:
      - 0.0003566974632709031
      - 0.0011694112836519834
      - 0.0017006937115447607
    lever_mm: 7.611458331346929
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.003915471768284419
      - -0.00358408328916157
      - -0.009432946180267783
      translation_m:
      - -0.0003852883920956785
      - -0.0027619135457027685
      - 0.0008355943655666163
    lever_mm: 10.578982650055698
  command_limits:
  - -0.2521191156847601
  - 1.0
  transmission: rocker
  lever_mm: 52.65315895164544
  half_range_deg: 15.972921225679382
  stroke_mm: 18.142
  rotation_range_deg: 60.864
  servo:
    board: 0
    channel: 12
    min_pulse_us: 1450.0
    max_pulse_us: 1683.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_1.a0
  module: face
  control_point: eyelid_left_1
  pose_per_unit:
    rotation_rad:
    - 0.05913166121375024
    - -0.024601029382494307
    - 8.789438354977683e-06
    translation_m:
    - -0.0005046494098485344
    - 0.003328675410375407
    - 0.003700971210283842
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.008317756364032623
      - -0.0024828827177035316
      - -0.01475073722748613
      translation_m:
      - -0.0008001681793223656
      - 0.0046182131212940455
      - -0.0012735906592635908
    lever_mm: 19.996445702204742
  command_limits:
  - -0.4227500267443541
  - 1.0
  transmission: rocker
  lever_mm: 20.59843809120505
  half_range_deg: 14.057283165733294
  stroke_mm: 7.118
  rotation_range_deg: 5.221
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1338.0
    max_pulse_us: 1572.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - -0.0700300965870258
    - -0.0333379082688627
    - 0.009757463789770517
    translation_m:
    - -0.0005145275057162568
    - -0.003404513450075101
    - -0.0036763072881868023
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.009921568514763794
      - -0.005541035851382216
      - -0.01478880815954773
      translation_m:
      - -0.0008132715359563127
      - -0.004831146655183463
      - 0.001443985389558133
    lever_mm: 19.995701895612523
  command_limits:
  - -1.0
  - 0.35143915813804316
  transmission: rocker
  lever_mm: 19.719458963946952
  half_range_deg: 14.79903840255389
  stroke_mm: 6.807
  rotation_range_deg: 6.053
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1330.0
    max_pulse_us: 1563.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.026307804980714652
    - -0.013784253671407976
    - -0.0183587648596307
    translation_m:
    - 0.0005623650091513703
    - 0.004131870276664225
    - -0.0018027187598952943
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0018213909603519388
      - 0.0016619482951122423
      - -0.005083049285427453
      translation_m:
      - -7.128050094336645e-05
      - 0.0024535314453428244
      - -0.0011514655558126947
    lever_mm: 11.766634119894256
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.021800528088947353
      - 0.07723301303755035
      - -0.21755999463107933
      translation_m:
      - -0.0015003521680254208
      - 0.004120957573670915
      - -0.0008382125613459651
    lever_mm: 19.377791094401452
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.018116796926619324
      - -0.0028374099124017886
      - -0.0023835519144435207
      translation_m:
      - -0.0005330749928965072
      - 0.0030141880420635338
      - 0.0004292257746432685
    lever_mm: 13.414434732085917
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0015451610340528055
      - -0.0038188342057632555
      - 0.017949142784305153
      translation_m:
      - -0.0005621173486322892
      - 0.0022747579419614525
      - 0.000494804243829999
    lever_mm: 10.39357749714654
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.008221159887284678
      - -0.006144951878060083
      - 0.047839616338520345
      translation_m:
      - 7.373005577586254e-05
      - 0.00043214868066199176
      - -0.0015110946989084358
    lever_mm: 6.828505895990765
  command_limits:
  - -0.5013197047652098
  - 1.0
  transmission: rocker
  lever_mm: 19.71622870799507
  half_range_deg: 13.321612935952096
  stroke_mm: 6.82
  rotation_range_deg: 3.003
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1346.0
    max_pulse_us: 1580.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - -0.013341855117672441
    - -0.008816772320153139
    - -0.009996968822963491
    translation_m:
    - 0.0003844021594386075
    - -0.003511179437928578
    - 0.001677129797319386
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.005822761575234606
      - 0.019828496225887924
      - -0.0072876632631713725
      translation_m:
      - -0.00040017823987806826
      - -0.0025961986734659164
      - -0.0003495724508100849
    lever_mm: 11.741526633664092
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0023130552616502428
      - -0.10872598720228797
      - 0.04564870624609284
      translation_m:
      - -9.298634458797497e-05
      - -0.0014171274271128466
      - 0.00025996141384119917
    lever_mm: 6.3969710235137285
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.004570352811317786
      - 0.022395277263473155
      - 0.013570327106869742
      translation_m:
      - -0.0004734273814498261
      - -0.0009666307989612433
      - 0.0007507450738549567
    lever_mm: 5.814447241548486
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.008640907405899227
      - 0.0028331674086553484
      - -0.009168232475765183
      translation_m:
      - -8.718780746277556e-05
      - -0.0006043653184895286
      - 0.0022204098847651292
    lever_mm: 10.203283045966737
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0058357870361391015
      - 0.016762723046970875
      - -0.021161061765657938
      translation_m:
      - -3.9051023241967097e-05
      - -0.002474814713882717
      - -0.002123651629428431
    lever_mm: 14.449994354137711
  command_limits:
  - -1.0
  - 0.5332935385342128
  transmission: rocker
  lever_mm: 17.324637074630008
  half_range_deg: 13.04381678874057
  stroke_mm: 5.995
  rotation_range_deg: 1.657
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1350.0
    max_pulse_us: 1583.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.005139669315149656
    - 0.06810813441266762
    - -0.01442644616124175
    translation_m:
    - -0.0031704550147964184
    - 0.00248931912494902
    - 0.008161527957482918
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03302176454273295
      - -0.04742722829034076
      - -0.07665361592102987
      translation_m:
      - -0.00035560435998664193
      - -0.0008967809800024507
      - -0.002016663321847919
    lever_mm: 7.794689329982259
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.003422319403045375
      - 0.028031814246814845
      - 0.004276389860473216
      translation_m:
      - 0.0008916639565939345
      - -0.026777368702830328
      - 0.0026473996798769463
    lever_mm: 93.87208319045288
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.007968434805840977
      - -0.011563303424579351
      - 0.014163840256145687
      translation_m:
      - -0.0007994850226758121
      - -0.03260156594181595
      - 0.00969948747490624
    lever_mm: 118.62978814048185
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.014384983916988373
      - 0.013196473788840804
      - -0.012498311291751357
      translation_m:
      - -0.008140576526187967
      - 0.004464672609376923
      - -8.801893009250934e-05
    lever_mm: 32.37404065041225
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.011965039080475953
      - -0.019065420301177555
      - 0.004787162084094049
      translation_m:
      - 0.0010779735029085662
      - 0.0025847345631389474
      - -0.013046182387716541
    lever_mm: 46.52472429373856
  command_limits:
  - -0.20000579883633107
  - 1.0
  transmission: rocker
  lever_mm: 31.738611844865467
  half_range_deg: 16.666586127662374
  stroke_mm: 10.923
  rotation_range_deg: 4.8
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1309.0
    max_pulse_us: 1543.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.007317380501569662
    - 0.07237484400368549
    - -0.014024403583209248
    translation_m:
    - -0.003276716600943383
    - -0.0020348867597910765
    - -0.008442933112559446
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.04887172325167193
      - -0.1316075357413707
      - 5.132909426371979e-05
      translation_m:
      - -0.0006200690491147666
      - 0.0005823500972838581
      - -0.0012949913078196455
    lever_mm: 4.973857297980184
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.005200607426747588
      - -0.021320754369535913
      - -0.01185927408838365
      translation_m:
      - 2.568450571228194e-05
      - -0.027980408543878944
      - 0.002908505065021739
    lever_mm: 90.30662110745429
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.005205905074806928
      - 0.02872892019396075
      - 0.026616911753453376
      translation_m:
      - -0.0014645843739019581
      - -0.03360838902548951
      - 0.010825069885687991
    lever_mm: 113.4454127311257
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.017326364110839307
      - -0.026618292683211017
      - -0.00154694312824278
      translation_m:
      - -0.008228072899353936
      - 0.005158504374888266
      - -0.00042383683973965815
    lever_mm: 31.205189937151786
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.020555126475180804
      - 0.017467512760711065
      - -0.003227681067171124
      translation_m:
      - 0.001967487845013919
      - 0.0024776415717552643
      - -0.012938238561440737
    lever_mm: 42.75805161774783
  command_limits:
  - -1.0
  - 0.10192249536687337
  transmission: rocker
  lever_mm: 29.797949692005158
  half_range_deg: 18.15009683901699
  stroke_mm: 10.228
  rotation_range_deg: 4.677
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1293.0
    max_pulse_us: 1526.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.04314133239589342
    - -0.021293181966978082
    - -0.01564081549462577
    translation_m:
    - -0.0130388857475048
    - 0.003956825300449063
    - 0.015189172815532304
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.05416808649402889
      - 0.08252107882329465
      - 0.02788653530589515
      translation_m:
      - 9.021624327923544e-05
      - 0.005496716066350298
      - -0.003854531649908643
    lever_mm: 36.828309727553105
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.04536399844580375
      - 0.003786642318462201
      - 0.003303083616304647
      translation_m:
      - 0.003943053654442879
      - 0.010757829656457473
      - -0.0031977093811914733
    lever_mm: 65.2494352538463
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02127609808300985
      - -0.002771633594667992
      - -0.02174678285386339
      translation_m:
      - -0.004328342184102069
      - 0.0071991180189515435
      - -0.0034210716801920415
    lever_mm: 49.75097580319343
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.04336391739189246
      - 0.033613972882264455
      - 0.10662613100998763
      translation_m:
      - -0.004293220724117867
      - -0.0033148941830071802
      - -0.0014838509413897117
    lever_mm: 30.84521149044783
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.028068850651132495
      - 0.011987704743338682
      - -0.03966751233621905
      translation_m:
      - 0.005154351094216394
      - 0.0035707389054110707
      - -0.0042698300179331485
    lever_mm: 41.61129834561224
  command_limits:
  - -1.0
  - 0.9039883520767403
  transmission: rocker
  lever_mm: 111.92766574410086
  half_range_deg: 10.50426594164054
  stroke_mm: 38.852
  rotation_range_deg: 5.519
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1389.0
    max_pulse_us: 1622.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.0156367606483699
    - -0.31154241041501424
    - -0.3130282081709081
    translation_m:
    - -0.0021524545074265
    - 0.021044802914626307
    - -0.0012806079660481649
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00044035484025165336
      - 0.009898475938052159
      - 0.037043547801946915
      translation_m:
      - 0.0018896392446777358
      - 0.0005285163266135747
      - 0.004773386099106075
    lever_mm: 20.90202198637319
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.009399486906993364
      - -0.0038729098348314196
      - 0.029269319385039395
      translation_m:
      - -0.0018137700477063822
      - -0.001506488566425136
      - -0.0006753811840686546
    lever_mm: 9.933270281968213
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002809578876763986
      - 0.02115361896041716
      - -0.013640697428679047
      translation_m:
      - -0.0023491068001220516
      - 0.005215653668374355
      - -0.0007959894550532504
    lever_mm: 23.39051454849781
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0026969736547773865
      - 0.010021894246338604
      - -0.021050405495862803
      translation_m:
      - 0.0021820866595059748
      - 0.012894742574533208
      - -0.0035668759191201014
    lever_mm: 54.90139369195262
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0003379902881230226
      - 0.0009299860906069709
      - 0.015500941148834508
      translation_m:
      - 0.007031975111956387
      - -0.002734772680289605
      - 0.0033161348483646655
    lever_mm: 33.3789433511784
  command_limits:
  - -1.0
  - 0.3991108756223523
  transmission: rocker
  lever_mm: 85.83385615206403
  half_range_deg: 14.294792749076162
  stroke_mm: 29.652
  rotation_range_deg: 35.425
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
    - 0.03520014458566076
    - 0.13665614616934013
    - -0.04994220327357475
    translation_m:
    - 0.012615306751755297
    - 0.002878736318786406
    - -0.007278492720933283
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01421916138371709
      - -0.07499232597392007
      - 0.04787482978700305
      translation_m:
      - -0.0042939982241818895
      - -0.0038194005795057166
      - -0.015745190237070873
    lever_mm: 96.19139087688303
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015827516121143675
      - 0.00824850865338186
      - 0.012417739137147497
      translation_m:
      - 0.0038314243409551343
      - 0.0039049637963416567
      - -0.003189064743385833
    lever_mm: 36.340978823898325
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.03957561474531767
      - -0.034201684181706056
      - 0.004837756231889005
      translation_m:
      - -0.003748886500618818
      - 0.0034522313383000833
      - -0.0026953577543485934
    lever_mm: 33.085863544994126
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.028050064249729178
      - -0.010959626857300807
      - 0.017526583237143796
      translation_m:
      - -0.003777785221792494
      - -0.00035685937090756525
      - -0.0024898724667425033
    lever_mm: 26.046481611102017
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.05071856656406063
      - -0.011176500658836339
      - -0.09115403930115018
      translation_m:
      - 0.0048758565807414025
      - 0.002897689624637765
      - -0.0034281000632035365
    lever_mm: 38.03424737992605
  command_limits:
  - -1.0
  - 0.9930413355972403
  transmission: rocker
  lever_mm: 85.20140039626472
  half_range_deg: 10.03491480220943
  stroke_mm: 29.589
  rotation_range_deg: 17.094
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1384.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.04288986861454163
    - -0.2840851208736105
    - -0.39964589439783216
    translation_m:
    - -0.003912234384473124
    - -0.017434010709706804
    - 0.009226065189528117
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.009629145302785908
      - -0.12033195064939856
      - 0.11448716623776321
      translation_m:
      - 0.00012893701338491555
      - -0.0024508354467524377
      - 0.003832023119763236
    lever_mm: 19.070361960385718
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.01038139658452283
      - 0.012063009271180066
      - -0.018575498786660132
      translation_m:
      - -0.0019707412356249885
      - -0.0018928380279289022
      - -0.0011659479017149235
    lever_mm: 12.450249302209079
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01857076309882639
      - 0.010511341824656788
      - 0.030640198686852974
      translation_m:
      - -0.0032509585013621514
      - 0.003160536824168827
      - -0.0012380460596057147
    lever_mm: 19.696834583076125
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0023959834830412276
      - -0.00717846094508455
      - 0.012153606211747112
      translation_m:
      - 0.0027807271820714046
      - 1.7716987467935198e-05
      - -0.0003288087597460345
    lever_mm: 11.734809459024218
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.008645847889817248
      - 0.01536830838805976
      - -0.0033964865058413556
      translation_m:
      - 0.0016092064897069843
      - -0.01078722824404783
      - 0.005196628348208221
    lever_mm: 50.63012025570643
  command_limits:
  - -0.44874164886962475
  - 1.0
  transmission: rocker
  lever_mm: 84.2720615274786
  half_range_deg: 13.80508389166897
  stroke_mm: 29.133
  rotation_range_deg: 40.856
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1426.0
    max_pulse_us: 1659.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.08514629943383357
    - -0.31832211034996755
    - -0.08448633993894823
    translation_m:
    - -0.0015257233602215137
    - 0.0032661762967931603
    - 0.0060283868404469405
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.06466500361089478
      - 0.13768780739436168
      - 0.09431231426043592
      translation_m:
      - 0.0002895805568807585
      - 0.0014584646542222682
      - 0.006778339979448561
    lever_mm: 35.490341371003815
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.014446906316618872
      - 0.0015659431717194331
      - -0.024639368579906028
      translation_m:
      - -0.001248593707913979
      - -0.0017037435540534478
      - 0.0008814324373261459
    lever_mm: 11.705522636922002
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.006002618190949869
      - 0.014484345213484354
      - 0.008036914391191904
      translation_m:
      - -0.0003612305887382047
      - -0.0025794215560907305
      - 1.1745213134023714e-06
    lever_mm: 13.320511992074525
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.026891553338250686
      - -0.033505247970545035
      - -0.001203894953384891
      translation_m:
      - 0.001770248768190856
      - 0.0010432742272715758
      - -0.00032072724029378675
    lever_mm: 10.635980060224094
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.025365884420036927
      - 0.054160280474006096
      - 0.014410443532722996
      translation_m:
      - 0.002013481851488224
      - 0.004184889512873343
      - -0.0009224307612925777
    lever_mm: 24.214877528223955
  command_limits:
  - -0.9999999999999999
  - 0.7737050036897613
  transmission: rocker
  lever_mm: 35.92264024435567
  half_range_deg: 11.275832203435675
  stroke_mm: 12.459
  rotation_range_deg: 34.57
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1398.0
    max_pulse_us: 1631.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.07202445644921075
    - 0.009816571316267087
    - 0.02471260602866124
    translation_m:
    - 0.0020032195036601406
    - 0.00681651582700864
    - 0.0011826890223997854
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0008210543546839382
      - -0.011890570413349663
      - 0.0035654585443292085
      translation_m:
      - 0.0007241334076870715
      - 0.0004081692083881241
      - -0.0016618047105321123
    lever_mm: 10.215693517518769
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.12349575762829111
      - 0.14571612313505725
      - 0.13387339367104237
      translation_m:
      - 0.00018447940777601842
      - 0.005410086351460673
      - 0.008313526455870902
    lever_mm: 54.542325490476756
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.07457150673708315
      - 0.08221879817877839
      - -0.16191625940438392
      translation_m:
      - -0.0001556210353002724
      - 0.0001619598286515296
      - -0.003494247099629011
    lever_mm: 19.250669270706982
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.035175617257475006
      - 0.005557574935636279
      - 0.017433548714159138
      translation_m:
      - 0.0029335563745868216
      - 0.00958975405522459
      - -0.0020410560763985904
    lever_mm: 56.2655880002065
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.016295845384058538
      - -0.05417113983782439
      - 0.009161201206277022
      translation_m:
      - 0.00160676065295439
      - 0.003553455063060809
      - 2.958272084608839e-05
    lever_mm: 21.441527115430183
  command_limits:
  - -1.0
  - 0.9084464876370981
  transmission: rocker
  lever_mm: 39.59882564702008
  half_range_deg: 10.479727951273377
  stroke_mm: 13.746
  rotation_range_deg: 8.395
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.08783862363575923
    - 0.03854878950330732
    - 0.02099008047498012
    translation_m:
    - 0.003132751290936983
    - -0.001964249686076903
    - -0.0016623180267186352
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.007659939897386538
      - -0.008668767711878479
      - -0.001045725459029392
      translation_m:
      - 0.00015164047781704532
      - -0.00031817415559553603
      - 0.000245352506461021
    lever_mm: 2.1677553284794024
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.018381659167518938
      - 0.21122645195489742
      - -0.1161260039961452
      translation_m:
      - 0.0016818515182726885
      - 0.002650518968293517
      - 0.012853040341396931
    lever_mm: 66.78579687176125
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.07956502848007417
      - 0.06650490245516794
      - 0.14517803535195473
      translation_m:
      - -0.001511883004325917
      - -0.004316870143029127
      - -0.0007722458972051785
    lever_mm: 23.414968165499385
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.030347794729928452
      - -0.03921588925663635
      - 0.013663016950542664
      translation_m:
      - 0.003389190401095018
      - -0.005134048990901498
      - 0.002249544696743199
    lever_mm: 33.063897117549224
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.017230384015175456
      - -0.039022210737345034
      - 0.024535269218209123
      translation_m:
      - -0.0006895636075897411
      - -0.005361682190488682
      - 0.0005118904908112884
    lever_mm: 27.4093813226599
  command_limits:
  - -0.7503392737974587
  - 1.0
  transmission: rocker
  lever_mm: 20.464053560226137
  half_range_deg: 11.426356192424846
  stroke_mm: 7.096
  rotation_range_deg: 9.848
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1368.0
    max_pulse_us: 1601.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - 0.21972560723514142
    - -0.019353189138758563
    - -0.16619127151384996
    translation_m:
    - -0.010616367647130516
    - 0.0003296123897934862
    - -0.004150227828770471
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.07818325248593284
      - 0.2913343824952117
      - -0.03924969119711542
      translation_m:
      - -0.0014529514969500003
      - -0.0046429939701233425
      - -0.006402746453220724
    lever_mm: 42.43078808841043
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03129773458016726
      - 0.145407232774086
      - 0.09156152311386198
      translation_m:
      - -3.1959363029473364e-06
      - -0.008985303245682828
      - 0.005056276039887546
    lever_mm: 54.40276910414246
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008167113619619193
      - -0.04994736181422134
      - -0.011158558929602878
      translation_m:
      - -0.0024827427559519105
      - -0.015520615477413678
      - 0.00692235409584763
    lever_mm: 90.62371198058797
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.018528152506711536
      - -0.05150123628773678
      - -0.004414305060811976
      translation_m:
      - 0.0033132852108308337
      - -0.010764072781825392
      - 0.01017778192705718
    lever_mm: 80.09786425175258
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.021506657324711142
      - 0.030938562376898047
      - 0.026360698762353335
      translation_m:
      - -0.004363078239234775
      - -0.007854530101338318
      - 0.006476499338997379
    lever_mm: 58.442577195178416
  command_limits:
  - -1.0
  - 0.8307277579714927
  transmission: rocker
  lever_mm: 60.171391872811974
  half_range_deg: 10.92461722553476
  stroke_mm: 20.877
  rotation_range_deg: 28.969
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1373.0
    max_pulse_us: 1606.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.210800898505354
    - -0.015824890500906408
    - -0.14933361629263872
    translation_m:
    - -0.007277700956991039
    - 0.008674646441618554
    - -0.001306182956428008
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.052337332914852285
      - 0.09515258535796035
      - 0.18921413528662456
      translation_m:
      - -0.0040786738510138355
      - -0.0003584626060750781
      - -0.011858856745770727
    lever_mm: 68.80355805976032
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.018125668404912216
      - 0.2087537625785361
      - -0.1770344375272236
      translation_m:
      - -0.0024560384870692203
      - 0.007101888376242179
      - -0.010565607202145486
    lever_mm: 71.10471957404827
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.02967117597112607
      - -0.03370418129001994
      - -0.013354588843069094
      translation_m:
      - 0.0018339842384662826
      - 0.0079741366703509
      - -0.01014013698050456
    lever_mm: 71.4574063982387
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.022990633801747606
      - -0.02319223480759458
      - 0.016057162270572235
      translation_m:
      - -0.004094402135467178
      - 0.006851278849120392
      - -0.006405990151620318
    lever_mm: 56.12693793650416
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.02008471828229497
      - 0.03267886492478461
      - 0.01440150825108387
      translation_m:
      - -0.00011785328957190303
      - 0.002423692495732257
      - -0.004508925024783803
    lever_mm: 28.08134211368705
  command_limits:
  - -0.903637013527892
  - 1.0
  transmission: rocker
  lever_mm: 62.51038626128262
  half_range_deg: 10.506204627181127
  stroke_mm: 21.698
  rotation_range_deg: 28.23
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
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
