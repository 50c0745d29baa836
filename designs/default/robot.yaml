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
    - -4.96
    - 2.64
    y:
    - -2.15
    - 1.21
    z:
    - -4.12
    - 8.2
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
    - -5.44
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
    - -10.62
    - 9.13
    z:
    - -3.77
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
    - -10.12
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
    - 26.99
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
    - -4.53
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
    - -0.77
    - 0.27
    y:
    - -2.11
    - 5.42
    z:
    - -1.7
    - 5.13
  rotation_bounds_deg:
    x:
    - -7.35
    - 9.79
    y:
    - -5.65
    - 2.46
    z:
    - -3.22
    - 4.29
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
    - -0.26
    - 0.77
    y:
    - -2.11
    - 5.44
    z:
    - -1.72
    - 5.16
  rotation_bounds_deg:
    x:
    - -7.38
    - 9.86
    y:
    - -2.46
    - 5.64
    z:
    - -4.28
    - 3.23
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
    - -0.67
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
    - -3.37
    - 0.31
    y:
    - -3.29
    - 8.75
    z:
    - -3.41
    - 8.12
  rotation_bounds_deg:
    x:
    - -0.61
    - 0.83
    y:
    - -3.3
    - 4.73
    z:
    - -1.71
    - 0.97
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
    - -0.38
    - 3.42
    y:
    - -11.75
    - 17.16
    z:
    - -6.62
    - 11.35
  rotation_bounds_deg:
    x:
    - -0.55
    - 0.66
    y:
    - -1.82
    - 0.55
    z:
    - -2.03
    - 2.65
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
    - -28.98
    - 26.06
    y:
    - -37.03
    - 20.21
    z:
    - -40.95
    - 42.54
  rotation_bounds_deg:
    x:
    - -9.49
    - 8.05
    y:
    - -37.18
    - 44.59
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
    - -37.87
    - 40.62
  rotation_bounds_deg:
    x:
    - -9.66
    - 7.95
    y:
    - -42.18
    - 34.16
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
    - -13.7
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
    - -15.45
    - 14.25
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 2.2778925231569438e-05
    - -0.08682132585625053
    - 0.0002969928936116428
    translation_m:
    - 0.00014762377144240648
    - 3.477347997079517e-07
    - 2.0266983037823038e-07
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0021394251132640274
      - -0.10330301878277272
      - 0.012570649990426185
      translation_m:
      - 0.0004961963395371354
      - -0.0006247792499474083
      - -0.002001512462865689
    lever_mm: 12.408098391376893
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0026751520378752317
      - -0.1020407031402392
      - 0.016100341361637394
      translation_m:
      - 0.000630916678700764
      - 0.0005234363742600592
      - 0.001793363692670273
    lever_mm: 11.355285036470155
  command_limits:
  - -0.9999732999913024
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000133501825738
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
    - -0.17852596931520975
    - -8.884618256739666e-05
    - 1.5069679862848941e-05
    translation_m:
    - 3.673627520968244e-06
    - -0.002011456885950048
    - 0.015573491982001246
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.007325112983248853
      - 0.023790037765940776
      - 0.012099212080676934
      translation_m:
      - 0.004111778241264342
      - 0.005604761860650025
      - 0.011926353443617036
    lever_mm: 49.25698578124873
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.006240012606798643
      - -0.029296788197872358
      - -0.014080756506022052
      translation_m:
      - -0.0036651341828223436
      - 0.004080645848581499
      - 0.011543096836350887
    lever_mm: 45.6020675048807
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.00027939335914896644
      - -0.030603584232016236
      - 0.0026405235499370075
      translation_m:
      - -0.004033472020501005
      - -0.00560408856000382
      - 0.0034095329997920858
    lever_mm: 27.477689777806464
  command_limits:
  - -0.9999999999999999
  - 0.22886878348205394
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.275130647658834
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
    - -0.16612979658355778
    - 3.484346825207742e-05
    - 9.98421803356739e-06
    translation_m:
    - -2.8634559369246496e-06
    - 0.0029225480819586942
    - -0.015568933576412725
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010236320961467403
      - 0.019399132053492453
      - 0.07723937817276667
      translation_m:
      - -0.0036817314881281856
      - 0.00021918690576781016
      - -0.007459887582680659
    lever_mm: 24.415839258656373
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -2.6223777319171615e-05
      - -0.01698372697698994
      - -0.07742863927534188
      translation_m:
      - 0.0034395437707949107
      - 0.00015933666776740972
      - -0.007649832657687612
    lever_mm: 24.612948785455078
  command_limits:
  - -1.0
  - 0.003616182006872628
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.927936952956628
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
    - -0.48000506356923844
    - 0.003875727274963512
    - 2.369165192085181e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9993996751971841
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003002525259273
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
    - 0.003959336512625842
    - 0.4789939684907504
    - 0.00024516120677722656
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999689566528029
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000155219145245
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
    - -0.48000663929748133
    - -0.003871871464894263
    - -2.3309161875400894e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9993955612674705
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.003023107304221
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
    - 0.0039560203220837115
    - -0.47899773460646244
    - -0.00024719293622402097
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999688001714464
  - 0.9999999999999999
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000156001576379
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
    - 0.083997621559513
    - 0.036045226713175935
    - -0.14001297773250318
    translation_m:
    - -0.0012334624362463312
    - -0.00894420606908904
    - -0.0007999421213269518
  couplings:
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0019218863670299262
      - 0.00030643964094155275
      - 0.021666837158278753
      translation_m:
      - 0.0017444417631972459
      - 0.0011761832240155018
      - 0.0005873149061612637
    lever_mm: 8.999944979389044
  command_limits:
  - -1.0
  - 0.4238499188306743
  transmission: rocker
  lever_mm: 37.346210249218586
  half_range_deg: 14.046424230177886
  stroke_mm: 12.906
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
    - 0.0832749631462775
    - -0.03610124147352844
    - 0.13912678935278575
    translation_m:
    - 0.0012274783492222724
    - -0.008925811389971583
    - -0.0007885086256353425
  couplings:
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0020114248313042276
      - -5.65842413142645e-05
      - -0.021300280932770005
      translation_m:
      - -0.0017276210358297887
      - 0.001176554085616392
      - 0.0005664341648278465
    lever_mm: 8.917978162214972
  command_limits:
  - -1.0
  - 0.4230914992448478
  transmission: rocker
  lever_mm: 37.2444865834764
  half_range_deg: 14.053910103892013
  stroke_mm: 12.871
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
    - -0.17453488858854843
    - -0.1601804327555961
    - 0.04430329457096104
    translation_m:
    - 0.0014148127690635148
    - 0.0036483932130313185
    - 0.005244230210994489
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0011311931789962375
      - 0.025083914530301742
      - -0.03184979114077162
      translation_m:
      - 0.0009141488123667942
      - 0.00014799593571204595
      - -0.0002195821636624102
    lever_mm: 5.1006304889083065
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.08114267715722422
      - -0.024721032052005553
      - -0.04214067421791633
      translation_m:
      - -7.629487767206767e-05
      - 0.0011690765170601321
      - -0.0005223467315142022
    lever_mm: 6.874600077225415
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02820052247565928
      - 0.0056770243593430155
      - 0.0058047718540877435
      translation_m:
      - 3.867128354775926e-05
      - -6.33089073194454e-05
      - -3.186819773534562e-05
    lever_mm: 1.0
  command_limits:
  - -0.8597958576477961
  - 1.0
  transmission: rocker
  lever_mm: 35.06758069417835
  half_range_deg: 10.753868451613444
  stroke_mm: 12.169
  rotation_range_deg: 25.681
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
    - -0.17553170034431903
    - 0.16111358629356
    - -0.04487913308856684
    translation_m:
    - -0.0014152280192666266
    - 0.0036407876607517714
    - 0.00523882332341916
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0011829544670360246
      - -0.02501021138310573
      - 0.032184874788355106
      translation_m:
      - -0.0009161440035199129
      - 0.00014671479839846463
      - -0.00022152069022280752
    lever_mm: 5.113829818461184
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.02812093312516075
      - -0.0055792549945371545
      - -0.005734154727829995
      translation_m:
      - -4.085686084997443e-05
      - -5.7886116685716585e-05
      - -2.6814115213450967e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.08142428499715929
      - 0.02474535683748588
      - 0.042430786051213136
      translation_m:
      - 7.667328673317139e-05
      - 0.0011713273110513516
      - -0.0005360439487396268
    lever_mm: 6.918031943456148
  command_limits:
  - -0.8603797607347309
  - 1.0
  transmission: rocker
  lever_mm: 35.03298259303207
  half_range_deg: 10.750493217632771
  stroke_mm: 12.157
  rotation_range_deg: 25.843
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
    - -0.31631385812979856
    - -0.34003543438657824
    - -0.4618703646802139
    translation_m:
    - 0.0018690647871205616
    - 0.013112319796169693
    - -0.012065789579691788
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.010349621612127515
      - -0.00577055805488546
      - 0.012470486770274335
      translation_m:
      - -0.0015433132291748227
      - 0.0017349084438083196
      - 0.0007193403902581469
    lever_mm: 8.807652223140108
  command_limits:
  - -0.9999999999999999
  - 0.24833080012272155
  transmission: rocker
  lever_mm: 64.91660522193825
  half_range_deg: 16.02139432755631
  stroke_mm: 22.366
  rotation_range_deg: 46.847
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
    - -0.3147393033990995
    - 0.3382445456282777
    - 0.4578812842677118
    translation_m:
    - -0.001849369102735421
    - 0.013122505733324434
    - -0.0120356210304682
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.010428662940401937
      - 0.005390350257756162
      - -0.012611123069974054
      translation_m:
      - 0.001508810267951045
      - 0.0016554478825898224
      - 0.0007084526697203982
    lever_mm: 8.512788728863073
  command_limits:
  - -1.0
  - 0.24847240848367327
  transmission: rocker
  lever_mm: 64.8698429628228
  half_range_deg: 16.01957709605366
  stroke_mm: 22.35
  rotation_range_deg: 46.53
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
    - -0.07681990277514894
    - 0.06818122421459218
    - -0.03362722116005967
    translation_m:
    - 0.0006514103552621206
    - -0.004198328031874524
    - -0.004653039817659249
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0022723572451269886
      - -0.0008398652113156118
      - -0.0020145735718824186
      translation_m:
      - 0.00021711464820925826
      - 4.104555973425386e-05
      - 0.00010629660731905433
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.24732001516094146
  transmission: rocker
  lever_mm: 22.811578380883326
  half_range_deg: 16.034377510906378
  stroke_mm: 7.859
  rotation_range_deg: 7.724
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1450.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.07778566237106041
    - 0.0678969962587046
    - -0.03310346258907584
    translation_m:
    - 0.0006515869308687766
    - 0.004204728947661841
    - 0.004666954295256029
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002962506411407957
      - 0.00474126334821519
      - -0.0028152183042226635
      translation_m:
      - 0.0002335645135600795
      - -1.895580808235407e-05
      - -7.69050551733507e-05
    lever_mm: 1.0
  command_limits:
  - -0.24526995880156255
  - 1.0
  transmission: rocker
  lever_mm: 22.82770100750854
  half_range_deg: 16.060774500051245
  stroke_mm: 7.864
  rotation_range_deg: 7.736
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1451.0
    max_pulse_us: 1684.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.01127269232441272
    - -0.00482159270243051
    - -0.006710793158083857
    translation_m:
    - -0.000659753434085321
    - -0.004103727402621095
    - 0.001641798162545078
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 5.741061217164635e-05
      - -0.001349018880340414
      - -0.000669343756361733
      translation_m:
      - 6.6819670246133674e-06
      - -9.567439100439325e-06
      - 7.28377768350563e-06
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.11666249306072943
  transmission: rocker
  lever_mm: 14.531636038373495
  half_range_deg: 17.910514702773586
  stroke_mm: 4.99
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
    - 0.01154608632895401
    - 0.004735676248002428
    - 0.006406960667288096
    translation_m:
    - 0.0006600012541874063
    - -0.004104301442443688
    - 0.0016422936614950258
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 1.824069656286639e-05
      - 0.0010059502498768087
      - 0.0006621006025184173
      translation_m:
      - -1.8288699070260939e-06
      - 1.9857971545434374e-05
      - -4.774523825358292e-06
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.09970622963172424
  transmission: rocker
  lever_mm: 14.320658919444838
  half_range_deg: 18.186675187515956
  stroke_mm: 4.915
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
    - -0.004011693395656574
    - 0.05692354911244474
    - -0.024164387984260488
    translation_m:
    - -0.0028341065870113127
    - 0.005262630165300718
    - 0.0047874799663606745
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.005936658774168883
      - -0.008928145194280684
      - -0.022884637697951536
      translation_m:
      - 0.0006122280052191653
      - -0.008341799743230092
      - 0.008248941771459415
    lever_mm: 35.1348336536682
  command_limits:
  - -0.023885435523894827
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 22.904146369253596
  half_range_deg: 19.533435388468572
  stroke_mm: 7.841
  rotation_range_deg: 3.635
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
    - -0.006362669428227084
    - 0.024885543949764954
    - 0.004865070065410911
    translation_m:
    - -0.00017601027712661052
    - -0.0034235803161895948
    - 0.003163528762521823
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0028971952287082546
      - -0.003988523218925953
      - -0.00883604990742914
      translation_m:
      - 0.00024901885700327894
      - -0.0033417559761518747
      - 0.003295370427762014
    lever_mm: 25.85996016698622
  command_limits:
  - -1.0
  - 0.9099795983447182
  transmission: rocker
  lever_mm: 25.666645085044482
  half_range_deg: 10.471316037790656
  stroke_mm: 8.91
  rotation_range_deg: 2.861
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
    - -0.005433945743425382
    - 0.01701760474428397
    - -0.03603362048417932
    translation_m:
    - -0.0023438479262852937
    - -0.013602386823012574
    - 0.0030408570456778063
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.00565040764044135
      - 0.03082513412762583
      - -0.009156528221888022
      translation_m:
      - 0.0001439105528145881
      - -3.996132574656454e-05
      - -0.00041872451000540774
    lever_mm: 1.3299298044024253
  command_limits:
  - -0.9999999999999999
  - 0.024141745486616385
  transmission: rocker
  lever_mm: 42.28187900460572
  half_range_deg: 19.52854679358578
  stroke_mm: 14.475
  rotation_range_deg: 2.36
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1489.0
    max_pulse_us: 1722.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.012237736001205155
    - -0.17751533000285136
    - -0.05613968562916456
    translation_m:
    - 0.018210628619957675
    - 0.0034312401931100704
    - -0.0026957150791032556
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.008174192482050355
      - 0.031693644571000656
      - -0.015204467165432665
      translation_m:
      - 0.002577208145631152
      - -0.0010915871784447308
      - -0.0020262698681675685
    lever_mm: 17.685136076964046
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0011893022721007306
      - -0.016926619861672744
      - -0.012646766539398918
      translation_m:
      - 0.0020209178974669824
      - 0.0009789353439178142
      - 0.0033557144680776397
    lever_mm: 20.665949239379103
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010982336953162322
      - 0.003927264299988327
      - 0.016134997156495336
      translation_m:
      - -0.0036781452509800226
      - -0.002302247726140554
      - 0.0023321888007936183
    lever_mm: 25.213733212776628
  command_limits:
  - -1.0
  - 0.775101171378779
  transmission: rocker
  lever_mm: 95.84423165624614
  half_range_deg: 11.266963439872752
  stroke_mm: 33.241
  rotation_range_deg: 18.977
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
    - 0.07287043194762545
    - -0.2855627829551991
    - -0.5584360644015981
    translation_m:
    - -0.001905426185652472
    - 0.02542685161241667
    - -0.013312813627043589
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0068147449806429
      - -0.017000727972998158
      - 0.11672250018334607
      translation_m:
      - -0.00042457920801703775
      - 0.0006473652039117655
      - 0.006950037618693611
    lever_mm: 31.24808307059331
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0017329133176666525
      - 0.020644989743841678
      - 0.044420441947272536
      translation_m:
      - 0.0017289906296177697
      - 0.005648021594649655
      - -0.003486592569769963
    lever_mm: 30.64920651728703
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.004761135808638036
      - -0.0419484125492031
      - 0.022358862519752918
      translation_m:
      - 0.002149377315076263
      - -0.002163562321292359
      - 0.0014993487378839835
    lever_mm: 15.185468321279489
  command_limits:
  - -0.9999999999999999
  - 0.5465794783414905
  transmission: rocker
  lever_mm: 128.53239990587798
  half_range_deg: 12.931763469050717
  stroke_mm: 44.486
  rotation_range_deg: 55.953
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
    - -0.010807434842423365
    - 0.17000099692360662
    - 0.0606973906155924
    translation_m:
    - -0.018710299354163473
    - 0.0035839390254411596
    - -0.0022673950666412105
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00593657821919175
      - -0.029306451603041205
      - 0.015471973228315112
      translation_m:
      - -0.0021552615662374067
      - -0.0009737126506828324
      - -0.0013692795526417515
    lever_mm: 13.927257780703625
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0020564217325854638
      - 0.016090989260157597
      - 0.016727786980326752
      translation_m:
      - -0.002298076787319682
      - 0.0007363220388426631
      - 0.003281877789374766
    lever_mm: 20.760316258763954
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.01220555955111351
      - -0.005851095238052633
      - -0.017793584922850287
      translation_m:
      - 0.0037708259964820776
      - -0.0015107284710544693
      - 0.0018547340927871237
    lever_mm: 22.758117897746533
  command_limits:
  - -0.9999999999999999
  - 0.7674131039366208
  transmission: rocker
  lever_mm: 97.7727170487754
  half_range_deg: 11.315973586171397
  stroke_mm: 33.908
  rotation_range_deg: 18.312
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
    - -0.07429731385542851
    - -0.3055689080570886
    - -0.5984913176613558
    translation_m:
    - -0.001538244131892249
    - -0.027725585444043122
    - 0.013387757090278668
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004391467663096653
      - -0.023268149394892065
      - 0.12317137483079472
      translation_m:
      - -0.001071176876570307
      - -0.00031834821729722376
      - -0.007985051315541973
    lever_mm: 35.29196080726418
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.00626053691327578
      - -0.048343115157110074
      - 0.02278529551378989
      translation_m:
      - 0.0011833531049707437
      - 0.003712688557920638
      - -0.0025735670942688403
    lever_mm: 20.44045504672439
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.002602828145058998
      - 0.030421462689124816
      - 0.05133864016843569
      translation_m:
      - 0.0015545669406650817
      - -0.007037377621284423
      - 0.004050256287983047
    lever_mm: 36.18617627979741
  command_limits:
  - -0.5144022958248989
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 134.93299164804654
  half_range_deg: 13.20653042797056
  stroke_mm: 46.685
  rotation_range_deg: 58.663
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
    - 0.03780814723879431
    - -0.029017264367001357
    - 0.019144662150939767
    translation_m:
    - 0.00033960678574547135
    - -0.005628040240291388
    - -0.0033980484732201344
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.035862575629805035
      - -0.11963907033021602
      - -0.13629026634534644
      translation_m:
      - 0.00039969292883061344
      - 0.00010900399323165235
      - -0.0049616549393008465
    lever_mm: 28.405814042098086
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0362564457989027
      - -0.026586577506518376
      - 0.00863093686788944
      translation_m:
      - 0.002687688481938424
      - -0.0008084831761761312
      - 0.0033099522820544272
    lever_mm: 24.75898737696823
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.002710225225953218
      - 0.021604704585678182
      - -0.03138781630839066
      translation_m:
      - 0.0009151123477671826
      - 0.00010754056324042255
      - -0.0004040022544117313
    lever_mm: 5.73994896494848
  command_limits:
  - -0.9812081367579382
  - 1.0
  transmission: rocker
  lever_mm: 37.55786753019116
  half_range_deg: 10.09485052525987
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
    - -0.034771216452335205
    - -0.024217013806119084
    - 0.02238681605851032
    translation_m:
    - 0.00019359012572900622
    - 0.005822620690322097
    - 0.0031731311079938275
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0362024223435982
      - -0.04752932672711319
      - 0.014283217457427088
      translation_m:
      - 0.0019880148090560233
      - 0.0005458862679250141
      - -0.003988397341424308
    lever_mm: 24.69010146939067
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.034382729155310786
      - -0.09258595701422541
      - -0.1403926914164526
      translation_m:
      - 0.0010239355424862177
      - -0.0002782231798461784
      - 0.004109091173302457
    lever_mm: 23.338187597804296
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0019581931242233165
      - 0.02208628511319614
      - -0.03304809824208902
      translation_m:
      - 0.0010427076171246673
      - -0.0002126182143919405
      - 0.0004236176287529327
    lever_mm: 6.29875068339418
  command_limits:
  - -0.9999999999999999
  - 0.9089247475649446
  transmission: rocker
  lever_mm: 36.48177356583513
  half_range_deg: 10.477102371642635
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
    - -0.22218465036095636
    - 0.06277591007754477
    - 0.16557344755638148
    translation_m:
    - 0.014074932319553814
    - 0.004304124886193734
    - 0.004488940791027014
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.01626253063987669
      - -0.021644980070463882
      - -0.018368015815398216
      translation_m:
      - 0.00403568956587526
      - -0.000361462150927191
      - -0.004368169297502302
    lever_mm: 31.049087156799775
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.014895710006054703
      - 0.010469782873710053
      - 0.014107835727829079
      translation_m:
      - 4.8692124857605396e-05
      - 0.003182047783446243
      - -0.009603770963697543
    lever_mm: 52.72424389932944
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010023127981745523
      - -0.011939041674751327
      - -0.007816059677649086
      translation_m:
      - 0.0029192740190665287
      - 0.0013462538723452103
      - -0.005315787086055898
    lever_mm: 32.37384372642355
  command_limits:
  - -0.8077988646737289
  - 1.0
  transmission: rocker
  lever_mm: 80.18942309191503
  half_range_deg: 11.063177652570102
  stroke_mm: 27.818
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
    - 0.22189535241488922
    - 0.060935683998667015
    - 0.16409368290586612
    translation_m:
    - 0.014009949548509974
    - -0.004640320655628747
    - -0.004259307197818693
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015531613221623209
      - 0.01020487551735302
      - 0.014814730836977503
      translation_m:
      - -0.0002399892860258532
      - -0.0033946701916170623
      - 0.009371045929118778
    lever_mm: 51.9503321854629
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.017120337846403273
      - -0.021932204705828514
      - -0.019261723717017926
      translation_m:
      - 0.004042194560249293
      - 0.0005590564217286699
      - 0.004261511762561906
    lever_mm: 30.744435077207967
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.010537653448544411
      - -0.011259831565529317
      - -0.004969725701723925
      translation_m:
      - 0.0029534771651473094
      - -0.0003904761312484526
      - 0.0047268336095574945
    lever_mm: 29.114240522348982
  command_limits:
  - -0.9999999999999999
  - 0.8076091885703861
  transmission: rocker
  lever_mm: 80.04099481642758
  half_range_deg: 11.064338534270084
  stroke_mm: 27.766
  rotation_range_deg: 29.271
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
