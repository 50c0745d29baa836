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
    - -1.36
    - 0.47
    z:
    - -7.31
    - 8.34
  rotation_bounds_deg:
    x:
    - -2.32
    - 19.72
    y:
    - -5.01
    - 4.95
    z:
    - -0.02
    - 0.03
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
    - -31.85
    - 31.84
    y:
    - -31.7
    - 31.71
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
    - -31.85
    - 31.84
    y:
    - -31.71
    - 31.71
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
    - -1.06
    - 2.77
    y:
    - -4.42
    - 8.29
    z:
    - -0.76
    - 1.2
  rotation_bounds_deg:
    x:
    - -5.11
    - 3.04
    y:
    - -3.91
    - 6.93
    z:
    - -1.44
    - 2.54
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
    - -2.75
    - 1.06
    y:
    - -4.4
    - 8.3
    z:
    - -0.75
    - 1.17
  rotation_bounds_deg:
    x:
    - -4.96
    - 2.98
    y:
    - -6.82
    - 3.87
    z:
    - -2.55
    - 1.49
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
    - -1.55
    - 1.94
    y:
    - -3.28
    - 3.91
    z:
    - -4.34
    - 5.36
  rotation_bounds_deg:
    x:
    - -1.58
    - 1.37
    y:
    - -4.13
    - 3.3
    z:
    - -2.35
    - 2.15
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
    - -1.94
    - 1.55
    y:
    - -3.27
    - 3.91
    z:
    - -4.34
    - 5.36
  rotation_bounds_deg:
    x:
    - -1.59
    - 1.37
    y:
    - -3.31
    - 4.15
    z:
    - -2.15
    - 2.35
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
    - -1.77
    - 0.45
    y:
    - -13.15
    - 3.3
    z:
    - -2.34
    - 9.3
  rotation_bounds_deg:
    x:
    - -5.75
    - 22.91
    y:
    - -3.69
    - 14.69
    z:
    - -6.06
    - 24.11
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
    - -0.44
    - 1.74
    y:
    - -13.14
    - 3.3
    z:
    - -2.34
    - 9.31
  rotation_bounds_deg:
    x:
    - -5.78
    - 22.98
    y:
    - -14.58
    - 3.67
    z:
    - -23.96
    - 6.02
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
    - -0.77
    - 0.22
    y:
    - -1.14
    - 3.76
    z:
    - -1.46
    - 4.58
  rotation_bounds_deg:
    x:
    - -0.69
    - 2.31
    y:
    - -1.77
    - 0.76
    z:
    - -0.63
    - 0.42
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
    - -0.21
    - 0.77
    y:
    - -1.12
    - 3.76
    z:
    - -1.43
    - 4.58
  rotation_bounds_deg:
    x:
    - -0.73
    - 2.37
    y:
    - -0.78
    - 1.82
    z:
    - -0.44
    - 0.66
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
    - -0.05
    - 0.68
    y:
    - -0.27
    - 4.2
    z:
    - -1.68
    - 0.11
  rotation_bounds_deg:
    x:
    - -0.29
    - 0.02
    y:
    - -0.01
    - 0.05
    z:
    - -0.01
    - 0.06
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
    - -0.68
    - 0.05
    y:
    - -0.27
    - 4.2
    z:
    - -1.68
    - 0.11
  rotation_bounds_deg:
    x:
    - -0.29
    - 0.02
    y:
    - -0.05
    - 0.01
    z:
    - -0.06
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
    - -4.17
    - 0.64
    y:
    - -2.24
    - 9.31
    z:
    - -3.3
    - 9.08
  rotation_bounds_deg:
    x:
    - -2.01
    - 1.83
    y:
    - -2.09
    - 4.82
    z:
    - -2.34
    - 0.8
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
    - -0.48
    - 4.06
    y:
    - -1.56
    - 8.78
    z:
    - -3.07
    - 8.91
  rotation_bounds_deg:
    x:
    - -0.79
    - 0.66
    y:
    - -3.73
    - 1.0
    z:
    - -0.42
    - 2.02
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
    - -37.29
    - 39.33
    y:
    - -57.84
    - 41.24
    z:
    - -70.65
    - 74.13
  rotation_bounds_deg:
    x:
    - -48.27
    - 50.46
    y:
    - -90.0
    - 89.04
    z:
    - -77.14
    - 90.0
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
    - -32.34
    - 25.45
    y:
    - -49.94
    - 34.56
    z:
    - -45.23
    - 42.02
  rotation_bounds_deg:
    x:
    - -46.8
    - 48.26
    y:
    - -78.91
    - 73.26
    z:
    - -73.65
    - 56.18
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
    - -16.98
    - 19.29
    y:
    - -63.59
    - 73.39
    z:
    - -33.34
    - 28.64
  rotation_bounds_deg:
    x:
    - -15.61
    - 17.46
    y:
    - -11.25
    - 12.4
    z:
    - -10.95
    - 9.01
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
    - -37.45
    - 32.68
    y:
    - -53.33
    - 62.06
    z:
    - -29.47
    - 24.88
  rotation_bounds_deg:
    x:
    - -16.57
    - 19.75
    y:
    - -16.41
    - 17.7
    z:
    - -7.66
    - 9.71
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
    - -26.11
    - 27.23
    y:
    - -31.77
    - 40.39
    z:
    - -23.36
    - 20.46
  rotation_bounds_deg:
    x:
    - -16.32
    - 17.28
    y:
    - -15.59
    - 16.22
    z:
    - -22.57
    - 25.07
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
    - -33.27
    - 39.25
    y:
    - -43.06
    - 54.25
    z:
    - -45.75
    - 37.08
  rotation_bounds_deg:
    x:
    - -16.52
    - 17.71
    y:
    - -15.97
    - 15.2
    z:
    - -22.61
    - 21.57
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.29772624226938826
    - 2.1424005207930255e-06
    - 8.558450208056583e-05
    translation_m:
    - -2.7671524851482387e-06
    - 0.0004520178457550924
    - -0.007248563855141717
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.004053730199571547
      - 0.0292323234365255
      - 0.07880004907390004
      translation_m:
      - 0.0052054511424785765
      - 0.00012779378250360246
      - -0.0025626567407087304
    lever_mm: 19.168844419843097
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.026146884810180276
      - -0.049558626329649406
      - -0.12579180842301793
      translation_m:
      - -0.007293517535521113
      - 0.00022817860098866923
      - -0.009147994520335306
    lever_mm: 38.65117353038896
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0020931309559840006
      - 0.015970443616898467
      - 0.049235478725319894
      translation_m:
      - -0.001104735450452054
      - 0.020381083717029486
      - -0.006000793522876779
    lever_mm: 70.270714175792
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0058210749216024565
      - -0.021415004189709295
      - -0.042371846082357764
      translation_m:
      - 0.006501166347387446
      - 0.020700769218595334
      - -0.010890504652667986
    lever_mm: 80.18804366814648
  command_limits:
  - -0.1348695956669679
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.623170165419676
  stroke_mm: 8.242
  rotation_range_deg: 19.359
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
    - 0.0001796223656075602
    - 0.08632206717927843
    - -0.0002629541115582855
    translation_m:
    - -0.0001413344897967704
    - 1.0200207246199145e-05
    - -4.38583651152554e-05
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.03879727909327647
      - 0.36235738853768495
      - -0.2128649071696932
      translation_m:
      - 0.0075982970878509925
      - 0.0069739443598958815
      - 0.015647319142923184
    lever_mm: 107.90043516521514
  command_limits:
  - -1.0
  - 0.9995852526902852
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002074166676097
  stroke_mm: 0.297
  rotation_range_deg: 9.89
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
    - 0.04618145001688124
    - -0.000975923078065782
    - 2.24118456754252e-05
    translation_m:
    - -1.2823108646499733e-06
    - -0.0012859590264019311
    - 0.007310127852150589
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.027385191356727512
      - -0.03665428945792968
      - -0.03559488576227759
      translation_m:
      - -5.98528844871619e-05
      - -0.0021709158233852344
      - 0.0025689664687632355
    lever_mm: 9.855724300851694
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08018774727379138
      - 0.05441364420265594
      - 0.08388417001938592
      translation_m:
      - 0.0008327598677357331
      - 0.0004150116245820474
      - 0.0019006257323523014
    lever_mm: 6.199949680352669
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.004105374703910168
      - 0.0009129531435928366
      - -0.012396887787828314
      translation_m:
      - -0.00032354806297967513
      - 0.0003136258709275311
      - 0.000518228781609315
    lever_mm: 2.0120124427784107
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.00953413144469925
      - -0.006663104349852185
      - 0.012903601901469487
      translation_m:
      - 0.0013693371403381996
      - -3.590488893985769e-05
      - 0.00011610056465109287
    lever_mm: 4.027681879305222
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.00043949705959312607
      - 0.005776606526447616
      - 0.03326133863379868
      translation_m:
      - 0.002039938590659991
      - 0.0017186280215133925
      - -0.0008277378302176927
    lever_mm: 8.182641814600712
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.000905083488466776
      - -0.011263156884609696
      - -0.014285584483803203
      translation_m:
      - -0.0026514594146277324
      - 0.0029106423178071415
      - -0.0012132763925589742
    lever_mm: 12.070763947408905
  command_limits:
  - -0.002145787169955451
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.957176147474208
  stroke_mm: 7.438
  rotation_range_deg: 2.652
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
    - -0.4614494168035374
    - 0.09468459779603763
    - 0.00022989813237251602
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9998407647560154
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000796239614628
  stroke_mm: 0.0
  rotation_range_deg: 53.976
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
    - 0.094270121453572
    - 0.45859846758814743
    - 0.00019750027279238626
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999924512205417
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000037744039753
  stroke_mm: 0.0
  rotation_range_deg: 53.65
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
    - -0.46140134902190677
    - -0.09479454175352353
    - -0.00022971745738630355
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9998413339635132
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000793393124704
  stroke_mm: 0.0
  rotation_range_deg: 53.973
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
    - 0.09438093163253988
    - -0.45854955954940413
    - -0.0001983201667549899
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999925586535598
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000037206870635
  stroke_mm: 0.0
  rotation_range_deg: 53.647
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
    - -0.015020258814247917
    - 0.031925200907394466
    - -0.04253313185341145
    translation_m:
    - -0.0006347243213943699
    - -0.00792091117987835
    - -0.00011286762113201332
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.002874109516904035
      - 0.013448366375323283
      - 0.015676462458052955
      translation_m:
      - -0.0007768667576990405
      - -0.00030861072471878625
      - -0.0008557118449396884
    lever_mm: 5.251945052171908
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.002421010061692984
      - 0.02038555632799938
      - -0.005460269224758197
      translation_m:
      - -2.9215375587231178e-05
      - 0.0002753759269152225
      - 0.0004057554139266097
    lever_mm: 2.156745080298156
  command_limits:
  - -1.0
  - 0.5190713016597708
  transmission: rocker
  lever_mm: 34.890597022724904
  half_range_deg: 13.165938937920531
  stroke_mm: 12.072
  rotation_range_deg: 4.81
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1419.0
    max_pulse_us: 1652.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - -0.014773014691974989
    - -0.0314094614851895
    - 0.042472870974791514
    translation_m:
    - 0.0006364851936551379
    - -0.007915936782917047
    - -0.00011548827961579198
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.00291486413848958
      - -0.013529023437845018
      - -0.015582288410819873
      translation_m:
      - 0.0007769297816904986
      - -0.0003072969085442835
      - -0.0008533996912766415
    lever_mm: 5.2373006227078385
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0031693130405737267
      - -0.021259502682205857
      - 0.005920499966633643
      translation_m:
      - 2.6093544916820036e-05
      - 0.0002641246616371203
      - 0.0003938374483576075
    lever_mm: 2.082656558503658
  command_limits:
  - -1.0
  - 0.5172779815095199
  transmission: rocker
  lever_mm: 34.82917644578945
  half_range_deg: 13.18150018897807
  stroke_mm: 12.051
  rotation_range_deg: 4.768
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1348.0
    max_pulse_us: 1581.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.021515709386751555
    - -0.03821647203124299
    - 0.02087489390143174
    translation_m:
    - 0.0006668585237490804
    - 0.0031065470556851877
    - 0.004293799319834855
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.022408603447755297
      - 0.01639127319164342
      - 0.001298031610308188
      translation_m:
      - 0.0003186933583036254
      - -0.0002667107528690229
      - 0.0006867055087316898
    lever_mm: 4.311787901614471
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.003717364714726637
      - 0.02013206452771704
      - -0.008484716439001318
      translation_m:
      - 0.0005636169460785107
      - 0.0004911849110900498
      - 0.00020781883157127814
    lever_mm: 4.168359079800373
  command_limits:
  - -0.8641970962587256
  - 1.0
  transmission: rocker
  lever_mm: 28.69404302094595
  half_range_deg: 10.728479322351795
  stroke_mm: 9.958
  rotation_range_deg: 5.188
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1375.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - 0.02158264785862559
    - -0.0386193863186402
    - 0.020887299271310927
    translation_m:
    - 0.0006681120723102782
    - -0.0031093473016054777
    - -0.004296988529362731
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.022215884316121023
      - 0.016708899061091877
      - 0.0011910353995086922
      translation_m:
      - 0.0003202357886219405
      - 0.00026265618888611075
      - -0.0006874250248124535
    lever_mm: 4.3107337899975136
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0036808133470345758
      - 0.020318929693003654
      - -0.008437157327737008
      translation_m:
      - 0.000563424360756343
      - -0.0004935512924630883
      - -0.00021004883652961666
    lever_mm: 4.178422662719684
  command_limits:
  - -1.0
  - 0.8639879359127994
  transmission: rocker
  lever_mm: 28.71421979956724
  half_range_deg: 10.72968317802226
  stroke_mm: 9.965
  rotation_range_deg: 5.225
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1375.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.39973136720901675
    - -0.25638439509767175
    - -0.4206927305709336
    translation_m:
    - 0.001761719911589426
    - 0.013142048941608756
    - -0.00929365380055763
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0618879962827742
      - -0.08783373474211892
      - 0.0019087499913318972
      translation_m:
      - -0.0018109676108878957
      - -0.00013304848500420084
      - -0.0003930380437510053
    lever_mm: 6.745885220500862
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.03541706420810056
      - 0.0096057893065544
      - 0.004224940176787747
      translation_m:
      - 0.0006771162472146843
      - -0.0031023262848720603
      - -0.0038079609159659107
    lever_mm: 18.002747961408335
  command_limits:
  - -1.0
  - 0.2510501545497813
  transmission: rocker
  lever_mm: 58.792839313026434
  half_range_deg: 15.986569305206995
  stroke_mm: 20.257
  rotation_range_deg: 45.476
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
    - -0.401045960337712
    - 0.2543766327093637
    - 0.4181532365371682
    translation_m:
    - -0.001737541225462987
    - 0.013130691295396455
    - -0.00930516325880859
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.05971740228256014
      - 0.08606058749004342
      - -0.0029389611314962053
      translation_m:
      - 0.0017927483001500268
      - -0.0001542936725721744
      - -0.0003607997820491948
    lever_mm: 6.66385053557823
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.036323081301210654
      - -0.00972174865650219
      - -0.0042267326668299875
      translation_m:
      - -0.0006784804753326051
      - -0.0031069195470269646
      - -0.0038117504849860336
    lever_mm: 18.02553368178196
  command_limits:
  - -1.0
  - 0.251128957344014
  transmission: rocker
  lever_mm: 58.77750021587304
  half_range_deg: 15.985562385557303
  stroke_mm: 20.252
  rotation_range_deg: 45.36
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
    - -0.0036401425641294847
    - 0.0008499396100318381
    - 0.0038909523685210106
    translation_m:
    - 7.640675539415032e-05
    - -0.0005118552281397501
    - -0.0005606448188470164
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0057903110764241155
      - 0.008649457331358107
      - 0.015741659831225913
      translation_m:
      - 0.000585016348491475
      - -0.005323834508997048
      - 0.002086363239121969
    lever_mm: 19.511065752297558
  command_limits:
  - -1.0
  - 0.16731247639132316
  transmission: rocker
  lever_mm: 2.5899508329125815
  half_range_deg: 17.133372943831464
  stroke_mm: 0.891
  rotation_range_deg: 0.361
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1463.0
    max_pulse_us: 1696.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.003317947208693125
    - 0.0007021412202463453
    - 0.004133186729528921
    translation_m:
    - 7.585844609617224e-05
    - 0.0005073201528727372
    - 0.0005552329249989161
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.005269581561035043
      - 0.007921235744761208
      - 0.016175222765726194
      translation_m:
      - 0.0005736708540146887
      - 0.00532767911735053
      - -0.0020620729797543014
    lever_mm: 18.9667152383038
  command_limits:
  - -0.13501722007596267
  - 1.0
  transmission: rocker
  lever_mm: 2.4971090846084065
  half_range_deg: 17.620878032724004
  stroke_mm: 0.858
  rotation_range_deg: 0.348
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1468.0
    max_pulse_us: 1701.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.004987315239333892
    - -0.0007415603603731217
    - -0.0009722604886864281
    translation_m:
    - -0.0006796703017206425
    - -0.004191137343605498
    - 0.0016739993412955094
  couplings: []
  command_limits:
  - -1.0
  - 0.062429461675540816
  transmission: rocker
  lever_mm: 14.144178836919103
  half_range_deg: 18.824779170240927
  stroke_mm: 4.849
  rotation_range_deg: 0.313
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1481.0
    max_pulse_us: 1715.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.005011802461447972
    - 0.000732963630500784
    - 0.0009538926957052891
    translation_m:
    - 0.0006797633331055062
    - -0.0041917724464586035
    - 0.00167429134436782
  couplings: []
  command_limits:
  - -1.0
  - 0.06226800421127494
  transmission: rocker
  lever_mm: 14.144289250063531
  half_range_deg: 18.827640407798814
  stroke_mm: 4.849
  rotation_range_deg: 0.314
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1285.0
    max_pulse_us: 1519.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.0059281523198014725
    - 0.056062489873441756
    - -0.013853219993522797
    translation_m:
    - -0.0032402075333160915
    - 0.0027423131599946917
    - 0.008005912741009622
  couplings: []
  command_limits:
  - -0.06391560477162042
  - 1.0
  transmission: rocker
  lever_mm: 28.12081710903891
  half_range_deg: 18.79848355480526
  stroke_mm: 9.641
  rotation_range_deg: 3.539
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1286.0
    max_pulse_us: 1519.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.006392355428954817
    - 0.05632730667325037
    - -0.014031017621253807
    translation_m:
    - -0.003233219116999323
    - -0.00274179670059544
    - -0.00800552712098962
  couplings: []
  command_limits:
  - -1.0
  - 0.05653898258030173
  transmission: rocker
  lever_mm: 27.92368712276925
  half_range_deg: 18.92973220084656
  stroke_mm: 9.571
  rotation_range_deg: 3.535
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1284.0
    max_pulse_us: 1517.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.09587363317524616
    - 0.2964240893034197
    - -0.2639174570330845
    translation_m:
    - -0.004352742993373476
    - 0.00019401891983376174
    - 0.009540605423489201
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.012851426470430723
      - -0.01100414860044336
      - 0.006702527064378702
      translation_m:
      - -0.00017175923380319456
      - -0.0010599038903226392
      - 0.0003568437775846471
    lever_mm: 6.359541710087044
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.13425623618933494
      - -0.07182483135589707
      - 0.22286231675962978
      translation_m:
      - 0.0018679824660482853
      - -0.0026900789609082486
      - 0.005170602167639453
    lever_mm: 34.40097236297163
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.060394534690213
      - -0.0005153410007287494
      - -0.022934742422791365
      translation_m:
      - -0.0007433054525276977
      - -0.009309479238410436
      - 0.0046980471057131235
    lever_mm: 58.758714913744925
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.04868912861931007
      - 0.013160196107823811
      - -0.009573562317825357
      translation_m:
      - 0.0022754157778275457
      - -0.0090448014710207
      - 0.00414528596447322
    lever_mm: 57.36552151331475
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.04876930864487795
      - 0.022601655348027647
      - 0.07171436299334727
      translation_m:
      - -0.005527766927569525
      - -0.0027413050693067048
      - 0.0009784744748201745
    lever_mm: 35.113263861401805
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.01791260216014971
      - -0.031910264985612884
      - -0.045155904358063735
      translation_m:
      - 0.0019368543395411279
      - -0.0041304228063577374
      - 0.002936990922214022
    lever_mm: 30.495307002897636
  command_limits:
  - -1.0
  - 0.9515066227147365
  transmission: rocker
  lever_mm: 58.951039347222235
  half_range_deg: 10.248491994445832
  stroke_mm: 20.468
  rotation_range_deg: 45.654
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1386.0
    max_pulse_us: 1619.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.05275956489888348
    - 0.024006056362937844
    - -0.324939029578288
    translation_m:
    - 0.0009631104503692125
    - 0.026476497967253362
    - -0.0018321749161634411
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04149412155243685
      - -0.012737637681533806
      - 0.06321814029242026
      translation_m:
      - -0.0017042727711241682
      - 0.0024722104859084015
      - 0.002457113881797957
    lever_mm: 15.354005582499392
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.014423155680017395
      - -0.0232462553687874
      - 0.03654293707861704
      translation_m:
      - -0.002404610106220537
      - -0.0059645641634578596
      - 0.0013009083256048434
    lever_mm: 25.964993447311638
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0034899212765021233
      - 0.0011465817632255858
      - -0.0038245246666949
      translation_m:
      - 0.0005661514501558787
      - 0.00046913102081137196
      - 0.0020713054961942266
    lever_mm: 8.697886814533693
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0049582243724446235
      - 0.028107249263047727
      - -0.01043067447659986
      translation_m:
      - 0.0017623245057115087
      - 0.017818116111377683
      - -0.006794265909949702
    lever_mm: 75.78544799125567
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.003330746719728761
      - -0.003410339292627568
      - 0.010769594913160034
      translation_m:
      - 0.001782119733699013
      - -0.0013704990930548716
      - -0.00016325621524216683
    lever_mm: 8.920064914293281
  command_limits:
  - -1.0
  - 0.3663817011477283
  transmission: rocker
  lever_mm: 105.09513247522183
  half_range_deg: 14.637198363532292
  stroke_mm: 36.287
  rotation_range_deg: 25.84
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1332.0
    max_pulse_us: 1565.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.0714527185165092
    - -0.09248615482690196
    - -0.027140457131523042
    translation_m:
    - -0.013797730031005075
    - 0.006186460565696555
    - 0.0008966038208413688
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.002986871531964874
      - -0.002070682957071117
      - 0.002607334825393802
      translation_m:
      - -0.00011186954870005167
      - 0.0006701226869748008
      - -0.0002767096721466909
    lever_mm: 4.17147636527789
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.10017216969006136
      - 0.20630632094604712
      - -0.06909670273604425
      translation_m:
      - 0.0030454717091065605
      - 0.007024207639296506
      - 0.011500221451189932
    lever_mm: 78.56107043942019
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.023117926692012396
      - -0.010454394791293006
      - -0.008470998574472309
      translation_m:
      - -0.00013654743308811972
      - 0.010901421692082391
      - -0.004098933093082395
    lever_mm: 66.2317876844974
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.04608261627045583
      - 0.030605806129224065
      - -0.01028610695502867
      translation_m:
      - -0.0021562299298788145
      - 0.00848789426528341
      - -0.003814919121735285
    lever_mm: 54.31866861858688
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.023858466973622774
      - -0.023939915965700737
      - -0.03000484187934354
      translation_m:
      - 0.004640784219327023
      - 0.00021685576979713794
      - 0.0009338520384501375
    lever_mm: 26.94667531611511
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0614625217324859
      - 0.014761902439469033
      - 0.0596923498640356
      translation_m:
      - -0.0028500880721609163
      - 0.004977167281701784
      - -0.0025469223582144152
    lever_mm: 35.68519542758985
  command_limits:
  - -0.9746139122303455
  - 1.0
  transmission: rocker
  lever_mm: 86.13636291086725
  half_range_deg: 10.128562285581086
  stroke_mm: 29.911
  rotation_range_deg: 13.574
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1382.0
    max_pulse_us: 1615.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.047461306333535264
    - -0.14325300679637878
    - -0.27977996832810076
    translation_m:
    - -0.0019467103933604234
    - -0.026469111677482907
    - 0.008868064857127798
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.048120569565885465
      - 0.04934775189504383
      - -0.05428807951955889
      translation_m:
      - 0.00040853516451645126
      - -0.00038615757958044926
      - 2.1082769591946765e-05
    lever_mm: 2.238285099288165
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.006687167210025281
      - 0.0007305861554809652
      - -0.0061961831108901235
      translation_m:
      - -0.0014248401471372615
      - -0.0011674757980424198
      - -0.0015109391929963628
    lever_mm: 9.479361858379061
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01745036694596385
      - -0.0009603886998510106
      - 0.022833303548523025
      translation_m:
      - -0.0025760712895032227
      - 0.0058742565081008015
      - 9.699995858658911e-06
    lever_mm: 25.521281900633465
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0016862927280727154
      - 0.024566591894734067
      - 0.013471393027518708
      translation_m:
      - 0.0016877340191041718
      - 0.0009714821981965224
      - -5.286191120481782e-05
    lever_mm: 7.7510540682952875
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.004782720579455825
      - 0.019756470820513274
      - -0.008204665021413515
      translation_m:
      - 0.0007394044448126109
      - -0.020284366810117048
      - 0.009137492102481489
    lever_mm: 88.56740522129391
  command_limits:
  - -0.37397633727674645
  - 1.0
  transmission: rocker
  lever_mm: 111.33904975255714
  half_range_deg: 14.556291442136823
  stroke_mm: 38.448
  rotation_range_deg: 25.025
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1434.0
    max_pulse_us: 1667.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.2670918116555346
    - 0.31287074171961565
    - 0.2632770443962867
    translation_m:
    - 0.0018316782049450323
    - -0.0011303308273998176
    - -0.006345435984394813
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.10995514975591227
      - -0.08236948478775125
      - -0.09741927445449404
      translation_m:
      - 0.0005542940397382134
      - -0.00356834838364673
      - -0.004036313340003068
    lever_mm: 27.924427256256994
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.04175874270135019
      - -0.038161857388626055
      - 0.01510109025516751
      translation_m:
      - 0.0009551170364603035
      - -0.0012238004351718013
      - 0.0010832433924559501
    lever_mm: 9.760158645988978
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.01136066509313619
      - -0.056454355216822315
      - -0.002789078609499562
      translation_m:
      - 0.003753674308103676
      - -0.0004158073581604213
      - 0.0009893605221128414
    lever_mm: 20.129373735775207
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.05442957709096704
      - 0.061544075521918255
      - 0.05288666257993599
      translation_m:
      - -0.0011834270379442796
      - -0.001936697993625384
      - 0.0008009043093419627
    lever_mm: 12.409502758093735
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.03616333365806558
      - -0.08803956904542988
      - -0.052047955603925236
      translation_m:
      - -0.004993186496496806
      - -0.003170030000489246
      - 0.002128913409699793
    lever_mm: 32.41034320275185
  command_limits:
  - -1.0
  - 0.7883741213723907
  transmission: rocker
  lever_mm: 34.54792722403124
  half_range_deg: 11.183342322495745
  stroke_mm: 11.983
  rotation_range_deg: 50.045
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1397.0
    max_pulse_us: 1630.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.11113279313529348
    - -0.01739835765447355
    - 0.029942991573299552
    translation_m:
    - 0.0006354645728032082
    - -0.006577973174527659
    - 0.0059647136622910865
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.015252184059248825
      - -0.015493255852304452
      - 0.004435554509748304
      translation_m:
      - 0.00017588656872341771
      - -0.0001769316195230749
      - -0.00038327969400392913
    lever_mm: 2.4824476695110547
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.2561747694105775
      - 0.31577746705120874
      - 0.10174702302570006
      translation_m:
      - 0.005302354355481592
      - 0.0008190286211297934
      - 0.010865859573999007
    lever_mm: 65.78064260669674
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.07675847699875524
      - 0.05607696140382178
      - -0.09629936302075087
      translation_m:
      - -0.00019662271067009496
      - -0.0014517325009109272
      - -0.001235512715818906
    lever_mm: 10.402762727292565
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.04366323188924132
      - -0.0358196717959753
      - 0.04613353416506874
      translation_m:
      - 0.008630306233442941
      - -0.004564274154264037
      - 0.0031946913602892515
    lever_mm: 55.760453403365254
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.012133462498964801
      - -0.08303196781536491
      - 0.029575752589118095
      translation_m:
      - 0.0002513499697570244
      - 0.0028687317021500367
      - 0.0036759738217392902
    lever_mm: 25.347843850074963
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.052138438419520525
      - 0.00637640122503074
      - -0.009934469095889166
      translation_m:
      - -0.0038186384811730065
      - -0.0006503774671858922
      - 0.0013726415926855846
    lever_mm: 22.308013278947
  command_limits:
  - -1.0
  - 0.8839825737074269
  transmission: rocker
  lever_mm: 48.32373918873625
  half_range_deg: 10.61580944490514
  stroke_mm: 16.772
  rotation_range_deg: 12.565
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1377.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.12202009423314406
    - 0.06049197350418644
    - 0.04735024130382245
    translation_m:
    - -0.004496833316864459
    - 0.0077700042599352015
    - -0.0082660288809407
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0036425883131245063
      - -0.005499422570221036
      - 0.0023177584127298703
      translation_m:
      - 0.00013758565291615652
      - 3.545499483383691e-05
      - 0.00035187872735660227
    lever_mm: 1.9399199015961937
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.02970227700938845
      - 0.09991494109720263
      - -0.019917148184654593
      translation_m:
      - -0.002030424656188858
      - 0.005110273648644929
      - 0.009428369080513739
    lever_mm: 55.79661503224874
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.10318891682599932
      - 0.13969040387686046
      - -0.02470953648304193
      translation_m:
      - -0.0019477350181499888
      - 0.002834644879983884
      - -0.007673572543609286
    lever_mm: 42.98754537653018
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015634880349430502
      - -0.0286607674027101
      - 0.044525197714939964
      translation_m:
      - 0.0070178081296178255
      - 0.008556965853872429
      - -0.0063968524109565906
    lever_mm: 65.34439402307352
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.05239490829209663
      - 0.012010787832425063
      - -0.07981174490064137
      translation_m:
      - -0.00018951361744750723
      - 0.00022985510857407993
      - -0.00047285865564606906
    lever_mm: 2.8570043026664544
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.005055427393784457
      - -0.09077591616587605
      - 0.07924804999412204
      translation_m:
      - 0.005013393650489563
      - 0.0025497467949783144
      - -0.008139625034003235
    lever_mm: 50.57790019440637
  command_limits:
  - -0.7729322194272245
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 62.38400523155429
  half_range_deg: 11.280747104060943
  stroke_mm: 21.636
  rotation_range_deg: 14.647
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1369.0
    max_pulse_us: 1602.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.10371775415160822
    - 0.013275270127777655
    - 0.09769069811603752
    translation_m:
    - 0.008519084645799233
    - 0.0015273263105869477
    - 0.006040720924538351
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06958945505564156
      - 0.11735039237754868
      - -0.23721802053740976
      translation_m:
      - 0.012324228396727616
      - 0.0012634567281463464
      - 0.003032262994253955
    lever_mm: 70.20273803783537
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.08066124853143108
      - -0.35541905207377866
      - 0.11806146099070654
      translation_m:
      - 0.0016620299024748407
      - -0.003982221919320386
      - 0.009248016186508393
    lever_mm: 56.17098460796008
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.027421827822719243
      - 0.051444808918213715
      - 0.008207459800656056
      translation_m:
      - -0.0042198389330621805
      - -0.014230531714435867
      - 0.006328846930725205
    lever_mm: 88.81476984088484
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.028871460684617403
      - 0.05680066117919018
      - 0.010570826629436526
      translation_m:
      - 0.00706424361249774
      - -0.012100018467747558
      - 0.00282745288318145
    lever_mm: 78.67439888178635
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.014238632916595583
      - -0.011379612548784149
      - -0.05368121639493923
      translation_m:
      - -0.0010960514675869833
      - -0.004799702855692374
      - 0.004762382363540657
    lever_mm: 37.70192414889112
  command_limits:
  - -1.0
  - 0.9106403778177491
  transmission: rocker
  lever_mm: 58.09364468244026
  half_range_deg: 10.467694618096125
  stroke_mm: 20.166
  rotation_range_deg: 15.665
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.11703559527599937
    - 0.017300564221459615
    - 0.06381525041571451
    translation_m:
    - 0.011808197014256122
    - 0.0014017398060561285
    - -0.008280347039709882
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.11814050020732991
      - -0.0525947426066095
      - -0.1792399367049976
      translation_m:
      - -0.0004924277539787396
      - 0.006528517858608391
      - 0.007309917377927211
    lever_mm: 53.91286438012446
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03379984643700531
      - -0.21806795976187507
      - 0.08281634363609224
      translation_m:
      - 0.0013092997977684467
      - 0.004828042062610179
      - 0.0013668646550118752
    lever_mm: 28.490356749368274
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008550201191197683
      - 0.056193837781398914
      - 0.019841757359308265
      translation_m:
      - 0.002919899106410988
      - 0.01587370051535477
      - -0.0019542312146095036
    lever_mm: 89.31945133745597
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.018476506478389863
      - 0.060428974185380964
      - 0.00968640693285044
      translation_m:
      - -0.00592467662859622
      - 0.013624960284138522
      - -0.004149674220686599
    lever_mm: 84.7490240105327
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01091340161013286
      - -0.0284681959916105
      - -0.01659597757901872
      translation_m:
      - 0.0032278971514645496
      - -0.0019081785850714895
      - 0.0012206666361499934
    lever_mm: 21.664754264700644
  command_limits:
  - -0.9070464269453707
  - 1.0
  transmission: rocker
  lever_mm: 79.6072459488042
  half_range_deg: 10.487421657602319
  stroke_mm: 27.633
  rotation_range_deg: 14.688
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
