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
    - -29.93
    - 29.9
    y:
    - -29.87
    - 29.87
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
    - -29.9
    - 29.88
    y:
    - -29.91
    - 29.91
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
    - -6.41
    - 8.73
    z:
    - -0.6
    - 2.06
  rotation_bounds_deg:
    x:
    - -6.29
    - 3.01
    y:
    - -3.63
    - 7.49
    z:
    - -1.66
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
    - -3.1
    - 1.58
    y:
    - -6.32
    - 8.99
    z:
    - -2.35
    - 2.7
  rotation_bounds_deg:
    x:
    - -6.26
    - 2.74
    y:
    - -7.02
    - 3.21
    z:
    - -2.53
    - 1.36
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
    - -4.55
    - 3.95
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
    - -11.15
    - 3.1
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
    - -6.29
    - 22.78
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
    - -1.03
    - 2.35
    y:
    - -11.21
    - 2.84
    z:
    - -1.95
    - 7.87
  rotation_bounds_deg:
    x:
    - -6.28
    - 25.85
    y:
    - -13.43
    - 4.21
    z:
    - -22.84
    - 7.19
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
    - 0.93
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
    - -0.13
    - 0.55
    y:
    - -0.69
    - 3.09
    z:
    - -0.79
    - 3.57
  rotation_bounds_deg:
    x:
    - -0.85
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
    - 0.64
    y:
    - -0.26
    - 3.93
    z:
    - -1.57
    - 0.11
  rotation_bounds_deg:
    x:
    - -0.21
    - 0.02
    y:
    - -0.01
    - 0.07
    z:
    - -0.01
    - 0.12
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
    - -0.64
    - 0.05
    y:
    - -0.26
    - 3.92
    z:
    - -1.57
    - 0.11
  rotation_bounds_deg:
    x:
    - -0.19
    - 0.02
    y:
    - -0.07
    - 0.01
    z:
    - -0.13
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
    - -8.73
    - 4.4
    y:
    - -32.75
    - 43.82
    z:
    - -6.4
    - 11.7
  rotation_bounds_deg:
    x:
    - -1.97
    - 2.59
    y:
    - -2.05
    - 4.87
    z:
    - -11.24
    - 8.14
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
    - -1.68
    - 4.97
    y:
    - -25.35
    - 27.36
    z:
    - -5.81
    - 13.26
  rotation_bounds_deg:
    x:
    - -1.54
    - 1.69
    y:
    - -3.87
    - 0.89
    z:
    - -3.85
    - 4.55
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
    - -49.18
    - 60.64
    y:
    - -49.28
    - 25.79
    z:
    - -84.99
    - 83.69
  rotation_bounds_deg:
    x:
    - -36.86
    - 41.37
    y:
    - -90.0
    - 89.32
    z:
    - -49.13
    - 52.68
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
    - -47.47
    - 34.11
    y:
    - -46.04
    - 30.43
    z:
    - -37.36
    - 41.61
  rotation_bounds_deg:
    x:
    - -35.09
    - 38.1
    y:
    - -77.07
    - 68.71
    z:
    - -65.33
    - 59.53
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
    - -45.92
    - 36.52
    y:
    - -62.87
    - 73.05
    z:
    - -31.62
    - 36.86
  rotation_bounds_deg:
    x:
    - -12.72
    - 15.23
    y:
    - -9.74
    - 11.53
    z:
    - -11.19
    - 9.23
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
    - -37.99
    - 42.97
    y:
    - -54.04
    - 63.57
    z:
    - -28.86
    - 35.8
  rotation_bounds_deg:
    x:
    - -15.15
    - 15.32
    y:
    - -19.06
    - 17.01
    z:
    - -9.32
    - 9.21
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
    - -40.46
    - 47.58
    y:
    - -41.11
    - 44.54
    z:
    - -33.07
    - 37.61
  rotation_bounds_deg:
    x:
    - -16.82
    - 16.94
    y:
    - -17.6
    - 16.91
    z:
    - -21.33
    - 21.58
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
    - -51.76
    - 45.03
    y:
    - -32.61
    - 41.75
    z:
    - -30.96
    - 34.46
  rotation_bounds_deg:
    x:
    - -13.53
    - 14.03
    y:
    - -17.19
    - 18.94
    z:
    - -24.4
    - 20.43
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.2967756753670463
    - 0.0011524081213160424
    - 0.0001240375483430002
    translation_m:
    - -6.768895599023775e-06
    - 0.00045774784530520896
    - -0.007333081366271972
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.025406042031399217
      - -0.06176567191494997
      - 0.0068625267561915025
      translation_m:
      - 0.006172111684733382
      - -0.005117017522612057
      - 0.0019802257818224184
    lever_mm: 27.294034849156116
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.010724437752794832
      - -0.009526076672038832
      - -0.03505368620616391
      translation_m:
      - -0.009568549649448064
      - -0.002868770704241772
      - -0.008162822093200912
    lever_mm: 42.63597081973166
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0012314671206045695
      - 0.03913145876076908
      - 0.037130109989750755
      translation_m:
      - -0.0006796059274323743
      - 0.016655858757832674
      - -0.0015826767940970083
    lever_mm: 55.3416430908551
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.006637326981436064
      - -0.04627380859920632
      - -0.03459932852344364
      translation_m:
      - 0.005565259348938291
      - 0.018080203965709737
      - -0.007758624895017517
    lever_mm: 67.57648209519367
  command_limits:
  - -0.1355902678418293
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.61198608896999
  stroke_mm: 8.344
  rotation_range_deg: 19.31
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
    - 9.670039949681216e-05
    - 0.08630397434118633
    - -0.00026948302599658823
    translation_m:
    - -0.00014133406869897282
    - 1.569922109690654e-05
    - -5.107313153166639e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.001471513927359361
      - 0.0010236779933841054
      - 0.016558706329498837
      translation_m:
      - 0.0004664631598527626
      - -0.003790489829361729
      - 0.0005849418384138263
    lever_mm: 22.24357147202197
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.028311128253888856
      - 0.3642283556145944
      - -0.019939952377873663
      translation_m:
      - 0.006363529552819801
      - 0.0029996791366463296
      - 0.018455356423464013
    lever_mm: 113.70880189878754
  command_limits:
  - -1.0
  - 0.9994434793955875
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002783377525533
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
    - -0.0468020235494616
    - 0.0008800379938092125
    - -4.31452927606559e-05
    translation_m:
    - 3.2959684090666627e-06
    - 0.0013007216789785987
    - -0.007372785528669423
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004187776544434466
      - 0.016988179600584744
      - 0.05506947866379569
      translation_m:
      - 0.0015355339867895359
      - 0.0037441139729161945
      - -0.001999584773157527
    lever_mm: 13.243762302889156
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.05726297886957343
      - -0.07342385203243279
      - -0.09126505874663861
      translation_m:
      - -0.001633439426734177
      - -0.0009331805610209686
      - -0.00175992808948766
    lever_mm: 7.558399041888261
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.007276499990567856
      - 0.016120098233294713
      - 0.05020090600340178
      translation_m:
      - 0.0018919522994395377
      - -0.0033252360291915997
      - 0.001121344600771492
    lever_mm: 11.69727667455942
  command_limits:
  - -1.0
  - 0.0036520597907270013
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.92722458435469
  stroke_mm: 7.514
  rotation_range_deg: 2.692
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
    - -0.4763112200642914
    - 0.046570113957049304
    - 0.0001169873560710849
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9991199166448823
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.004402353994825
  stroke_mm: 0.0
  rotation_range_deg: 54.817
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
    - 0.04593112500769547
    - 0.4746783085156081
    - -9.727932194414595e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.999995636877109
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000021815662047
  stroke_mm: 0.0
  rotation_range_deg: 54.648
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
    - -0.47562459496914644
    - -0.04690050861224026
    - -9.93021805127301e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9991560438979219
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00422156191686
  stroke_mm: 0.0
  rotation_range_deg: 54.744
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
    - -0.046178090182835106
    - 0.4751191208389182
    - 6.441259665828085e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999806734659032
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00009663360428
  stroke_mm: 0.0
  rotation_range_deg: 54.701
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
    - 0.02535139586596348
    - -0.03181982970659192
    - 0.044735280712187686
    translation_m:
    - 0.0006385247871592863
    - 0.008174736572225689
    - 8.451670075893737e-05
  couplings: []
  command_limits:
  - -0.5276313709372615
  - 1.0
  transmission: rocker
  lever_mm: 36.20051468903277
  half_range_deg: 13.092163712067014
  stroke_mm: 12.527
  rotation_range_deg: 5.293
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
    - -0.02416464757863091
    - -0.029561700693988918
    - 0.04284111469057665
    translation_m:
    - 0.0005935617118057636
    - -0.008139656738089413
    - -3.5445354282763896e-05
  couplings: []
  command_limits:
  - -1.0
  - 0.5332064513418303
  transmission: rocker
  lever_mm: 36.15875571081138
  half_range_deg: 13.04455768660275
  stroke_mm: 12.513
  rotation_range_deg: 5.041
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
    - -0.02077893236910438
    - -0.05883599555765525
    - 0.003157288357856776
    translation_m:
    - 0.001043382241872416
    - 0.0032998511418855705
    - 0.004661968204156824
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0016642599466275651
      - 0.022306515841874555
      - -0.015034450675547487
      translation_m:
      - 0.0008880877665512089
      - 0.0002460082707184325
      - -0.0003098206015776439
    lever_mm: 5.235790360755731
  command_limits:
  - -0.8689507458690467
  - 1.0
  transmission: rocker
  lever_mm: 31.268578526698658
  half_range_deg: 10.701191587957105
  stroke_mm: 10.851
  rotation_range_deg: 6.69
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
    - -0.018609719139424725
    - 0.04624245622769478
    - -0.00802907676435092
    translation_m:
    - -0.001026068782313354
    - 0.0032991512210127066
    - 0.004737777826414323
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0005433706542423268
      - -0.020414761789716847
      - 0.01739485626823057
      translation_m:
      - -0.0008969128061564126
      - 0.00024823670368192906
      - -0.00030571158255989536
    lever_mm: 5.265539961695048
  command_limits:
  - -0.8654463939669901
  - 1.0
  transmission: rocker
  lever_mm: 31.520236393296944
  half_range_deg: 10.721294412255252
  stroke_mm: 10.939
  rotation_range_deg: 5.396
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
    - -0.3499725800811562
    - -0.228977859100953
    - -0.3934358438385813
    translation_m:
    - 0.0021147670682788
    - 0.011022796280320544
    - -0.007271381630677518
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.09514871024270616
      - -0.11257444070624302
      - 0.005067883653610227
      translation_m:
      - -0.002051601847883412
      - 0.0020759035681227715
      - -0.001947643064472617
    lever_mm: 12.72011635334814
  command_limits:
  - -1.0
  - 0.24902240472101897
  transmission: rocker
  lever_mm: 48.48106839364039
  half_range_deg: 16.012523013522074
  stroke_mm: 16.704
  rotation_range_deg: 41.092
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
    - -0.3475067603039905
    - 0.23068841009166602
    - 0.3924498928763688
    translation_m:
    - -0.0022454503888459693
    - 0.011188987383224332
    - -0.0073859191218063214
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08310721306672424
      - 0.09894956408038016
      - -0.0005874359636133929
      translation_m:
      - 0.002356999548475936
      - 0.0018945212657827245
      - -0.002273728659824875
    lever_mm: 13.716118150542973
  command_limits:
  - -1.0
  - 0.24905815183638663
  transmission: rocker
  lever_mm: 49.280961824465564
  half_range_deg: 16.012064747022112
  stroke_mm: 16.979
  rotation_range_deg: 40.986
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
    - -0.004432865061431697
    - -0.01609352660921031
    - 0.013643188065621193
    translation_m:
    - 5.508519032364454e-05
    - -0.00031230813016078717
    - -0.00036499963785384626
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0034371958655113914
      - 0.003425426348377775
      - 0.00016805184919688296
      translation_m:
      - 6.676128498792716e-05
      - -3.383242197120377e-05
      - 6.76999585706227e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.008861993256397704
      - 0.007139857527998361
      - 0.011804583025770268
      translation_m:
      - -6.501888843032844e-05
      - -0.0003548117583928835
      - 0.00022249398621460782
    lever_mm: 1.6563053203629887
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008933447923585839
      - 0.005069675877957999
      - 0.023960472126653625
      translation_m:
      - 0.0009529887138670156
      - -0.005536441963666751
      - 0.001241871983030767
    lever_mm: 22.48491953780423
  command_limits:
  - -1.0
  - 0.3489943822590095
  transmission: rocker
  lever_mm: 1.8896361562748751
  half_range_deg: 14.825858627007952
  stroke_mm: 0.652
  rotation_range_deg: 1.666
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
    - -0.014832699216250102
    - 0.013863136679015838
    - 0.015612301612166016
    translation_m:
    - 0.0005432026400504232
    - 0.0030827446411979885
    - 0.003566656902900736
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.01325970719585143
      - -0.007708440682230134
      - -0.0010257386924210268
      translation_m:
      - 0.0006710263074149661
      - 0.0003700352403135985
      - -0.0017563735033330745
    lever_mm: 6.7960532209548745
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.10362664100462368
      - 0.0160036359859587
      - 0.027740794605481293
      translation_m:
      - -0.0004705396057622088
      - 5.199788214032931e-05
      - 0.0004840572894862452
    lever_mm: 2.4012398829742487
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0031741608734213605
      - 0.002522145052558719
      - 0.008463044388954484
      translation_m:
      - 0.0006238837921663933
      - 0.002776931626281883
      - -0.0007402910317908266
    lever_mm: 10.429791956195137
  command_limits:
  - -0.22117957958004203
  - 1.0
  transmission: rocker
  lever_mm: 16.829883585353944
  half_range_deg: 16.37760762989331
  stroke_mm: 5.795
  rotation_range_deg: 1.792
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1454.0
    max_pulse_us: 1687.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.0036367849108684546
    - -0.0011159085037494945
    - -0.0019456983797496838
    translation_m:
    - -0.0006358572553598898
    - -0.003920899351883678
    - 0.0015637677466469567
  couplings: []
  command_limits:
  - -1.0
  - 0.06491544913173435
  transmission: rocker
  lever_mm: 13.259417998827347
  half_range_deg: 18.780833742534917
  stroke_mm: 4.546
  rotation_range_deg: 0.261
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1481.0
    max_pulse_us: 1714.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.003278596121188862
    - 0.0010986232218741095
    - 0.0022004117314364975
    translation_m:
    - 0.0006354301893383238
    - -0.003919683330957549
    - 0.0015634043463615941
  couplings: []
  command_limits:
  - -1.0
  - 0.06481594631115155
  transmission: rocker
  lever_mm: 13.254143901782104
  half_range_deg: 18.78258873684802
  stroke_mm: 4.544
  rotation_range_deg: 0.25
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1286.0
    max_pulse_us: 1519.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - 0.018429804854055102
    - 0.04359148532594846
    - -0.0669206637075023
    translation_m:
    - -0.0050933843477168825
    - 0.016936905519273564
    - 0.0027860363539773357
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.020180409197138195
      - -0.05675445623559232
      - -0.04649583934464693
      translation_m:
      - -0.0005787429699088076
      - -0.01558040456879161
      - 0.010230161715909373
    lever_mm: 58.410825339574004
  command_limits:
  - -0.0742456700967131
  - 1.0
  transmission: rocker
  lever_mm: 56.081915682618565
  half_range_deg: 18.617715255207333
  stroke_mm: 19.234
  rotation_range_deg: 5.045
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
    - -0.018770765793506176
    - 0.0020687347482657853
    - -0.057174145877644265
    translation_m:
    - -0.003763292505279996
    - -0.017804958447073988
    - 0.002022996202538806
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01912577251071021
      - -0.02146275588558381
      - -0.04905199764736926
      translation_m:
      - -0.0016748478618582399
      - 0.013249617028521427
      - -0.005005727858123765
    lever_mm: 44.24595703987706
  command_limits:
  - -1.0
  - 0.06356657768785491
  transmission: rocker
  lever_mm: 56.80422194983573
  half_range_deg: 18.80465259023002
  stroke_mm: 19.474
  rotation_range_deg: 3.669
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
    - 0.03272493624334732
    - 0.1676953568254653
    - -0.06959097843879816
    translation_m:
    - -0.013658599471698044
    - 0.002725306795325886
    - 0.016075009543667963
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.002140871823366379
      - 0.0067444570822601585
      - 0.0376863395904004
      translation_m:
      - 0.0007460819845276285
      - -0.007925123091725475
      - 0.0016657803555241671
    lever_mm: 40.59948150186404
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.07545567821397915
      - -0.03637393343657944
      - 0.09798556161752225
      translation_m:
      - 0.002860500863838085
      - -0.002751696227440551
      - 0.0013476660689558438
    lever_mm: 20.92587481789373
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.048741322610514226
      - -0.020200308858763127
      - -0.026819845263790856
      translation_m:
      - 0.0077771030318593126
      - -0.008596196127710643
      - -0.005187956922903693
    lever_mm: 63.401431163365864
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.050846217468398895
      - 0.037584236961390224
      - -0.014572153595462975
      translation_m:
      - -0.008342339461878312
      - -0.008703440626690895
      - -0.005383611710745919
    lever_mm: 65.91357239258836
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.038077248438171125
      - 0.045683464115206324
      - 0.1029547551852464
      translation_m:
      - -0.01012521980724861
      - -0.00010956079559354226
      - -0.004648849059723894
    lever_mm: 55.62297343256847
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0074522652945163675
      - -0.03576979472173703
      - -0.03066996736938583
      translation_m:
      - 0.011611230941357922
      - -0.0031592738097587923
      - -0.0050451552681192325
    lever_mm: 65.13911468002368
  command_limits:
  - -1.0
  - 0.7308158112007966
  transmission: rocker
  lever_mm: 106.18136880459095
  half_range_deg: 11.555244567661132
  stroke_mm: 36.814
  rotation_range_deg: 18.295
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
    - 0.017257477028725075
    - -0.09815850349394287
    - -0.1553626336211861
    translation_m:
    - -0.005339103979939747
    - 0.02262544029189121
    - 0.0015131897892547898
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.00869972033640343
      - 0.0074842406147647205
      - 0.01759743570615195
      translation_m:
      - 0.0007268083350632141
      - -0.0031071039012157474
      - 0.0009677994334773326
    lever_mm: 13.542275017889546
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.05410990413827456
      - -0.0196486341621188
      - -0.08701152807164561
      translation_m:
      - -0.00159993457003563
      - 0.0020083777891094098
      - 0.000921622019843324
    lever_mm: 11.079652048914564
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.004201009264184589
      - -0.03635965024868642
      - 0.013043753786083672
      translation_m:
      - 0.0019157137305134088
      - -0.006856777675069816
      - -0.004598390727594123
    lever_mm: 34.42022900673405
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0026697819854057336
      - 0.02889151930281457
      - -0.005633499966109743
      translation_m:
      - -0.0060734038773081886
      - -0.0008227035941469307
      - -0.003118695233555145
    lever_mm: 27.92805861001607
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004463052762869651
      - 0.045208629523165754
      - 0.013296631250838834
      translation_m:
      - -0.002014078575282086
      - 0.017841373454678698
      - -0.008563753552408486
    lever_mm: 80.7880453898854
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0009769288158665887
      - -0.021167823425185948
      - 0.0218081225005005
      translation_m:
      - 0.006151782804112422
      - 0.0005094663482240041
      - -0.003235328618931033
    lever_mm: 28.304088770770893
  command_limits:
  - -1.0
  - 0.4030626442054705
  transmission: rocker
  lever_mm: 94.61098866775468
  half_range_deg: 14.254531030811988
  stroke_mm: 32.686
  rotation_range_deg: 14.838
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
    - 0.09905312554900285
    - 0.1282671330892531
    - 0.11492712737598373
    translation_m:
    - 0.018437596344903252
    - -0.005925446926664484
    - -0.004874486572908149
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.000461609677704167
      - 0.004357547707092809
      - -0.001884902009086387
      translation_m:
      - 0.0001734538772688079
      - 0.0005812287843955926
      - -0.0006501676013342628
    lever_mm: 4.814149867165833
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.1263101320674819
      - -0.23627695831267623
      - -0.13795233864692114
      translation_m:
      - -0.01073952093022459
      - -8.3332841006815e-05
      - -0.011930358942300011
    lever_mm: 86.91027104547678
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.036190577399546266
      - 0.019959735449754858
      - 0.011754120276909407
      translation_m:
      - 0.007945528780754479
      - -0.01251631422502207
      - -0.002751020311047657
    lever_mm: 81.6370811126133
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.050051529505696135
      - -0.04566344639409433
      - 0.016613747584849525
      translation_m:
      - -0.005910014100511023
      - -0.009783053316043913
      - -0.002756262007099647
    lever_mm: 63.65596894229172
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.014914578773037267
      - 0.020434167241884717
      - 0.06070200851040842
      translation_m:
      - -0.011074715991154126
      - 0.0013712594106708171
      - -0.006007849569315969
    lever_mm: 68.61796158806911
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.05635741910373905
      - 0.005985053798784729
      - -0.10626821596620475
      translation_m:
      - 0.011659617802149103
      - -0.005572612287534064
      - -0.003710833251537137
    lever_mm: 72.79424151961767
  command_limits:
  - -1.0
  - 0.879054117491852
  transmission: rocker
  lever_mm: 108.12328442226797
  half_range_deg: 10.643653002764953
  stroke_mm: 37.525
  rotation_range_deg: 21.39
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
    - 0.040523761993544224
    - 0.1811892052053126
    - 0.41868054575094704
    translation_m:
    - 0.003682271727746788
    - 0.025095975229039943
    - -0.009515881161466214
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0024907474114869346
      - -0.0017144711374136833
      - 0.007585467931501998
      translation_m:
      - 0.00023699993952872028
      - 0.00366157968041928
      - -0.0006474902613222875
    lever_mm: 14.800058253624655
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.02402134639968087
      - 0.009287592126095104
      - -0.10978336314965596
      translation_m:
      - 0.0017505417975465583
      - 0.0006805498655386267
      - 0.0007759608783466145
    lever_mm: 8.072080901943323
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.006780386015409728
      - 0.008302559294486582
      - 0.0255385818563436
      translation_m:
      - 0.002706776756167377
      - 0.0003348588761270261
      - 0.0020488774268144026
    lever_mm: 13.550106524699508
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.008903437850942584
      - -0.008023762935600604
      - -0.015906861788875418
      translation_m:
      - 0.0037302524705455716
      - -0.006208420499438184
      - -0.00012827631794584332
    lever_mm: 28.77448603548785
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0034212080066338057
      - -0.007299624228694462
      - -0.025593658760923246
      translation_m:
      - -0.0022550431841974086
      - -0.002718749680204125
      - 0.003338124033107093
    lever_mm: 19.304888982528112
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.011513046961256872
      - -0.017411163382088996
      - -0.020910429655112382
      translation_m:
      - -0.00024358506590709114
      - 0.017933056275862006
      - -0.008165879864495
    lever_mm: 78.27658467722134
  command_limits:
  - -1.0
  - 0.3716323642018654
  transmission: rocker
  lever_mm: 107.60995522778865
  half_range_deg: 14.58116658805855
  stroke_mm: 37.159
  rotation_range_deg: 35.994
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
    - -0.054573143769784595
    - -0.3284804123510776
    - 0.10044771069433389
    translation_m:
    - -0.0034608809129410803
    - 0.0024331296386258853
    - 0.009019686079686564
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010100639256367143
      - -0.0016779861815488803
      - 0.0030217902165472466
      translation_m:
      - 0.00022168468678098426
      - -0.00048641546663397514
      - -4.553410292269317e-05
    lever_mm: 2.36210602408512
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.09269649135706247
      - 0.132992674486898
      - -0.10121470477674614
      translation_m:
      - 0.0031019588628203505
      - 0.00043858063338143003
      - 0.0059658191948184
    lever_mm: 29.668463248545898
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.010115863609620194
      - 0.04294597636011759
      - -0.01423279508406153
      translation_m:
      - -0.005343454858722366
      - 0.0035364949888631583
      - 0.004756417325343706
    lever_mm: 35.1359690342918
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.024988700085241827
      - -0.003891475801792741
      - -0.0041182398713095585
      translation_m:
      - 0.0017602718169459155
      - 0.00243772557066289
      - 0.004887678443914384
    lever_mm: 25.266188935097905
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.058376218608892284
      - -0.05557701653604108
      - 0.008579308359470976
      translation_m:
      - 0.003946256339443827
      - -0.001805607398353841
      - 0.0031768289201942563
    lever_mm: 23.67993460495488
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.007667904360365836
      - 0.11438640020323176
      - -0.004734824151083597
      translation_m:
      - 0.0007862657509077465
      - 0.00044040671060158995
      - 0.0022794444191242356
    lever_mm: 10.792130326204198
  command_limits:
  - -0.5234972607758497
  - 1.0
  transmission: rocker
  lever_mm: 43.864346417178766
  half_range_deg: 13.127690160607763
  stroke_mm: 15.178
  rotation_range_deg: 30.36
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1349.0
    max_pulse_us: 1582.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.08638456033518925
    - -0.009810772701692992
    - 0.042272740452763205
    translation_m:
    - 0.005826710771920308
    - -0.006271953746033713
    - 0.00047213319205728133
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.002405212750594292
      - 0.0002119736178291338
      - 0.002919161050578845
      translation_m:
      - -6.419422904404289e-05
      - 0.0005021885240531479
      - -0.00011245159142975383
    lever_mm: 2.718557935815491
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.21592781159211907
      - 0.39771093953982833
      - 0.13648424384683147
      translation_m:
      - 0.00013285865826612842
      - 0.00313835471162664
      - 0.013562966324353607
    lever_mm: 72.97859178197156
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04634768257945139
      - 0.10909746612952166
      - -0.09803178417258689
      translation_m:
      - 0.0005183719764202025
      - -0.0005403827628253517
      - -0.005138934969702028
    lever_mm: 27.222658536698052
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.055202215183391586
      - -0.02852407832673657
      - 0.06318295778711877
      translation_m:
      - 0.003283645309001917
      - -0.004248861672483618
      - -0.002139173975485264
    lever_mm: 30.299903056849892
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.014485942881926834
      - -0.09716781299503643
      - 0.015822559381425964
      translation_m:
      - -0.0031493785040085727
      - 0.004234909566114059
      - 0.0003517033352625517
    lever_mm: 27.72640972977311
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.06892695904804749
      - 0.009727159932431827
      - -0.023974152265919875
      translation_m:
      - 0.0003921840013941731
      - 0.0006072446696641951
      - -0.0033502129820491013
    lever_mm: 17.96590037627304
  command_limits:
  - -1.0
  - 0.8185800223827775
  transmission: rocker
  lever_mm: 44.94391251462061
  half_range_deg: 10.997591392098977
  stroke_mm: 15.592
  rotation_range_deg: 10.073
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
    - 0.06329164286041312
    - 0.016481811202275196
    - 0.02026935129270345
    translation_m:
    - 0.006343197308678962
    - 0.009044334204743102
    - 0.002448199199857138
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.000519485251481032
      - -0.002807293470611645
      - -0.005625889746574895
      translation_m:
      - -0.0003059440139643934
      - -0.00316935308485667
      - 0.0010107517988061157
    lever_mm: 18.784619675102324
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07861918782122353
      - 0.10238065056791465
      - -0.17981350224578124
      translation_m:
      - 0.006904802957393999
      - -0.0006205323324598022
      - 0.00835992088749906
    lever_mm: 61.068638024688205
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.1597301779777426
      - 0.11236338735863251
      - 0.21998907198371453
      translation_m:
      - -0.004518612673035241
      - 0.002617099635509653
      - -0.0017427041530319613
    lever_mm: 30.95426785646011
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06218496892759249
      - -0.012300618024567549
      - 0.04535226048668263
      translation_m:
      - -0.0019201977434743045
      - 0.009661165883608281
      - 0.004532577083079749
    lever_mm: 60.97015966614772
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.07250735468105622
      - 0.027083773894451265
      - -0.0079938711205303
      translation_m:
      - 0.005298858886304772
      - -0.004257629997630561
      - 0.006331299773000607
    lever_mm: 52.23382817483338
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.023273678142304553
      - -0.07985226486875127
      - 0.03354696437558446
      translation_m:
      - -0.00414701094167371
      - -0.0013500300409806396
      - 0.0008780171907116394
    lever_mm: 25.015312416994767
  command_limits:
  - -0.9523650059681328
  - 1.0
  transmission: rocker
  lever_mm: 63.624660306791895
  half_range_deg: 10.243986108572184
  stroke_mm: 22.091
  rotation_range_deg: 7.659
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
    - -0.1031323501186531
    - 0.02124304844636564
    - 0.10438820356919541
    translation_m:
    - 0.002173134314431141
    - 0.005526224532138317
    - -0.0017719314394883164
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.001266613020195934
      - 0.008939500570706114
      - 0.02571956925027303
      translation_m:
      - 0.00046341983467379543
      - -0.00500639444367952
      - 0.0012701829195324796
    lever_mm: 28.329694206247204
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.08947057180182956
      - -0.0022078081317946393
      - -0.03838247033399747
      translation_m:
      - -0.0008654149549422511
      - 0.005687839793215069
      - 0.009755895981663792
    lever_mm: 61.87361703628123
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04317703363634632
      - -0.25481978496313207
      - 0.01574987745420147
      translation_m:
      - 0.0036882078048477776
      - -0.00326092387511549
      - 0.0017675053627979433
    lever_mm: 28.575384728699394
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0038843801139929373
      - 0.022241346173723003
      - 0.004638401251012139
      translation_m:
      - 0.007414236424388031
      - -0.013756105594436177
      - -0.007808183313796148
    lever_mm: 95.43325147552616
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019594124681091053
      - 0.10076376535814956
      - 0.030684967257668234
      translation_m:
      - -0.0074061776843841656
      - -0.011882436343936017
      - -0.01096337426039867
    lever_mm: 97.1487929834508
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0014777156694544807
      - -0.0398316573177634
      - -0.032286596275716714
      translation_m:
      - 0.011300456965413928
      - -0.0023546251788188984
      - -0.006384029586941375
    lever_mm: 72.06171832060028
  command_limits:
  - -1.0
  - 0.8961867965348558
  transmission: rocker
  lever_mm: 33.853459582434596
  half_range_deg: 10.547484054075555
  stroke_mm: 11.75
  rotation_range_deg: 16.109
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1377.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.07867175497536624
    - -0.006257109451199031
    - 0.11036295716487037
    translation_m:
    - 0.0033438765499714915
    - 0.0001890536210133036
    - -0.0003517877954154988
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002909137240634051
      - -0.0004274185271462929
      - -0.00018313779370546712
      translation_m:
      - 3.9273736825657984e-06
      - -0.000725947452725308
      - 0.0005073430519108676
    lever_mm: 4.696880207338399
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.03657957788425659
      - -0.1627848139298327
      - 0.054002048678775616
      translation_m:
      - 0.008006463118682881
      - -0.0019403777675216808
      - 0.002994360406252676
    lever_mm: 46.48534673453744
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.1076503578586978
      - -0.25992576376967486
      - -0.09514079072559255
      translation_m:
      - 7.935364128917248e-05
      - 0.0017104408320859218
      - 0.006657014280681872
    lever_mm: 36.45254708119641
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.010141763476536779
      - 0.047097321564784383
      - 0.02091401976348263
      translation_m:
      - -0.006032911736652663
      - 0.013963279548263565
      - 0.007229669112678759
    lever_mm: 89.31389395589908
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01873265606831915
      - 0.07927474045020381
      - 0.009863997223658168
      translation_m:
      - 0.003632953235268776
      - 0.012419545433203207
      - 0.0047307087215383405
    lever_mm: 73.06541071185563
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.016547131664507525
      - -0.0066413568108745005
      - -0.05720184287090203
      translation_m:
      - 0.009131875002096746
      - -0.0032363808351634233
      - 0.006382198468992347
    lever_mm: 61.52565649028529
  command_limits:
  - -1.0
  - 0.8400802915579102
  transmission: rocker
  lever_mm: 17.859246737664115
  half_range_deg: 10.869090925954612
  stroke_mm: 6.197
  rotation_range_deg: 14.304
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
