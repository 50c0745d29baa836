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
    - -7.32
    - 8.34
  rotation_bounds_deg:
    x:
    - -2.31
    - 19.72
    y:
    - -5.0
    - 4.96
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
    - 1.19
  rotation_bounds_deg:
    x:
    - -5.09
    - 3.03
    y:
    - -3.9
    - 6.91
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
    - 22.9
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
    - -5.77
    - 22.98
    y:
    - -14.58
    - 3.66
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
    - 0.21
    y:
    - -1.11
    - 3.76
    z:
    - -1.42
    - 4.59
  rotation_bounds_deg:
    x:
    - -0.73
    - 2.4
    y:
    - -1.75
    - 0.74
    z:
    - -0.64
    - 0.39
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
    - -1.1
    - 3.75
    z:
    - -1.41
    - 4.57
  rotation_bounds_deg:
    x:
    - -0.76
    - 2.41
    y:
    - -0.77
    - 1.82
    z:
    - -0.42
    - 0.65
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
    - -3.79
    - 0.1
    y:
    - -0.56
    - 8.07
    z:
    - -2.2
    - 8.21
  rotation_bounds_deg:
    x:
    - -0.39
    - 0.32
    y:
    - -0.52
    - 3.29
    z:
    - -1.75
    - 0.11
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
    - -0.14
    - 3.79
    y:
    - -0.59
    - 8.08
    z:
    - -2.27
    - 8.21
  rotation_bounds_deg:
    x:
    - -0.39
    - 0.29
    y:
    - -3.27
    - 0.52
    z:
    - -0.11
    - 1.74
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
    - -39.48
    - 39.34
    y:
    - -58.93
    - 40.52
    z:
    - -71.1
    - 75.87
  rotation_bounds_deg:
    x:
    - -48.44
    - 50.48
    y:
    - -89.91
    - 90.0
    z:
    - -78.08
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
    - -31.12
    - 25.11
    y:
    - -51.28
    - 36.05
    z:
    - -44.81
    - 41.04
  rotation_bounds_deg:
    x:
    - -46.45
    - 49.31
    y:
    - -79.46
    - 76.01
    z:
    - -74.46
    - 59.06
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
    - -17.51
    - 20.41
    y:
    - -65.19
    - 75.36
    z:
    - -32.34
    - 28.06
  rotation_bounds_deg:
    x:
    - -15.62
    - 17.79
    y:
    - -11.47
    - 12.88
    z:
    - -10.97
    - 10.13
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
    - -37.36
    - 32.98
    y:
    - -53.95
    - 63.06
    z:
    - -28.38
    - 24.52
  rotation_bounds_deg:
    x:
    - -16.62
    - 19.47
    y:
    - -18.5
    - 18.82
    z:
    - -7.98
    - 9.98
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
    - -27.21
    - 25.49
    y:
    - -33.65
    - 40.04
    z:
    - -22.4
    - 20.07
  rotation_bounds_deg:
    x:
    - -16.24
    - 17.18
    y:
    - -15.56
    - 15.82
    z:
    - -22.34
    - 23.05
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
    - -33.69
    - 39.78
    y:
    - -43.56
    - 54.43
    z:
    - -45.12
    - 36.73
  rotation_bounds_deg:
    x:
    - -16.61
    - 17.87
    y:
    - -16.07
    - 15.32
    z:
    - -23.07
    - 21.59
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.297843441890055
    - 0.00024545191257488474
    - 9.94383539062971e-05
    translation_m:
    - -3.505715904935329e-06
    - 0.0004535210852329156
    - -0.007256869381196204
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.005892015111493036
      - 0.026872100775651768
      - 0.07956889380358174
      translation_m:
      - 0.003581334617075301
      - -0.0018045012982345167
      - -0.0023048104840982337
    lever_mm: 15.271177660699163
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.027947909645119683
      - -0.05377549726075055
      - -0.12938754453615575
      translation_m:
      - -0.006661852673015309
      - 0.0006003736860729883
      - -0.009111735593409782
    lever_mm: 37.31884276181771
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0016204383861802441
      - 0.01095854606115472
      - 0.04033103565868219
      translation_m:
      - -0.0029482346942540077
      - 0.018431847947111467
      - -0.005517004228065974
    lever_mm: 64.2634329289465
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.005960070219542658
      - -0.02773296795643235
      - -0.046091617095883865
      translation_m:
      - 0.006601476250525942
      - 0.021064077552227074
      - -0.01051708774917882
    lever_mm: 80.72937779507889
  command_limits:
  - -0.13437027556862313
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.630927423565154
  stroke_mm: 8.248
  rotation_range_deg: 19.358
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
    - 0.0001487931306679675
    - 0.0863315122897214
    - -0.00026922303153682563
    translation_m:
    - -0.00014151346839147248
    - 1.0052133933953735e-05
    - -4.380831162608725e-05
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.04058602232630583
      - 0.37107540386531634
      - -0.2106899974365943
      translation_m:
      - 0.007496517366889008
      - 0.006786608654900539
      - 0.01583750012707526
    lever_mm: 108.18802110688144
  command_limits:
  - -1.0
  - 0.9995881576277192
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00205963598409
  stroke_mm: 0.297
  rotation_range_deg: 9.891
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
    - 0.0460219513156802
    - -0.0008787927002578475
    - 2.3185835187213228e-05
    translation_m:
    - -2.143193171620495e-06
    - -0.0012888507408547218
    - 0.007315088465245471
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.011234384625013858
      - -0.017277405883152464
      - -0.0456266063706753
      translation_m:
      - -0.001281531594442687
      - -0.0034442972856146225
      - 0.0037114889378579282
    lever_mm: 15.30313827071675
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.09864161637702581
      - 0.10111484843668073
      - 0.12119451480142412
      translation_m:
      - 0.0012512899154990507
      - 0.001104533627974964
      - 0.0008704820310863733
    lever_mm: 5.5152709500552985
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.01334574301419434
      - 0.01781335580584781
      - 0.01345742991649989
      translation_m:
      - 0.0004829709033732205
      - 0.0015963542596380204
      - 0.0007278546710878665
    lever_mm: 5.33160068126159
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.003755581775670122
      - -0.03359130809340527
      - 0.006893872338101864
      translation_m:
      - 0.0018460856697000369
      - 0.0007237349618224741
      - 0.0008261639582740522
    lever_mm: 6.293748229716164
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0007276800799054773
      - 0.0011176606537070528
      - -0.015813924118684628
      translation_m:
      - -0.00282070141478499
      - 0.00308448551265837
      - -0.0013562689184351607
    lever_mm: 12.87486826749149
  command_limits:
  - -0.0021744282195156886
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.95660579319752
  stroke_mm: 7.444
  rotation_range_deg: 2.643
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
    - -0.4614498056252841
    - 0.09468533085372421
    - 0.00022993709248445696
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9998409787937715
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000795169255529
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
    - 0.09426815071839838
    - 0.4585984579931981
    - 0.0001973822496842242
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999924855813443
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000037572234445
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
    - -0.4614015573600104
    - -0.09479449769811707
    - -0.00022972580767746138
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.999841394808525
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00079308885138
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
    - 0.09438017560878362
    - -0.45854962096537083
    - -0.00019827448719804625
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999925727053777
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000037136611024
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
    - -0.014919521538571958
    - 0.031849921072955034
    - -0.0424949385727996
    translation_m:
    - -0.0006343686138010823
    - -0.007921148799062092
    - -0.00011439362943276143
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.002871488470104521
      - 0.013445457715568996
      - 0.01566601520502169
      translation_m:
      - -0.0007766972946308587
      - -0.00030828655518209627
      - -0.000855597819147384
    lever_mm: 5.250759241567855
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.002964299291428372
      - 0.01989379600977858
      - -0.005251529682282893
      translation_m:
      - -2.838871323738275e-05
      - 0.00027628521854167724
      - 0.0004060961573054376
    lever_mm: 2.1600167741914125
  command_limits:
  - -1.0
  - 0.5190779280085812
  transmission: rocker
  lever_mm: 34.89175743082097
  half_range_deg: 13.165881506960464
  stroke_mm: 12.073
  rotation_range_deg: 4.801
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
    - -0.014698424997749617
    - -0.03136377467008168
    - 0.042443031075575205
    translation_m:
    - 0.000636201577455181
    - -0.007916181140538454
    - -0.00011640226848206851
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0029133729433880504
      - -0.01352428123525958
      - -0.015575177482495569
      translation_m:
      - 0.0007768363029978984
      - -0.0003070534259780529
      - -0.0008532771968457672
    lever_mm: 5.236426766763334
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0035004797698844703
      - -0.020920025369737166
      - 0.0057828362844618815
      translation_m:
      - 2.5506003824993967e-05
      - 0.00026400533642481947
      - 0.0003929768748207279
    lever_mm: 2.0791168688886774
  command_limits:
  - -1.0
  - 0.5172931199379117
  transmission: rocker
  lever_mm: 34.830544683257514
  half_range_deg: 13.181368673719689
  stroke_mm: 12.051
  rotation_range_deg: 4.763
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
    - -0.021515939847281812
    - -0.03821724191001088
    - 0.02087432106010259
    translation_m:
    - 0.0006668948745174669
    - 0.00310658053958265
    - 0.0042938109808195405
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.022404408040552125
      - 0.016404118799143913
      - 0.001299590362073894
      translation_m:
      - 0.000318715261409786
      - -0.00026686078279931533
      - 0.0006868104902607004
    lever_mm: 4.3126156661351365
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0037176835841429643
      - 0.02012896031589561
      - -0.008485475023945484
      translation_m:
      - 0.0005636556819372443
      - 0.0004910630360906931
      - 0.00020768713690522933
    lever_mm: 4.167936118850342
  command_limits:
  - -0.8642105373916069
  - 1.0
  transmission: rocker
  lever_mm: 28.694426830141644
  half_range_deg: 10.7284019690093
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
    - 0.02158311646926966
    - -0.03862068763344167
    - 0.020886474149785218
    translation_m:
    - 0.0006681379309516536
    - -0.003109448194933465
    - -0.0042970926348689835
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.02221505947107259
      - 0.016716097578335462
      - 0.0011924930644563988
      translation_m:
      - 0.00032025100281779696
      - 0.00026283801617354606
      - -0.0006874730123114113
    lever_mm: 4.311286102070791
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0036810716728701573
      - 0.02031720991119904
      - -0.00843709310914624
      translation_m:
      - 0.000563470933312614
      - -0.0004934985848120303
      - -0.00021000118093735166
    lever_mm: 4.178334987501359
  command_limits:
  - -1.0
  - 0.8639788422395733
  transmission: rocker
  lever_mm: 28.71486337658678
  half_range_deg: 10.729735524234798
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
    - -0.3995532425482491
    - -0.2563095509861691
    - -0.42068423894565127
    translation_m:
    - 0.0017613042004428622
    - 0.013143807001891807
    - -0.009293878270198704
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06170274505937938
      - -0.08755391126526173
      - 0.0018579146256884906
      translation_m:
      - -0.0018116672774059154
      - -0.00013510060101177667
      - -0.0003871624154972336
    lever_mm: 6.74443651743022
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0370665838294187
      - 0.01002199522703333
      - 0.0040118512250513876
      translation_m:
      - 0.0006780182914733434
      - -0.003112008699118443
      - -0.003818846530296766
    lever_mm: 18.05559282177885
  command_limits:
  - -1.0
  - 0.2510532914893914
  transmission: rocker
  lever_mm: 58.79846750186979
  half_range_deg: 15.986529219862248
  stroke_mm: 20.259
  rotation_range_deg: 45.465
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
    - -0.4009696636489529
    - 0.2543451469971594
    - 0.41814835897305497
    translation_m:
    - -0.0017373224705614996
    - 0.0131313978075346
    - -0.009305067579634186
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.05964801910280632
      - 0.08595036200995286
      - -0.0029171354939441763
      translation_m:
      - 0.0017930772774574692
      - -0.00015490753113479242
      - -0.000358500975748083
    lever_mm: 6.663582217316387
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.037064423444215726
      - -0.010095864701463118
      - -0.004056984868679965
      translation_m:
      - -0.0006779587157471449
      - -0.003107771848784719
      - -0.003811579615266052
    lever_mm: 18.026770042281566
  command_limits:
  - -1.0
  - 0.25113141012931767
  transmission: rocker
  lever_mm: 58.77940855177554
  half_range_deg: 15.985531046601084
  stroke_mm: 20.253
  rotation_range_deg: 45.355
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
    - -0.00312462937416767
    - 0.0005399032072806798
    - 0.0043574774191774855
    translation_m:
    - 7.555421649047136e-05
    - -0.0005043070472681328
    - -0.0005515532813916795
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005333825812676421
      - 0.008197679891353006
      - 0.016332813180160423
      translation_m:
      - 0.0005506245904366015
      - -0.005320849966972684
      - 0.002083752449907957
    lever_mm: 18.35598667349162
  command_limits:
  - -1.0
  - 0.09740059061324759
  transmission: rocker
  lever_mm: 2.401817729847169
  half_range_deg: 18.22488539834267
  stroke_mm: 0.824
  rotation_range_deg: 0.339
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1475.0
    max_pulse_us: 1708.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.0030480310215664336
    - 0.0006269008254406487
    - 0.004262623815246926
    translation_m:
    - 7.528568134883406e-05
    - 0.0005030733780828677
    - 0.0005504334624048874
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.004852606458849176
      - 0.007629209480422654
      - 0.01622892230049856
      translation_m:
      - 0.0005542909591986615
      - 0.005328875853325456
      - -0.00206627730428133
    lever_mm: 18.354125068104054
  command_limits:
  - -0.09699250317997593
  - 1.0
  transmission: rocker
  lever_mm: 2.3955931455322914
  half_range_deg: 18.23166515908153
  stroke_mm: 0.822
  rotation_range_deg: 0.332
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1475.0
    max_pulse_us: 1708.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.004982974602676661
    - -0.0007500516705439997
    - -0.0009901369684337513
    translation_m:
    - -0.0006796333944789387
    - -0.004191233276109137
    - 0.0016740036570417514
  couplings: []
  command_limits:
  - -1.0
  - 0.06242010703917432
  transmission: rocker
  lever_mm: 14.144319699924598
  half_range_deg: 18.824944922905665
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
    - 0.005008230241018148
    - 0.0007390509633452522
    - 0.0009663149041429822
    translation_m:
    - 0.0006797359560385946
    - -0.004191823182803157
    - 0.001674286667086411
  couplings: []
  command_limits:
  - -1.0
  - 0.06225351882900181
  transmission: rocker
  lever_mm: 14.144229787603555
  half_range_deg: 18.827897150246613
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
    - -0.006247091735631194
    - 0.05657691889051535
    - -0.014091652428915392
    translation_m:
    - -0.003233628014272239
    - 0.002748232681494151
    - 0.00800146119552289
  couplings: []
  command_limits:
  - -0.013638415107683245
  - 1.0
  transmission: rocker
  lever_mm: 26.827903780780897
  half_range_deg: 19.730901771195516
  stroke_mm: 9.181
  rotation_range_deg: 3.406
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1275.0
    max_pulse_us: 1508.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.006262987446860746
    - 0.056326413935695645
    - -0.014017361644955694
    translation_m:
    - -0.003233085976635133
    - -0.002746126606756259
    - -0.008003150968806093
  couplings: []
  command_limits:
  - -1.0
  - 0.02439203012462571
  transmission: rocker
  lever_mm: 27.103217804874074
  half_range_deg: 19.52377548033719
  stroke_mm: 9.279
  rotation_range_deg: 3.427
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1278.0
    max_pulse_us: 1511.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.09161188252890928
    - 0.29255804056777523
    - -0.25726275592930364
    translation_m:
    - -0.0034912038091181744
    - 0.0010083371254611772
    - 0.009006941402250116
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.13113255221549605
      - -0.07369009447216036
      - 0.21323879893067127
      translation_m:
      - 0.00139977975275813
      - -0.0026942376158198226
      - 0.0050697757297674135
    lever_mm: 33.882672778231154
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.057803603164713016
      - -0.003766917238848479
      - -0.02405047641878511
      translation_m:
      - -0.0008860863023200755
      - -0.009238146409114807
      - 0.004401387243338503
    lever_mm: 58.89283683809447
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.04675159058619387
      - 0.014991441103889508
      - -0.008372035730714253
      translation_m:
      - 0.0021048771793869304
      - -0.008835845554992021
      - 0.003764439022963056
    lever_mm: 56.37530494684756
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.04922345414418006
      - 0.024072521686759905
      - 0.07313082087133722
      translation_m:
      - -0.0043994234138138065
      - -0.0018488155236344422
      - 0.0006673862737643113
    lever_mm: 27.628124026824448
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.016500281965982938
      - -0.03211145985924667
      - -0.04377131638623654
      translation_m:
      - 0.001753398583359897
      - -0.004048582804958297
      - 0.00281486280908886
    lever_mm: 30.006955918278184
  command_limits:
  - -1.0
  - 0.9912025867613736
  transmission: rocker
  lever_mm: 55.68782560194928
  half_range_deg: 10.044181407241616
  stroke_mm: 19.339
  rotation_range_deg: 45.659
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1384.0
    max_pulse_us: 1617.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.053973002466344594
    - 0.02496930316175259
    - -0.3236075061230685
    translation_m:
    - 0.00023087171297602892
    - 0.025083343540016307
    - -0.0016338742326200968
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03686302873652812
      - -0.007769089041356089
      - 0.0632326988326382
      translation_m:
      - -0.0012474407584736852
      - 0.0027332780267945835
      - 0.0021369608751429367
    lever_mm: 14.618504788200553
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.014108692207809843
      - -0.016075274828330113
      - 0.038526608397448064
      translation_m:
      - -0.0021483078326874796
      - -0.005607905129306577
      - 0.0012625333569098232
    lever_mm: 24.33125863242276
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0031233015584552406
      - -0.005065052065758053
      - -0.005146804649812843
      translation_m:
      - 0.0006391911008089181
      - 0.0005879447932457339
      - 0.0021177501178510096
    lever_mm: 9.075399662568511
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004759954097820804
      - 0.028218458841436537
      - -0.012368407833933183
      translation_m:
      - 0.0007918974118276961
      - 0.01671276116305057
      - -0.006320357283112301
    lever_mm: 70.91491894665907
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0037530229192880684
      - -0.0032847801671405637
      - 0.009882706258638041
      translation_m:
      - 0.0017970608817865488
      - -0.0010447098251038867
      - -0.00014241186085200294
    lever_mm: 8.261107607306275
  command_limits:
  - -1.0
  - 0.36907991433216647
  transmission: rocker
  lever_mm: 99.66900930651646
  half_range_deg: 14.608351047028505
  stroke_mm: 34.415
  rotation_range_deg: 25.81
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
    - -0.07264108365589088
    - -0.09217494724279668
    - -0.024986770887783217
    translation_m:
    - -0.013412485551546116
    - 0.006259845859986759
    - 0.0009150269401926254
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.10014393424819398
      - 0.20954493345909264
      - -0.07010139348821914
      translation_m:
      - 0.0022125322566583744
      - 0.00597420657912807
      - 0.011883813220924406
    lever_mm: 77.0118375825056
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.024294566877992568
      - -0.008336186065103572
      - -0.007038956115706328
      translation_m:
      - 5.775835879804703e-05
      - 0.01107345778664972
      - -0.003981217848228074
    lever_mm: 67.20976665809604
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.045075165365133014
      - 0.028715158590003304
      - -0.010395111285546614
      translation_m:
      - -0.0021329177917267447
      - 0.008586035077519809
      - -0.0035970364395260185
    lever_mm: 54.546054752858645
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.02332872294702362
      - -0.025225131257453674
      - -0.032617061466737034
      translation_m:
      - 0.003623784913572833
      - -0.000641341975007602
      - 0.0011302642286037685
    lever_mm: 21.987722550759198
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.06208794163740256
      - 0.016790135536853722
      - 0.05994551486013597
      translation_m:
      - -0.002704116534331996
      - 0.005006762307936361
      - -0.002501329381889249
    lever_mm: 35.50145119668566
  command_limits:
  - -0.9833983285714906
  - 1.0
  transmission: rocker
  lever_mm: 84.69874290012984
  half_range_deg: 10.08370316335028
  stroke_mm: 29.413
  rotation_range_deg: 13.636
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1382.0
    max_pulse_us: 1616.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.05002433941319698
    - -0.15282300374061236
    - -0.29531621114756157
    translation_m:
    - -0.002260494668805157
    - -0.027218229731234552
    - 0.009133033833597533
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.05435307793433143
      - 0.04338874300398665
      - -0.047714746527999674
      translation_m:
      - 0.001483849106562992
      - 0.0008633936699528538
      - -0.0005047885076030094
    lever_mm: 7.101640576954386
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0061482401327409624
      - -0.00825765128908047
      - -0.011589932210535227
      translation_m:
      - -0.0016785452821480504
      - -0.0019102394797269847
      - -0.0015928826790567864
    lever_mm: 11.908482477203531
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019533601225810507
      - 0.00801483141003935
      - 0.029001720179122878
      translation_m:
      - -0.002778681433786018
      - 0.005621326938511819
      - -0.000323078335948384
    lever_mm: 24.918848105005164
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.002880591362829579
      - 0.024646781103509947
      - 0.018713256501357547
      translation_m:
      - 0.003214074899378421
      - 0.002474273421156647
      - -0.0006672775941149354
    lever_mm: 16.31381263938904
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.005945550494910935
      - 0.01718459049369644
      - -0.010081858754274425
      translation_m:
      - 0.0007612009068862112
      - -0.02076324739570418
      - 0.009108916878664391
    lever_mm: 90.0337609233287
  command_limits:
  - -0.3703901338308982
  - 1.0
  transmission: rocker
  lever_mm: 114.29136353527873
  half_range_deg: 14.59438411461005
  stroke_mm: 39.465
  rotation_range_deg: 26.402
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1434.0
    max_pulse_us: 1668.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.2631875491759846
    - 0.3146753016450537
    - 0.2661222375992038
    translation_m:
    - 0.0018585178417560467
    - -0.0008984772708365808
    - -0.006435195003262904
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.1049227076814176
      - -0.07698357861511132
      - -0.10484968723821549
      translation_m:
      - 0.0003139625384475216
      - -0.0034781605718166844
      - -0.0037751749906339317
    lever_mm: 26.77460531574616
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.039472824326156314
      - -0.03341042237853896
      - 0.02033476584977898
      translation_m:
      - 0.0011433543425174192
      - -0.0009880711918006917
      - 0.000982298993875292
    lever_mm: 9.383483926281059
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.013106184233785657
      - -0.06084268455099946
      - -0.005446610857268978
      translation_m:
      - 0.0036430377897090837
      - -0.0004058057011926992
      - 0.0009892754507339818
    lever_mm: 19.766693705704782
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.05282678309506804
      - 0.0572007722792978
      - 0.045035347554815364
      translation_m:
      - -0.0015225482268775756
      - -0.002198982282334501
      - 0.0009470040906588122
    lever_mm: 14.771918864172031
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.03673200513774709
      - -0.081550113544815
      - -0.05025275791253915
      translation_m:
      - -0.004815381297603387
      - -0.002996011643137515
      - 0.001969072092754628
    lever_mm: 31.255429081006866
  command_limits:
  - -1.0
  - 0.806033201339121
  transmission: rocker
  lever_mm: 35.18486178171503
  half_range_deg: 11.073993537422558
  stroke_mm: 12.206
  rotation_range_deg: 50.6
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1395.0
    max_pulse_us: 1629.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.11096506298926685
    - -0.015861202393552216
    - 0.03168729635518181
    translation_m:
    - 0.0005261177294580828
    - -0.00665891098929468
    - 0.0058814377529582225
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.2600672547583209
      - 0.3238298714076598
      - 0.09975768200800757
      translation_m:
      - 0.005802389471856571
      - 0.0014375175851179954
      - 0.010792604246851894
    lever_mm: 66.91969438423632
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.08040730039706756
      - 0.05342145586084913
      - -0.09634498939460956
      translation_m:
      - -0.0005515633582798104
      - -0.001499508052910995
      - -0.0011725678389632964
    lever_mm: 10.74961726348451
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.04335280470855421
      - -0.03662211995311681
      - 0.0465027701610864
      translation_m:
      - 0.00863728467297183
      - -0.004584913093571388
      - 0.0031014872285222784
    lever_mm: 55.64463029624326
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.01199263982944692
      - -0.0825883395263228
      - 0.02793911634238579
      translation_m:
      - 0.0008116214260456533
      - 0.0033047988121807795
      - 0.003615264660337999
    lever_mm: 26.93018749887999
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0521374398132434
      - 0.008885346780580585
      - -0.010545020518172809
      translation_m:
      - -0.003989724624899445
      - -0.0006728704444969328
      - 0.0014012046236869598
    lever_mm: 23.22495830305756
  command_limits:
  - -1.0
  - 0.8825295752260479
  transmission: rocker
  lever_mm: 48.27405528908869
  half_range_deg: 10.624003077135436
  stroke_mm: 16.754
  rotation_range_deg: 12.564
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1376.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.12366278978333566
    - 0.06259114432862796
    - 0.04833156037905653
    translation_m:
    - -0.004490192968407329
    - 0.00795453115995437
    - -0.008095839903824615
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.02979913850829694
      - 0.1008265605538596
      - -0.018500082989589925
      translation_m:
      - -0.0026435880909854515
      - 0.004343385553963495
      - 0.009748777529637973
    lever_mm: 56.069576799701196
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.10306464246953562
      - 0.13626109321024277
      - -0.026670598398884252
      translation_m:
      - -0.0017111526728266163
      - 0.0028357618939369926
      - -0.0075410305605162365
    lever_mm: 42.00108971313569
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.01680484200828918
      - -0.03154324086452607
      - 0.04170426711268264
      translation_m:
      - 0.007105140285495606
      - 0.008688029503392461
      - -0.006266890151860345
    lever_mm: 65.55172163074808
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.05249442703666219
      - 0.014857666324392367
      - -0.07520398401356666
      translation_m:
      - -0.000901630520308061
      - -0.000294822687990186
      - -0.00045747872524533654
    lever_mm: 5.37059280764469
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.004850324822871546
      - -0.09319138676178658
      - 0.07949097371413082
      translation_m:
      - 0.0051573914767736465
      - 0.00249520467850148
      - -0.00809042399145221
    lever_mm: 50.55452099063709
  command_limits:
  - -0.7685280773518773
  - 1.0
  transmission: rocker
  lever_mm: 62.24302100037006
  half_range_deg: 11.308839399342302
  stroke_mm: 21.586
  rotation_range_deg: 14.874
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
    - -0.10267072872154222
    - 0.013042337478201854
    - 0.0990654854950485
    translation_m:
    - 0.009826144381241693
    - 0.0025636277790152
    - 0.005775705073477438
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07450434512753004
      - 0.12096964816750543
      - -0.24003177718156857
      translation_m:
      - 0.013315746244905922
      - 0.002393433877950719
      - 0.002691133370733309
    lever_mm: 75.64860147287226
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.07574355159644562
      - -0.3583226817052248
      - 0.1191670965145064
      translation_m:
      - 0.0011832893828621575
      - -0.004083928646402447
      - 0.009259544591008183
    lever_mm: 55.87795100673743
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.02772936173726596
      - 0.04935578130634708
      - 0.006929274122988445
      translation_m:
      - -0.0044541291975262265
      - -0.014577630209465847
      - 0.0061537640703405744
    lever_mm: 90.14872072624631
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0286480180976785
      - 0.059537209212199786
      - 0.011528628788605739
      translation_m:
      - 0.006982334059705153
      - -0.012292495152257079
      - 0.00249074746560168
    lever_mm: 78.72338362109383
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.014676768907294831
      - -0.013021896135035183
      - -0.0544788262511727
      translation_m:
      - -0.0012762429081018846
      - -0.00483670391710377
      - 0.004725958325013561
    lever_mm: 37.73961490351886
  command_limits:
  - -1.0
  - 0.9035982421647398
  transmission: rocker
  lever_mm: 64.06864171776361
  half_range_deg: 10.506418611343292
  stroke_mm: 22.239
  rotation_range_deg: 15.626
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
    - 0.11772632832918953
    - 0.019115141772783083
    - 0.06464725795730601
    translation_m:
    - 0.012106929312048419
    - 0.001480645524890546
    - -0.008315310028709503
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.11789069190483603
      - -0.05314688421751941
      - -0.18389446867101492
      translation_m:
      - -0.0017197778231719367
      - 0.0051381811373765
      - 0.007899232402942949
    lever_mm: 52.48024714265021
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.03327478008816104
      - -0.21533856539774993
      - 0.08441581896155259
      translation_m:
      - 0.0018642598537547204
      - 0.004981493323924592
      - 0.0013061717715324023
    lever_mm: 30.006497297666733
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.008272639977562396
      - 0.05764178050452103
      - 0.02152685370424793
      translation_m:
      - 0.0032659001565258036
      - 0.01622249032674124
      - -0.0018144504055362552
    lever_mm: 91.20475664251053
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01787351868169503
      - 0.05782573604102627
      - 0.009193550326776198
      translation_m:
      - -0.005942296616183532
      - 0.013832701865018527
      - -0.0038936552834892176
    lever_mm: 85.19602802983354
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.010702672289502486
      - -0.028781949341838246
      - -0.019874789841349254
      translation_m:
      - 0.001752978126634988
      - -0.003133777341160467
      - 0.0014447177698945549
    lever_mm: 21.205266803730982
  command_limits:
  - -0.9017068105555547
  - 1.0
  transmission: rocker
  lever_mm: 80.87618375497463
  half_range_deg: 10.516868262230867
  stroke_mm: 28.073
  rotation_range_deg: 14.782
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
