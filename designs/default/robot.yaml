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
    - -0.16
    - 0.16
    y:
    - -3.39
    - 2.03
    z:
    - -15.63
    - 19.14
  rotation_bounds_deg:
    x:
    - -2.38
    - 19.75
    y:
    - -4.98
    - 4.98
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
    - -27.73
    - 27.72
    y:
    - -27.67
    - 27.67
    z:
    - -0.02
    - 0.02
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
    - -27.73
    - 27.72
    y:
    - -27.67
    - 27.67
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
    - -0.91
    - 2.78
    y:
    - -5.53
    - 9.38
    z:
    - -1.06
    - 0.98
  rotation_bounds_deg:
    x:
    - -4.97
    - 2.64
    y:
    - -2.15
    - 1.21
    z:
    - -4.12
    - 8.21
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
    - -2.74
    - 0.9
    y:
    - -5.43
    - 9.34
    z:
    - -1.05
    - 0.97
  rotation_bounds_deg:
    x:
    - -4.92
    - 2.62
    y:
    - -1.19
    - 2.15
    z:
    - -8.16
    - 4.1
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
    - -2.14
    - 2.21
    y:
    - -3.27
    - 3.8
    z:
    - -4.74
    - 5.44
  rotation_bounds_deg:
    x:
    - -10.06
    - 8.67
    y:
    - -10.61
    - 9.13
    z:
    - -3.78
    - 4.39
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
    - -2.21
    - 2.14
    y:
    - -3.26
    - 3.79
    z:
    - -4.73
    - 5.43
  rotation_bounds_deg:
    x:
    - -10.11
    - 8.72
    y:
    - -9.18
    - 10.67
    z:
    - -4.4
    - 3.79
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
    - -3.62
    - 1.21
    y:
    - -14.29
    - 3.76
    z:
    - -3.59
    - 12.32
  rotation_bounds_deg:
    x:
    - -4.55
    - 18.24
    y:
    - -4.86
    - 19.5
    z:
    - -7.82
    - 27.0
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
    - -1.2
    - 3.58
    y:
    - -14.3
    - 3.76
    z:
    - -3.56
    - 12.28
  rotation_bounds_deg:
    x:
    - -4.54
    - 18.15
    y:
    - -19.39
    - 4.82
    z:
    - -26.76
    - 7.74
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
    - 0.27
    y:
    - -2.12
    - 5.43
    z:
    - -1.71
    - 5.13
  rotation_bounds_deg:
    x:
    - -7.37
    - 9.79
    y:
    - -5.59
    - 2.46
    z:
    - -3.2
    - 4.19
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
    - -0.27
    - 0.77
    y:
    - -2.12
    - 5.45
    z:
    - -1.72
    - 5.16
  rotation_bounds_deg:
    x:
    - -7.39
    - 9.87
    y:
    - -2.46
    - 5.58
    z:
    - -4.18
    - 3.21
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
    - -0.08
    - 0.66
    y:
    - -0.48
    - 4.11
    z:
    - -1.65
    - 0.2
  rotation_bounds_deg:
    x:
    - -0.65
    - 0.08
    y:
    - -0.04
    - 0.28
    z:
    - -0.05
    - 0.39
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
    - -0.66
    - 0.07
    y:
    - -0.41
    - 4.11
    z:
    - -1.65
    - 0.17
  rotation_bounds_deg:
    x:
    - -0.67
    - 0.07
    y:
    - -0.28
    - 0.03
    z:
    - -0.37
    - 0.04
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
    - -3.15
    - 0.24
    y:
    - -3.24
    - 8.73
    z:
    - -3.3
    - 8.09
  rotation_bounds_deg:
    x:
    - -0.59
    - 0.71
    y:
    - -3.29
    - 4.68
    z:
    - -1.68
    - 0.85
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
    - -0.31
    - 3.19
    y:
    - -11.74
    - 17.15
    z:
    - -6.56
    - 11.35
  rotation_bounds_deg:
    x:
    - -0.56
    - 0.55
    y:
    - -1.76
    - 0.29
    z:
    - -1.84
    - 2.58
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
    - -28.99
    - 26.06
    y:
    - -37.03
    - 20.22
    z:
    - -40.95
    - 42.53
  rotation_bounds_deg:
    x:
    - -9.5
    - 8.05
    y:
    - -37.17
    - 44.58
    z:
    - -38.97
    - 52.26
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
    - -27.28
    - 29.86
    y:
    - -38.63
    - 20.99
    z:
    - -37.88
    - 40.62
  rotation_bounds_deg:
    x:
    - -9.66
    - 7.95
    y:
    - -42.18
    - 34.17
    z:
    - -54.06
    - 39.54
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
    - -5.56
    - 6.92
    y:
    - -9.47
    - 9.78
    z:
    - -20.42
    - 16.95
  rotation_bounds_deg:
    x:
    - -3.69
    - 4.11
    y:
    - -4.41
    - 3.82
    z:
    - -3.94
    - 3.37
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
    - -6.3
    - 5.06
    y:
    - -9.94
    - 9.69
    z:
    - -20.4
    - 16.69
  rotation_bounds_deg:
    x:
    - -3.37
    - 3.88
    y:
    - -3.52
    - 4.22
    z:
    - -3.39
    - 3.81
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
    - -21.33
    - 22.4
    y:
    - -12.62
    - 13.12
    z:
    - -15.1
    - 14.94
  rotation_bounds_deg:
    x:
    - -14.32
    - 12.04
    y:
    - -8.86
    - 7.89
    z:
    - -13.69
    - 15.26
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
    - -24.14
    - 25.63
    y:
    - -16.32
    - 19.89
    z:
    - -18.51
    - 16.4
  rotation_bounds_deg:
    x:
    - -14.17
    - 11.86
    y:
    - -8.28
    - 10.6
    z:
    - -15.44
    - 14.24
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 2.2767988726955026e-05
    - -0.08682115737568756
    - 0.00029695979131079127
    translation_m:
    - 0.00014762026532818135
    - 3.487907828847624e-07
    - 2.011445722094627e-07
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0021363782597028703
      - -0.10330101715983074
      - 0.012567280087806975
      translation_m:
      - 0.0004966478269334768
      - -0.0006246571735413541
      - -0.002001302011702243
    lever_mm: 12.407368647765475
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002674582792461304
      - -0.10204536231253437
      - 0.016091424618248445
      translation_m:
      - 0.0006311898729160558
      - 0.000523637683367598
      - 0.001794094228798224
    lever_mm: 11.359923018945462
  command_limits:
  - -0.9999734309196637
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000132847166494
  stroke_mm: 0.295
  rotation_range_deg: 9.949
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
    - -0.17852583377603426
    - -8.804817454170072e-05
    - 1.5036650909357882e-05
    translation_m:
    - 3.667868438526462e-06
    - -0.0020114676730505826
    - 0.015573489002555339
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.007324881660439555
      - 0.0237913702354801
      - 0.012101889732359117
      translation_m:
      - 0.00411127793237411
      - 0.00560469617492535
      - 0.01192594109225652
    lever_mm: 49.25509104450779
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.006240612864800516
      - -0.02929878222000465
      - -0.014087660832024116
      translation_m:
      - -0.0036646090501232477
      - 0.004080892991271746
      - 0.011543342036571294
    lever_mm: 45.60260512502725
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.00027919032774594276
      - -0.030604914859839214
      - 0.002640006583247577
      translation_m:
      - -0.004033329332011673
      - -0.005603910752725017
      - 0.003409142988360912
    lever_mm: 27.47634709136072
  command_limits:
  - -1.0
  - 0.22886886976982923
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.275129504864143
  stroke_mm: 19.297
  rotation_range_deg: 12.57
  servo:
    board: 0
    channel: 1
    min_pulse_us: 1453.0
    max_pulse_us: 1686.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: jaw.a2
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.16613003853611594
    - 3.541497746239011e-05
    - 9.961489041911611e-06
    translation_m:
    - -2.8611195186141987e-06
    - 0.0029225476505062684
    - -0.015568942748332825
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010234049451329286
      - 0.01939831559240071
      - 0.07724076564535826
      translation_m:
      - -0.0036822898599966616
      - 0.00021905887575206858
      - -0.007460247627730451
    lever_mm: 24.41750101945634
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -2.7637151099377937e-05
      - -0.01698791621443058
      - -0.07743474076130846
      translation_m:
      - 0.003440339359141746
      - 0.0001594539361607523
      - -0.00764995091346446
    lever_mm: 24.614228734407856
  command_limits:
  - -0.9999999999999999
  - 0.0036161781283324404
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.92793702996944
  stroke_mm: 15.898
  rotation_range_deg: 9.553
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
    - -0.4800041452508206
    - 0.0038725851532200807
    - 2.38406221991614e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9994004187953559
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002998805036789
  stroke_mm: 0.0
  rotation_range_deg: 54.99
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
    - 0.003959438037170047
    - 0.47899453264623293
    - 0.0002453207115710687
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999689385109639
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000155309857258
  stroke_mm: 0.0
  rotation_range_deg: 54.89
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
    - -0.48000572524395085
    - -0.003869459324755933
    - -2.345045847899785e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9993962596331671
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003019613365407
  stroke_mm: 0.0
  rotation_range_deg: 54.99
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
    - 0.0039561961771898396
    - -0.47899837833542225
    - -0.00024736938630027757
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.999968776079209
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000156122041327
  stroke_mm: 0.0
  rotation_range_deg: 54.89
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
    - 0.0840030979825597
    - 0.03605946824195543
    - -0.14002510810631977
    translation_m:
    - -0.0012333826209467765
    - -0.008943410772941725
    - -0.0007994698847113833
  couplings:
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0019224472249156877
      - 0.0003058221544558776
      - 0.02167463971295883
      translation_m:
      - 0.0017440960190197594
      - 0.001176174592643121
      - 0.0005866695805033195
    lever_mm: 8.997534181181026
  command_limits:
  - -1.0
  - 0.4237628075025509
  transmission: rocker
  lever_mm: 37.34052176913118
  half_range_deg: 14.047283644866644
  stroke_mm: 12.904
  rotation_range_deg: 13.641
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1428.0
    max_pulse_us: 1662.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.08327771759845741
    - -0.0361128302617035
    - 0.1391361171754075
    translation_m:
    - 0.0012274219978097819
    - -0.008925198994668227
    - -0.0007881236592992818
  couplings:
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0020121164138715755
      - -5.597871184881947e-05
      - -0.021305914221209393
      translation_m:
      - -0.0017272974334580152
      - 0.0011765589599311834
      - 0.0005658351882990332
    lever_mm: 8.915783281578719
  command_limits:
  - -0.9999999999999999
  - 0.4230104138897704
  transmission: rocker
  lever_mm: 37.23974882123385
  half_range_deg: 14.054710917631589
  stroke_mm: 12.869
  rotation_range_deg: 13.545
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1338.0
    max_pulse_us: 1572.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.17438291020868574
    - -0.16017950993051266
    - 0.044360857870298094
    translation_m:
    - 0.001416038466464311
    - 0.0036490548224933726
    - 0.005245517415946126
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0011880322618971586
      - 0.025059616031264574
      - -0.03183250250487723
      translation_m:
      - 0.0009142293867947895
      - 0.00014761034929699154
      - -0.00021970424801366772
    lever_mm: 5.100787859187346
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.08121257700672144
      - -0.024824599427632026
      - -0.042086727001257714
      translation_m:
      - -7.734237968142641e-05
      - 0.0011748925007465168
      - -0.0005139821508035828
    lever_mm: 6.885179846094115
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02817345934035245
      - 0.005658668350388844
      - 0.005856663080472587
      translation_m:
      - 3.8984891569342095e-05
      - -6.184691510553974e-05
      - -3.0186228946153856e-05
    lever_mm: 1.0
  command_limits:
  - -0.859763578114923
  - 1.0
  transmission: rocker
  lever_mm: 35.07590578923254
  half_range_deg: 10.75405510429031
  stroke_mm: 12.172
  rotation_range_deg: 25.67
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1375.0
    max_pulse_us: 1608.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.17541088263245647
    - 0.16112435903060074
    - -0.044931901794516886
    translation_m:
    - -0.0014163296353657832
    - 0.003641490330098344
    - 0.0052399332663700246
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0012342407590202858
      - -0.024982580533285056
      - 0.03218166028022007
      translation_m:
      - -0.0009162107650114947
      - 0.0001461647604805592
      - -0.000221511746382587
    lever_mm: 5.113593972230898
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.028155618459200272
      - -0.005554303318567626
      - -0.005794262177870574
      translation_m:
      - -4.116355805752679e-05
      - -5.643410494083381e-05
      - -2.5108955348516456e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.08143373082326219
      - 0.024841195737203045
      - 0.04237649345338747
      translation_m:
      - 7.789479448972319e-05
      - 0.0011785910599972573
      - -0.0005269157244193893
    lever_mm: 6.9335506311184005
  command_limits:
  - -0.8603371379894247
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 35.04033755174095
  half_range_deg: 10.750739525425574
  stroke_mm: 12.16
  rotation_range_deg: 25.835
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1392.0
    max_pulse_us: 1625.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.3163322167617648
    - -0.3400558566199095
    - -0.46188465050893746
    translation_m:
    - 0.0018696034700999553
    - 0.013112922817202895
    - -0.012064222582286581
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.01034573925186991
      - -0.005795549998124968
      - 0.01247513952696987
      translation_m:
      - -0.0015417313304778412
      - 0.0017323054412862516
      - 0.0007175513247331776
    lever_mm: 8.795473823876112
  command_limits:
  - -1.0
  - 0.24834668919854636
  transmission: rocker
  lever_mm: 64.91538921335214
  half_range_deg: 16.02119040571994
  stroke_mm: 22.366
  rotation_range_deg: 46.85
  servo:
    board: 0
    channel: 11
    min_pulse_us: 1450.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyelid_right_0.a0
  module: face
  control_point: eyelid_right_0
  pose_per_unit:
    rotation_rad:
    - -0.31475386313521536
    - 0.3382627426945313
    - 0.4578957337596438
    translation_m:
    - -0.0018499010696757623
    - 0.013123129506299585
    - -0.01203442177830284
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.01042714670751407
      - 0.005409206083695355
      - -0.012613652603710133
      translation_m:
      - 0.001507431761603021
      - 0.001653560796451629
      - 0.0007070592220682796
    lever_mm: 8.503341191520969
  command_limits:
  - -1.0
  - 0.24848773717046832
  transmission: rocker
  lever_mm: 64.86955314206189
  half_range_deg: 16.01938041083795
  stroke_mm: 22.35
  rotation_range_deg: 46.533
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
    - -0.07677544815326687
    - 0.06707387223523577
    - -0.03189178456775687
    translation_m:
    - 0.0006520687643440731
    - -0.004205427333882269
    - -0.004656689721458196
  couplings: []
  command_limits:
  - -0.9999999999999999
  - 0.24942286365923846
  transmission: rocker
  lever_mm: 22.876204974612747
  half_range_deg: 16.007390757541557
  stroke_mm: 7.882
  rotation_range_deg: 7.647
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1450.0
    max_pulse_us: 1683.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.0778516424409192
    - 0.06688913191430819
    - -0.03145937845008776
    translation_m:
    - 0.0006523323183877874
    - 0.004212326431445591
    - 0.004671043075905367
  couplings: []
  command_limits:
  - -0.2476224002188724
  - 1.0
  transmission: rocker
  lever_mm: 22.899230290044688
  half_range_deg: 16.03049127403561
  stroke_mm: 7.889
  rotation_range_deg: 7.674
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1450.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.011277014547779116
    - -0.004824865906290203
    - -0.006712568442738562
    translation_m:
    - -0.0006597382418221514
    - -0.0041036297781187
    - 0.0016417499258531115
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 8.386544953423172e-05
      - -0.0013304300149442898
      - -0.0006450631741218716
      translation_m:
      - 5.435261411913546e-06
      - -9.48172703698202e-06
      - 6.458762737304043e-06
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.1162480362816242
  transmission: rocker
  lever_mm: 14.526063100229024
  half_range_deg: 17.917164778737483
  stroke_mm: 4.988
  rotation_range_deg: 0.894
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1471.0
    max_pulse_us: 1705.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.011549537776247688
    - 0.0047364055914807775
    - 0.006404646300169663
    translation_m:
    - 0.0006599856111287799
    - -0.004104189115406193
    - 0.0016422441632292914
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 3.5950460311253035e-05
      - 0.00103129246195533
      - 0.0006476360913950556
      translation_m:
      - -6.837841487359474e-07
      - 2.0670099799077057e-05
      - -5.305169265571051e-06
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.09951887217584356
  transmission: rocker
  lever_mm: 14.3179055275839
  half_range_deg: 18.189774187706206
  stroke_mm: 4.914
  rotation_range_deg: 0.884
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1292.0
    max_pulse_us: 1526.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.004006234244289458
    - 0.05690694252111162
    - -0.02414586886858069
    translation_m:
    - -0.002846682425985495
    - 0.005259851046203407
    - 0.0047795899948182745
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.006578770617045191
      - -0.009702102408415486
      - -0.02261677870074301
      translation_m:
      - 0.0005714223603659971
      - -0.008341865535851568
      - 0.008262087920669313
    lever_mm: 35.152614621196015
  command_limits:
  - -0.023769237235307182
  - 1.0
  transmission: rocker
  lever_mm: 22.895148477526714
  half_range_deg: 19.535652442546603
  stroke_mm: 7.838
  rotation_range_deg: 3.634
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1277.0
    max_pulse_us: 1511.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: cheek_left_0.a1
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.00652502991678699
    - 0.02494171938247626
    - 0.004771248491866666
    translation_m:
    - -0.00016078196628454576
    - -0.003418849760593195
    - 0.003168403926227481
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0031469544525669487
      - -0.004323921465699009
      - -0.008700069180668745
      translation_m:
      - 0.00023241604948285604
      - -0.0033413047652166026
      - 0.0032993797589452828
    lever_mm: 25.87063980142229
  command_limits:
  - -1.0
  - 0.9101026436387415
  transmission: rocker
  lever_mm: 25.664370544734204
  half_range_deg: 10.470641494898956
  stroke_mm: 8.909
  rotation_range_deg: 2.869
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - -0.006159481238400333
    - 0.01589103422857256
    - -0.035665452383337244
    translation_m:
    - -0.0023989097802287955
    - -0.013602534871590409
    - 0.0030588071302954903
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005597871764250841
      - 0.030825292165899767
      - -0.009139229544195191
      translation_m:
      - 0.00014429755186786525
      - -3.883779270730278e-05
      - -0.000421266399351948
    lever_mm: 1.3370260532006524
  command_limits:
  - -1.0
  - 0.024025908035245572
  transmission: rocker
  lever_mm: 42.31691047244415
  half_range_deg: 19.5307558559462
  stroke_mm: 14.487
  rotation_range_deg: 2.319
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1489.0
    max_pulse_us: 1723.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.012243666530128091
    - -0.17750681389063447
    - -0.05614677541143212
    translation_m:
    - 0.018211662477111222
    - 0.0034316669946316226
    - -0.0026952390093007345
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.008163591864274566
      - 0.03168748335180966
      - -0.015218363625041614
      translation_m:
      - 0.002577071850880751
      - -0.0010913352415132017
      - -0.002024778868164943
    lever_mm: 17.679964170156662
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0011883948293693392
      - -0.016925644109386236
      - -0.01264958125309978
      translation_m:
      - 0.002021725420317988
      - 0.0009785045585356993
      - 0.0033557467379171013
    lever_mm: 20.667889895865965
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010982828545814604
      - 0.0039269778491067085
      - 0.01613224575700753
      translation_m:
      - -0.00367880627145726
      - -0.0023018346363813946
      - 0.002332397242142749
    lever_mm: 25.21610451181822
  command_limits:
  - -1.0
  - 0.7751245643982204
  transmission: rocker
  lever_mm: 95.85067387718581
  half_range_deg: 11.266814961112399
  stroke_mm: 33.243
  rotation_range_deg: 18.976
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1369.0
    max_pulse_us: 1603.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.07286345328540275
    - -0.28554671183876035
    - -0.5584444291108474
    translation_m:
    - -0.001903804438218945
    - 0.02542746318836082
    - -0.01331134129715818
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.006815031284935526
      - -0.01701687473505597
      - 0.11672041418302788
      translation_m:
      - -0.00042675590889192436
      - 0.0006472854056052201
      - 0.006951047312372119
    lever_mm: 31.253821600685026
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0017288028013433521
      - 0.020644957525986746
      - 0.04441266212113033
      translation_m:
      - 0.0017292334209339398
      - 0.005648020253869669
      - -0.0034863665850855268
    lever_mm: 30.649643859049064
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.004765183579498626
      - -0.04195976243971557
      - 0.02234942043407157
      translation_m:
      - 0.002148827617555609
      - -0.002163811138321665
      - 0.0014997230645083129
    lever_mm: 15.185698862255611
  command_limits:
  - -1.0
  - 0.5466144928827329
  transmission: rocker
  lever_mm: 128.53415140728885
  half_range_deg: 12.931470700705788
  stroke_mm: 44.487
  rotation_range_deg: 55.954
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1416.0
    max_pulse_us: 1649.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.010817536635669313
    - 0.1700099054787934
    - 0.06069872261467502
    translation_m:
    - -0.018710262200700822
    - 0.003583687059334792
    - -0.0022683347043172108
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.005941606799264208
      - -0.02930456922893522
      - 0.015480109438456818
      translation_m:
      - -0.0021559602055329047
      - -0.0009739045509380981
      - -0.0013698210908599363
    lever_mm: 13.93123619462764
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.002055708121819271
      - 0.016088873529538444
      - 0.016725335716113718
      translation_m:
      - -0.0022976425559110337
      - 0.0007363803440612068
      - 0.003281714687285129
    lever_mm: 20.757616094218264
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.012206488135224913
      - -0.005853380485066135
      - -0.01779269876578135
      translation_m:
      - 0.0037700600399172353
      - -0.0015107044766676796
      - 0.001854662536743001
    lever_mm: 22.75371270004735
  command_limits:
  - -0.9999999999999999
  - 0.7673410011781269
  transmission: rocker
  lever_mm: 97.76892188004446
  half_range_deg: 11.316435247452418
  stroke_mm: 33.906
  rotation_range_deg: 18.313
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1369.0
    max_pulse_us: 1602.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.0742957512000109
    - -0.3055648120987452
    - -0.5984686223895497
    translation_m:
    - -0.0015400692383577385
    - -0.027725058185126706
    - 0.01338822967410105
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004394657021733333
      - -0.02326079864373625
      - 0.123153905795556
      translation_m:
      - -0.0010698699604842314
      - -0.0003178345285555694
      - -0.007984223362229903
    lever_mm: 35.28787476216462
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.006263813324458591
      - -0.048346692292823526
      - 0.02277894409606962
      translation_m:
      - 0.0011836703217340862
      - 0.0037124614959895674
      - -0.0025734278674034144
    lever_mm: 20.439884455978895
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0025977944887094
      - 0.030409626004750667
      - 0.051327418650258694
      translation_m:
      - 0.0015538475927043304
      - -0.0070370010281679265
      - 0.004050314923243321
    lever_mm: 36.18466715165186
  command_limits:
  - -0.5144176465023363
  - 1.0
  transmission: rocker
  lever_mm: 134.93355663946195
  half_range_deg: 13.206396561867548
  stroke_mm: 46.685
  rotation_range_deg: 58.661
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
    - 0.03780922620389332
    - -0.02901269209046634
    - 0.019148742090132644
    translation_m:
    - 0.000339478813795733
    - -0.005628244013217966
    - -0.003397785690259807
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.03586886544406879
      - -0.11961027883574951
      - -0.13628335516846482
      translation_m:
      - 0.0004006481726767423
      - 0.00010904232138584742
      - -0.004960774076219573
    lever_mm: 28.401056010815363
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03625136229184816
      - -0.02659844582286733
      - 0.008642100309304972
      translation_m:
      - 0.002686555681441879
      - -0.0008080919862215296
      - 0.0033108850518307237
    lever_mm: 24.758461280752392
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.002716163735430795
      - 0.021611583617382787
      - -0.03137276089584812
      translation_m:
      - 0.0009154246196379507
      - 0.0001074611343119706
      - -0.0004039785001231424
    lever_mm: 5.741427697622261
  command_limits:
  - -0.9811945441274702
  - 1.0
  transmission: rocker
  lever_mm: 37.55779495048279
  half_range_deg: 10.094919784269909
  stroke_mm: 13.042
  rotation_range_deg: 5.83
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1384.0
    max_pulse_us: 1618.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - -0.034767686243414496
    - -0.024219671321555787
    - 0.02238395666360325
    translation_m:
    - 0.00019389995281676275
    - 0.005821905267404434
    - 0.003173133380840528
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.036201588374594064
      - -0.04749060859194123
      - 0.014282912498670836
      translation_m:
      - 0.0019892706625073407
      - 0.0005460474153422386
      - -0.003987191299549035
    lever_mm: 24.690541572127344
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.034388658673736416
      - -0.09261386486989881
      - -0.14037231813657566
      translation_m:
      - 0.001022572748803774
      - -0.0002778439995858445
      - 0.004110107561022768
    lever_mm: 23.344648150036097
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.001966859029622263
      - 0.022086676608500576
      - -0.033020182715981374
      translation_m:
      - 0.0010422960495147405
      - -0.00021228776457213832
      - 0.000423698236100016
    lever_mm: 6.2973242243920895
  command_limits:
  - -1.0
  - 0.909172192728027
  transmission: rocker
  lever_mm: 36.48305192410489
  half_range_deg: 10.475744448918402
  stroke_mm: 12.664
  rotation_range_deg: 5.242
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1389.0
    max_pulse_us: 1622.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.22218349444890426
    - 0.06277189851986383
    - 0.1655665320488639
    translation_m:
    - 0.014074281826348622
    - 0.004303950286576702
    - 0.004488831220667734
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.016262591127156924
      - -0.02165041725653187
      - -0.018367819293371668
      translation_m:
      - 0.004036809498499418
      - -0.0003615898392364309
      - -0.004368250226752779
    lever_mm: 31.05338011330656
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.014893484256301605
      - 0.010470501676718225
      - 0.014097591055189285
      translation_m:
      - 4.7626186991172974e-05
      - 0.003182531475269968
      - -0.009602593371999785
    lever_mm: 52.719168017550864
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010023172356034208
      - -0.011940227144264797
      - -0.007819499487726946
      translation_m:
      - 0.002919939555084354
      - 0.0013457274903648645
      - -0.0053165828455484405
    lever_mm: 32.378417312546354
  command_limits:
  - -0.8077982697478246
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 80.18587523895398
  half_range_deg: 11.063181293336376
  stroke_mm: 27.817
  rotation_range_deg: 29.428
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1395.0
    max_pulse_us: 1628.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.22188321195520622
    - 0.060924165281192696
    - 0.1640714743819833
    translation_m:
    - 0.014010308942352093
    - -0.0046402612391133816
    - -0.004259306797253121
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015532580599124532
      - 0.01020610755309192
      - 0.014815969958728772
      translation_m:
      - -0.00023959239700749573
      - -0.0033950368215077986
      - 0.00937124583755271
    lever_mm: 51.95182809057512
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.017121510365242842
      - -0.021932896230607176
      - -0.01927446198439106
      translation_m:
      - 0.004041432504952284
      - 0.0005595851674744827
      - 0.00426144574837864
    lever_mm: 30.741677838847888
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01053980498163728
      - -0.011258030707251258
      - -0.004970079844084382
      translation_m:
      - 0.0029529266320856683
      - -0.00039060993414195627
      - 0.004726337727570729
    lever_mm: 29.110539879658102
  command_limits:
  - -0.9999999999999999
  - 0.8076062301594472
  transmission: rocker
  lever_mm: 80.04247937217053
  half_range_deg: 11.064356642672017
  stroke_mm: 27.767
  rotation_range_deg: 29.268
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1395.0
    max_pulse_us: 1628.0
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
