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
    - -0.14
    - 0.14
    y:
    - -3.03
    - 1.49
    z:
    - -16.5
    - 19.47
  rotation_bounds_deg:
    x:
    - -2.26
    - 19.44
    y:
    - -5.0
    - 5.0
    z:
    - -0.03
    - 0.04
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
    - -27.9
    - 27.93
    y:
    - -27.41
    - 27.43
    z:
    - -0.15
    - 0.15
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
    - -27.9
    - 27.93
    y:
    - -27.43
    - 27.41
    z:
    - -0.15
    - 0.15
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
    - -0.71
    - 1.47
    y:
    - -3.89
    - 8.05
    z:
    - -0.09
    - 0.18
  rotation_bounds_deg:
    x:
    - -1.22
    - 2.53
    y:
    - -4.8
    - 2.32
    z:
    - -7.83
    - 16.21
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
    - -1.47
    - 0.71
    y:
    - -3.89
    - 8.05
    z:
    - -0.09
    - 0.18
  rotation_bounds_deg:
    x:
    - -1.23
    - 2.53
    y:
    - -2.32
    - 4.8
    z:
    - -16.19
    - 7.82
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
    - -0.82
    - 0.9
    y:
    - -3.05
    - 3.34
    z:
    - -3.94
    - 4.32
  rotation_bounds_deg:
    x:
    - -6.39
    - 5.83
    y:
    - -7.51
    - 6.85
    z:
    - -2.03
    - 2.22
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
    - -0.9
    - 0.82
    y:
    - -3.05
    - 3.34
    z:
    - -3.93
    - 4.31
  rotation_bounds_deg:
    x:
    - -6.4
    - 5.83
    y:
    - -6.85
    - 7.51
    z:
    - -2.22
    - 2.03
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
    - -2.46
    - 0.6
    y:
    - -13.21
    - 3.21
    z:
    - -2.88
    - 11.83
  rotation_bounds_deg:
    x:
    - -7.97
    - 32.8
    y:
    - -6.35
    - 26.13
    z:
    - -9.47
    - 38.95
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
    - -0.6
    - 2.45
    y:
    - -13.2
    - 3.21
    z:
    - -2.88
    - 11.83
  rotation_bounds_deg:
    x:
    - -7.96
    - 32.72
    y:
    - -26.04
    - 6.33
    z:
    - -38.88
    - 9.45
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
    - -0.55
    - 0.1
    y:
    - -0.59
    - 3.26
    z:
    - -0.68
    - 3.72
  rotation_bounds_deg:
    x:
    - -0.66
    - 3.64
    y:
    - -2.95
    - 0.54
    z:
    - -0.39
    - 2.17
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
    - 0.66
    y:
    - -1.15
    - 3.58
    z:
    - -1.07
    - 3.33
  rotation_bounds_deg:
    x:
    - -0.99
    - 3.1
    y:
    - -0.85
    - 2.67
    z:
    - -2.26
    - 0.73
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
    - 0.58
    y:
    - -0.3
    - 3.58
    z:
    - -1.42
    - 0.12
  rotation_bounds_deg:
    x:
    - -0.75
    - 0.07
    y:
    - -0.05
    - 0.61
    z:
    - -0.08
    - 0.9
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
    - -0.57
    - 0.05
    y:
    - -0.31
    - 3.56
    z:
    - -1.41
    - 0.13
  rotation_bounds_deg:
    x:
    - -0.81
    - 0.07
    y:
    - -0.69
    - 0.06
    z:
    - -1.02
    - 0.09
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
    - -2.84
    - 0.46
    y:
    - -3.41
    - 7.87
    z:
    - -3.39
    - 7.3
  rotation_bounds_deg:
    x:
    - -0.72
    - 0.9
    y:
    - -2.05
    - 4.76
    z:
    - -2.06
    - 0.73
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
    - -0.24
    - 2.61
    y:
    - -0.45
    - 4.98
    z:
    - -0.38
    - 4.12
  rotation_bounds_deg:
    x:
    - -0.1
    - 1.01
    y:
    - -3.38
    - 0.31
    z:
    - -0.11
    - 1.16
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
    - -22.37
    - 24.22
    y:
    - -31.62
    - 15.74
    z:
    - -9.53
    - 16.79
  rotation_bounds_deg:
    x:
    - -14.3
    - 9.23
    y:
    - -20.62
    - 33.69
    z:
    - -16.97
    - 36.29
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
    - -24.16
    - 22.37
    y:
    - -31.37
    - 15.75
    z:
    - -9.63
    - 16.85
  rotation_bounds_deg:
    x:
    - -14.15
    - 9.24
    y:
    - -33.46
    - 20.61
    z:
    - -35.76
    - 16.91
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
    - -0.84
    - 0.57
    y:
    - -4.18
    - 6.18
    z:
    - -2.48
    - 3.67
  rotation_bounds_deg:
    x:
    - -0.32
    - 0.47
    y:
    - -1.46
    - 2.16
    z:
    - -1.09
    - 0.74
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
    - -0.57
    - 0.84
    y:
    - -4.2
    - 6.23
    z:
    - -2.48
    - 3.67
  rotation_bounds_deg:
    x:
    - -0.34
    - 0.5
    y:
    - -2.18
    - 1.47
    z:
    - -0.75
    - 1.11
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
    - -19.34
    - 19.12
    y:
    - -3.83
    - 3.78
    z:
    - -5.0
    - 4.94
  rotation_bounds_deg:
    x:
    - -11.61
    - 11.74
    y:
    - -9.88
    - 9.99
    z:
    - -15.29
    - 15.12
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
    - -19.1
    - 19.3
    y:
    - -3.84
    - 3.8
    z:
    - -5.02
    - 4.97
  rotation_bounds_deg:
    x:
    - -11.63
    - 11.75
    y:
    - -9.98
    - 9.88
    z:
    - -15.15
    - 15.31
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -1.8037359659175064e-06
    - -0.08716196196152966
    - 0.0004912989512456912
    translation_m:
    - 0.00013122669801865744
    - -4.2833992320397154e-07
    - -3.56228740473121e-08
  command_limits:
  - -1.0
  - 0.9999924943473375
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00003752840415
  stroke_mm: 0.262
  rotation_range_deg: 9.988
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
    - 0.17591104928105306
    - -1.3752762107281711e-05
    - -1.9471949364289375e-05
    translation_m:
    - 2.1466560200581597e-06
    - 0.001478562003578323
    - -0.01644566809725655
  command_limits:
  - -0.22083982905174346
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.38216539473036
  stroke_mm: 20.159
  rotation_range_deg: 12.305
  servo:
    board: 0
    channel: 1
    min_pulse_us: 1312.0
    max_pulse_us: 1546.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: jaw.a2
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.16336954029786124
    - -3.748788976593091e-05
    - -4.0404627262815834e-05
    translation_m:
    - 4.105102709859139e-06
    - 0.0026968897257707834
    - -0.015836007349878115
  command_limits:
  - -1.0
  - 0.0029836199599486855
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.940505110939544
  stroke_mm: 16.112
  rotation_range_deg: 9.388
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
    - -0.47853978856563384
    - 0.0072054121822258885
    - 4.345276424216901e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  command_limits:
  - -0.9999999999999999
  - 0.9989495794915217
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.005254862450036
  stroke_mm: 0.0
  rotation_range_deg: 54.814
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
    - 0.008803610172684202
    - 0.47144911440126963
    - 0.0024835578387906875
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  command_limits:
  - -0.9993034586575061
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003483920059647
  stroke_mm: 0.0
  rotation_range_deg: 54.015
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
    - 0.4785439704894087
    - 0.0071208809618578195
    - 5.1890077894856526e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  command_limits:
  - -0.9989473776901295
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.005265883042338
  stroke_mm: 0.0
  rotation_range_deg: 54.814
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
    - -0.00875301104576867
    - 0.4714809836825653
    - 0.0024945281946826543
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  command_limits:
  - -1.0
  - 0.9993094739410202
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003453822772213
  stroke_mm: 0.0
  rotation_range_deg: 54.019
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
    - 0.04401654016129307
    - -0.08376431104848361
    - 0.28290477936664615
    translation_m:
    - 0.001464674647696298
    - 0.008044640133160927
    - 0.00017828632883560392
  command_limits:
  - -0.4830311167265312
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 35.07128230463874
  half_range_deg: 13.485893704068499
  stroke_mm: 12.129
  rotation_range_deg: 25.348
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1345.0
    max_pulse_us: 1578.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - -0.04415070657456534
    - -0.08361172289887331
    - 0.2824130382074739
    translation_m:
    - 0.0014636974800368886
    - -0.008045020621298606
    - -0.00017780140976799411
  command_limits:
  - -0.9999999999999999
  - 0.48276695396670194
  transmission: rocker
  lever_mm: 35.06596036556113
  half_range_deg: 13.488296287218938
  stroke_mm: 12.128
  rotation_range_deg: 25.302
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1345.0
    max_pulse_us: 1578.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.11151423361051534
    - -0.13094355663479149
    - 0.038667466490447264
    translation_m:
    - 0.0008948876495601348
    - 0.0033384799860389754
    - 0.004310464305938524
  command_limits:
  - -0.9117972393874004
  - 1.0
  transmission: rocker
  lever_mm: 30.42900907774965
  half_range_deg: 10.46136043506822
  stroke_mm: 10.563
  rotation_range_deg: 19.31
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - 0.11154194788650108
    - -0.13104576864779127
    - 0.03873325172853206
    translation_m:
    - 0.000893666215370252
    - -0.0033374696107762456
    - -0.004308349755113653
  command_limits:
  - -0.9999999999999999
  - 0.9119914570929184
  transmission: rocker
  lever_mm: 30.418527473413498
  half_range_deg: 10.460297783133896
  stroke_mm: 10.559
  rotation_range_deg: 19.324
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1378.0
    max_pulse_us: 1611.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.572417718264616
    - -0.4560429212609959
    - -0.6797475156685828
    translation_m:
    - 0.002456975428892375
    - 0.013202766816962272
    - -0.011823563557973333
  command_limits:
  - -0.9999999999999999
  - 0.24297241087110855
  transmission: rocker
  lever_mm: 64.55829922347425
  half_range_deg: 16.090461723107325
  stroke_mm: 22.24
  rotation_range_deg: 71.135
  servo:
    board: 0
    channel: 11
    min_pulse_us: 1451.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_0.a0
  module: face
  control_point: eyelid_right_0
  pose_per_unit:
    rotation_rad:
    - 0.5710659264396684
    - -0.4543276670601421
    - -0.6785434837351368
    translation_m:
    - 0.0024478464102850833
    - -0.013199636927271535
    - 0.011824054404975373
  command_limits:
  - -0.243045100148317
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 64.5502968871781
  half_range_deg: 16.089520804686533
  stroke_mm: 22.237
  rotation_range_deg: 70.97
  servo:
    board: 0
    channel: 12
    min_pulse_us: 1451.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_1.a0
  module: face
  control_point: eyelid_left_1
  pose_per_unit:
    rotation_rad:
    - -0.06344572206267404
    - 0.05138289526779722
    - -0.037719247643030064
    translation_m:
    - 0.0005419502530859418
    - -0.0032581901995073536
    - -0.003717024277027163
  command_limits:
  - -1.0
  - 0.1803327237858954
  transmission: rocker
  lever_mm: 17.061656022879337
  half_range_deg: 16.944374748715234
  stroke_mm: 5.869
  rotation_range_deg: 6.082
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1461.0
    max_pulse_us: 1694.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - -0.053976625251015355
    - -0.04647076993262348
    - 0.03943108522703354
    translation_m:
    - -0.0006560819975511771
    - -0.0035776777003193655
    - -0.0033293150548009695
  command_limits:
  - -1.0
  - 0.31915673916669585
  transmission: rocker
  lever_mm: 18.853949595282636
  half_range_deg: 15.161200641429382
  stroke_mm: 6.505
  rotation_range_deg: 6.153
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1326.0
    max_pulse_us: 1559.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - -0.013075576066094706
    - 0.010526233845592224
    - 0.01567334237122848
    translation_m:
    - 0.0005722737349331749
    - 0.0035711259429206904
    - -0.0014154468261490128
  command_limits:
  - -0.08151662488471369
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 12.244740483663387
  half_range_deg: 18.49254975819899
  stroke_mm: 4.2
  rotation_range_deg: 1.423
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1289.0
    max_pulse_us: 1522.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.014107474927396802
    - 0.011941650267967854
    - 0.017738256301658303
    translation_m:
    - 0.0005678558225086455
    - -0.0035546504403847416
    - 0.0014073923686272645
  command_limits:
  - -0.9999999999999999
  - 0.08627567135997283
  transmission: rocker
  lever_mm: 12.237424193830854
  half_range_deg: 18.411532659072464
  stroke_mm: 4.199
  rotation_range_deg: 1.594
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1290.0
    max_pulse_us: 1523.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - 0.0037174844601589705
    - 0.050950796697003656
    - -0.025839675484877946
    translation_m:
    - -0.0026093056114704473
    - 0.00498899956803412
    - 0.00420599841551722
  command_limits:
  - -0.0898420934629636
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 22.321448255067704
  half_range_deg: 18.35128237380718
  stroke_mm: 7.659
  rotation_range_deg: 3.575
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1291.0
    max_pulse_us: 1524.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a1
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.012211428970147174
    - 0.03203427542254266
    - 0.010268431157154678
    translation_m:
    - -0.00022392077409171885
    - -0.0029566929791748076
    - 0.00309104579819053
  command_limits:
  - -0.971422851128278
  - 1.0
  transmission: rocker
  lever_mm: 24.317756731128785
  half_range_deg: 10.14495697285525
  stroke_mm: 8.444
  rotation_range_deg: 4.042
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1385.0
    max_pulse_us: 1618.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.01761657974139291
    - -0.05886506681997457
    - 0.020240332011653563
    translation_m:
    - 0.0026044948172416075
    - 0.004979507603784289
    - 0.00411732088401915
  command_limits:
  - -0.08986519037473786
  - 1.0
  transmission: rocker
  lever_mm: 22.12721112260457
  half_range_deg: 18.350893465203
  stroke_mm: 7.592
  rotation_range_deg: 4.04
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1291.0
    max_pulse_us: 1524.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.08339937470252066
    - -0.22401143978695315
    - 0.02624142967458606
    translation_m:
    - 0.019189171747549576
    - 0.003916171703883723
    - -0.004712449445854241
  command_limits:
  - -1.0
  - 0.8874186413809884
  transmission: rocker
  lever_mm: 109.5414086344176
  half_range_deg: 10.596483239863723
  stroke_mm: 38.02
  rotation_range_deg: 26.005
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1377.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.1754181559706189
    - 0.36389022585381686
    - 0.6099465097805472
    translation_m:
    - 0.007184366167713725
    - -0.027697821357456576
    - 0.012069824805769144
  command_limits:
  - -0.4424538824452134
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 129.59401531574161
  half_range_deg: 13.865261304643223
  stroke_mm: 44.797
  rotation_range_deg: 60.463
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1340.0
    max_pulse_us: 1574.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.08446694052052897
    - -0.223956721752887
    - 0.027073450742056793
    translation_m:
    - 0.019184239864400116
    - -0.003937351875430159
    - 0.004756082786551457
  command_limits:
  - -0.8881014281914896
  - 1.0
  transmission: rocker
  lever_mm: 109.63326274279126
  half_range_deg: 10.592651274649434
  stroke_mm: 38.052
  rotation_range_deg: 26.059
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1390.0
    max_pulse_us: 1623.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.17183693087647847
    - 0.3600120291073934
    - 0.6000448597372597
    translation_m:
    - 0.007113413123829143
    - 0.02742493731750815
    - -0.012089095259396068
  command_limits:
  - -0.9999999999999999
  - 0.44650465305911685
  transmission: rocker
  lever_mm: 128.89618779742545
  half_range_deg: 13.826433228336546
  stroke_mm: 44.558
  rotation_range_deg: 59.718
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1426.0
    max_pulse_us: 1659.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - 0.008128768265982184
    - 0.03764517759641605
    - -0.0189607347583784
    translation_m:
    - -0.0008381589229322331
    - 0.0061753391505976985
    - 0.0036654088455402444
  command_limits:
  - -0.6762443856248159
  - 1.0
  transmission: rocker
  lever_mm: 34.971174479493655
  half_range_deg: 11.931434444473949
  stroke_mm: 12.119
  rotation_range_deg: 4.123
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1405.0
    max_pulse_us: 1638.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.008629482619029643
    - -0.037884701739809686
    - 0.019353447735736506
    translation_m:
    - 0.0008350838257264046
    - 0.006221075746345066
    - 0.0036688526384254013
  command_limits:
  - -0.6750244162957924
  - 1.0
  transmission: rocker
  lever_mm: 35.141786498748694
  half_range_deg: 11.940124457545938
  stroke_mm: 12.178
  rotation_range_deg: 4.166
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1362.0
    max_pulse_us: 1595.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - 0.20483454245946947
    - 0.1742856661669598
    - -0.26681125003054074
    translation_m:
    - -0.019339497336061495
    - -0.0038235756782139447
    - -0.004997565682468845
  command_limits:
  - -0.9884782415857434
  - 1.0
  transmission: rocker
  lever_mm: 116.45083981169785
  half_range_deg: 10.057942592346741
  stroke_mm: 40.441
  rotation_range_deg: 43.162
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1384.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.20492763781457266
    - -0.17416568475331384
    - 0.2670812958656634
    translation_m:
    - 0.019295488580169728
    - -0.0038331894314170595
    - -0.005014606286639033
  command_limits:
  - -0.9898250807271536
  - 1.0
  transmission: rocker
  lever_mm: 116.32361128206668
  half_range_deg: 10.051134742301711
  stroke_mm: 40.397
  rotation_range_deg: 43.212
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1383.0
    max_pulse_us: 1616.0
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
