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
    - -29.92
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
    - -0.87
    - 2.51
    y:
    - -6.2
    - 8.69
    z:
    - -0.51
    - 1.65
  rotation_bounds_deg:
    x:
    - -6.88
    - 3.21
    y:
    - -3.89
    - 8.2
    z:
    - -2.39
    - 2.86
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
    - -2.93
    - 1.38
    y:
    - -6.2
    - 8.89
    z:
    - -1.94
    - 2.26
  rotation_bounds_deg:
    x:
    - -6.56
    - 2.83
    y:
    - -7.26
    - 3.33
    z:
    - -2.61
    - 1.62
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
    - -1.82
    - 1.83
    y:
    - -3.09
    - 3.55
    z:
    - -4.33
    - 4.89
  rotation_bounds_deg:
    x:
    - -1.27
    - 1.1
    y:
    - -4.61
    - 4.0
    z:
    - -0.99
    - 1.14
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
    - -1.81
    - 1.79
    y:
    - -3.08
    - 3.55
    z:
    - -4.38
    - 4.97
  rotation_bounds_deg:
    x:
    - -1.21
    - 1.05
    y:
    - -3.52
    - 4.06
    z:
    - -1.26
    - 1.1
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
    - -1.96
    - 0.55
    y:
    - -11.22
    - 3.12
    z:
    - -2.06
    - 7.45
  rotation_bounds_deg:
    x:
    - -5.97
    - 22.08
    y:
    - -3.66
    - 13.19
    z:
    - -6.14
    - 22.26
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
    - -0.9
    - 2.2
    y:
    - -11.2
    - 2.83
    z:
    - -1.96
    - 7.89
  rotation_bounds_deg:
    x:
    - -6.74
    - 27.67
    y:
    - -13.42
    - 4.2
    z:
    - -22.47
    - 7.12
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
    - -0.07
    - 0.03
    y:
    - -0.14
    - 0.39
    z:
    - -0.17
    - 0.47
  rotation_bounds_deg:
    x:
    - -0.14
    - 0.4
    y:
    - -0.34
    - 0.98
    z:
    - -0.78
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
    - 0.56
    y:
    - -0.7
    - 3.11
    z:
    - -0.81
    - 3.59
  rotation_bounds_deg:
    x:
    - -1.28
    - 0.29
    y:
    - -0.14
    - 0.6
    z:
    - -0.26
    - 1.15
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
    - 3.93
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
    - -8.72
    - 4.39
    y:
    - -32.67
    - 43.71
    z:
    - -6.39
    - 11.69
  rotation_bounds_deg:
    x:
    - -1.98
    - 2.64
    y:
    - -2.04
    - 4.86
    z:
    - -11.22
    - 8.13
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
    - -1.7
    - 5.0
    y:
    - -25.43
    - 27.45
    z:
    - -5.82
    - 13.26
  rotation_bounds_deg:
    x:
    - -1.54
    - 1.68
    y:
    - -3.88
    - 0.9
    z:
    - -3.85
    - 4.56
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
    - -49.27
    - 25.79
    z:
    - -84.97
    - 83.68
  rotation_bounds_deg:
    x:
    - -36.86
    - 41.37
    y:
    - -90.0
    - 89.32
    z:
    - -49.13
    - 52.69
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
    - 59.54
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
    - -45.93
    - 36.53
    y:
    - -62.86
    - 73.05
    z:
    - -31.63
    - 36.86
  rotation_bounds_deg:
    x:
    - -12.71
    - 15.22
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
    - -38.0
    - 42.97
    y:
    - -54.04
    - 63.57
    z:
    - -28.87
    - 35.81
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
    - -41.1
    - 44.54
    z:
    - -33.07
    - 37.61
  rotation_bounds_deg:
    x:
    - -16.82
    - 16.94
    y:
    - -17.61
    - 16.92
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
    - -17.2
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
    - 0.2967751093492355
    - 0.0011522968422034165
    - 0.0001242390185491782
    translation_m:
    - -6.793361412352835e-06
    - 0.0004576355154993816
    - -0.007333198233941345
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.025400550717694276
      - -0.06176289199337945
      - 0.0068751907334321915
      translation_m:
      - 0.006172867375110437
      - -0.0051180214965740375
      - 0.0019771824909341116
    lever_mm: 27.295553836810594
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.010718570686863367
      - -0.009523376916838947
      - -0.03506371777074604
      translation_m:
      - -0.009567154283400523
      - -0.0028691700312889973
      - -0.008162576906470556
    lever_mm: 42.63234043977278
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.001230525269449794
      - 0.03913450716831886
      - 0.03713518148165706
      translation_m:
      - -0.0006792383210381868
      - 0.01665620385520856
      - -0.001582529096007154
    lever_mm: 55.342694380238655
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.006639199427167081
      - -0.046277583432427986
      - -0.03460492361987518
      translation_m:
      - 0.005564943890282397
      - 0.018080139005843213
      - -0.007758462936526144
    lever_mm: 67.57582027400794
  command_limits:
  - -0.13559052668025223
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.61198207461922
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
    - 9.67165646701364e-05
    - 0.08630476983252945
    - -0.00026981008182759423
    translation_m:
    - -0.00014135147835582436
    - 1.569822307342684e-05
    - -5.107657121314658e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0014751744189517983
      - 0.0010301620978162996
      - 0.016550726880404366
      translation_m:
      - 0.0004660235046409514
      - -0.003784457657432997
      - 0.0005846215591489648
    lever_mm: 22.20891562214959
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.028304714638567152
      - 0.3642532067093554
      - -0.01993680825406485
      translation_m:
      - 0.006364285348318816
      - 0.0029991067082761817
      - 0.018453672100320694
    lever_mm: 113.70064039177969
  command_limits:
  - -1.0
  - 0.9994434399782265
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002783574722072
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
    - -0.046802950231891995
    - 0.0008800503445072732
    - -4.3082232278735354e-05
    translation_m:
    - 3.287478905283714e-06
    - 0.0013006814774467385
    - -0.007372856322818557
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004177526275787055
      - 0.01701014304215399
      - 0.055084585565695086
      translation_m:
      - 0.0015359583626320002
      - 0.003743713010897713
      - -0.002000448808729602
    lever_mm: 13.244333441072063
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.057258777477645746
      - -0.07343949545920833
      - -0.09128396087129541
      translation_m:
      - -0.001633351342281452
      - -0.000933074436374306
      - -0.001759788530571794
    lever_mm: 7.5578426439135935
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.00728204322830067
      - 0.016112623073420623
      - 0.05019701983471145
      translation_m:
      - 0.0018917944236573716
      - -0.0033249578213567356
      - 0.0011214621132420964
    lever_mm: 11.696473023154619
  command_limits:
  - -1.0
  - 0.0036520609511593613
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.927224561314638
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
    - -0.4763069356217488
    - 0.046571269640265665
    - 0.00011515734611917077
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.99913154236418
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.004344174544878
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
    - 0.0459321262698252
    - 0.47468088591324387
    - -9.748144010407026e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999946695108258
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000026652516906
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
    - -0.47560128426271014
    - -0.04690633420212408
    - -6.054546959191924e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9991667427350416
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.004168022842448
  stroke_mm: 0.0
  rotation_range_deg: 54.741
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
    - -0.04617913996677337
    - 0.4751285008606141
    - 6.513290993664692e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9999814340788846
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000092830467318
  stroke_mm: 0.0
  rotation_range_deg: 54.702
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
    - 0.025807909097721776
    - -0.03280622841255829
    - 0.045221475814674686
    translation_m:
    - 0.0006773325228801509
    - 0.00817928566178115
    - 0.00015562031850522247
  couplings: []
  command_limits:
  - -0.5205591773532212
  - 1.0
  transmission: rocker
  lever_mm: 36.07403149528176
  half_range_deg: 13.153055992738954
  stroke_mm: 12.482
  rotation_range_deg: 5.362
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1348.0
    max_pulse_us: 1582.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - -0.024362677568930773
    - -0.030526648465721194
    - 0.04283002092897387
    translation_m:
    - 0.0006246697909199121
    - -0.008137701168461122
    - -9.859443817130597e-05
  couplings: []
  command_limits:
  - -1.0
  - 0.5299853110515714
  transmission: rocker
  lever_mm: 36.088043164094394
  half_range_deg: 13.072020924340663
  stroke_mm: 12.488
  rotation_range_deg: 5.081
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1349.0
    max_pulse_us: 1582.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.021652724540902658
    - -0.06196985876467418
    - 0.0014642816097012127
    translation_m:
    - 0.0010486497581970956
    - 0.003306376756391481
    - 0.0046406514131665045
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0016720630403882985
      - 0.019979740862393985
      - -0.016397841327786843
      translation_m:
      - 0.0008915543812939201
      - 0.0002398108844806609
      - -0.00029102035217168755
    lever_mm: 5.214635331017602
  command_limits:
  - -0.8694699999397919
  - 1.0
  transmission: rocker
  lever_mm: 31.210212422233436
  half_range_deg: 10.698219281745157
  stroke_mm: 10.831
  rotation_range_deg: 7.033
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
    - -0.019274178689759884
    - 0.05084047029600201
    - -0.005529793592231072
    translation_m:
    - -0.0010341887333566455
    - 0.003307384677950419
    - 0.004710152605942602
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0004256047585722441
      - -0.018334197565404838
      - 0.018385019470702653
      translation_m:
      - -0.0008988625735347512
      - 0.00024189146545668897
      - -0.00028683323078680726
    lever_mm: 5.238478918821802
  command_limits:
  - -0.8663987692867644
  - 1.0
  transmission: rocker
  lever_mm: 31.448943828126588
  half_range_deg: 10.715823611286943
  stroke_mm: 10.914
  rotation_range_deg: 5.844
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
    - -0.3821857578762058
    - -0.22770531078075892
    - -0.3845206027667691
    translation_m:
    - 0.0019335940801997143
    - 0.011093073124908284
    - -0.00736835830477408
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.10525751492747329
      - -0.12457438356907206
      - 0.018096033641416365
      translation_m:
      - -0.001803858858609961
      - 0.0019283095802153183
      - -0.0014693866955909894
    lever_mm: 10.954738728275254
  command_limits:
  - -0.9999999999999999
  - 0.24903051143813468
  transmission: rocker
  lever_mm: 48.784102712297326
  half_range_deg: 16.01241908572112
  stroke_mm: 16.808
  rotation_range_deg: 42.081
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
    - -0.3716123190734422
    - 0.2306128724641702
    - 0.38582048058803525
    translation_m:
    - -0.002117530932832641
    - 0.011188973026109163
    - -0.007489411640448381
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.08943118845287262
      - 0.10661221212516539
      - -0.005283491660376575
      translation_m:
      - 0.0021838749034111234
      - 0.0018142011871853775
      - -0.0018357388500059148
    lever_mm: 12.25775079107372
  command_limits:
  - -1.0
  - 0.24915757366716879
  transmission: rocker
  lever_mm: 49.415437514010655
  half_range_deg: 16.010790329106143
  stroke_mm: 17.026
  rotation_range_deg: 41.741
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
    - -0.0069362382890865186
    - -0.016966365178278174
    - 0.013562915587975389
    translation_m:
    - 6.729928923236146e-05
    - -0.0003836958014608569
    - -0.000465160643214034
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.003960561115897002
      - 0.003921607517564989
      - -0.00013232259981338476
      translation_m:
      - 5.8435111411351673e-05
      - -2.7665217473028836e-05
      - 5.641231010516452e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00901314184041108
      - 0.007095689440651324
      - 0.01133625817873748
      translation_m:
      - -5.903793883756807e-05
      - -0.0003548690708971754
      - 0.00021967533085774646
    lever_mm: 1.6472322232237044
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.009832772845906399
      - 0.0048377316457420575
      - 0.023779494692961527
      translation_m:
      - 0.0009544581293216462
      - -0.0055290424075592455
      - 0.0012390696846684935
    lever_mm: 22.45474163084838
  command_limits:
  - -1.0
  - 0.3489365388759528
  transmission: rocker
  lever_mm: 2.3710473388494684
  half_range_deg: 14.826494370643765
  stroke_mm: 0.818
  rotation_range_deg: 1.762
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
    - -0.022254985612183253
    - 0.010380700943544586
    - 0.019954161031741177
    translation_m:
    - 0.000556122919077074
    - 0.003109242482696803
    - 0.003588158067791086
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.012071778264722773
      - -0.0039158686766241416
      - -0.001293238792580361
      translation_m:
      - 0.0005025009296697459
      - 0.00029837159423439717
      - -0.0014217254777433095
    lever_mm: 5.4630599388502805
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.11119993122982809
      - 0.01579122436945966
      - 0.028070639977153717
      translation_m:
      - -0.0003646179211210899
      - 3.772191592723451e-05
      - 0.0003994717270100596
    lever_mm: 1.9268750630244675
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0030357400460442174
      - 0.002592761762143565
      - 0.008479078657149058
      translation_m:
      - 0.0006318108140434659
      - 0.00278942704909632
      - -0.0007444674177427171
    lever_mm: 10.503492059331883
  command_limits:
  - -0.22383251723289488
  - 1.0
  transmission: rocker
  lever_mm: 16.989355316534585
  half_range_deg: 16.34210540934173
  stroke_mm: 5.85
  rotation_range_deg: 2.219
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
    - 0.003659826125386622
    - -0.0011174276575551627
    - -0.0019535898476591377
    translation_m:
    - -0.0006360944184477112
    - -0.003922428847576168
    - 0.0015644122070625462
  couplings: []
  command_limits:
  - -1.0
  - 0.06490811374711701
  transmission: rocker
  lever_mm: 13.264536434438183
  half_range_deg: 18.780963110165
  stroke_mm: 4.548
  rotation_range_deg: 0.262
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
    - 0.0033051101450438064
    - 0.0010984066021083037
    - 0.0022047521763990325
    translation_m:
    - 0.000635672827448251
    - -0.003921251296652591
    - 0.0015640693822336258
  couplings: []
  command_limits:
  - -1.0
  - 0.06480782338467521
  transmission: rocker
  lever_mm: 13.259388130742229
  half_range_deg: 18.7827320205317
  stroke_mm: 4.546
  rotation_range_deg: 0.251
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
    - 0.01846489343496053
    - 0.04346556115064542
    - -0.06675115720968686
    translation_m:
    - -0.005086459327866155
    - 0.01687883751291122
    - 0.0027806828180145598
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.020205418802689768
      - -0.056697587107086805
      - -0.04660345079148133
      translation_m:
      - -0.0005932972995889068
      - -0.015622896704249841
      - 0.010227589013368708
    lever_mm: 58.5348016269422
  command_limits:
  - -0.07454460616908223
  - 1.0
  transmission: rocker
  lever_mm: 55.916090261117375
  half_range_deg: 18.612535845583082
  stroke_mm: 19.177
  rotation_range_deg: 5.034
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
    - -0.018799802594299163
    - 0.002112394663195745
    - -0.05728044016445981
    translation_m:
    - -0.0037779216689361583
    - -0.017847848388938492
    - 0.0020203900655907615
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01908728553766706
      - -0.021591951516653045
      - -0.04893188289706048
      translation_m:
      - -0.0016684560022288116
      - 0.013198716694649093
      - -0.005012169164517002
    lever_mm: 44.10398733440773
  command_limits:
  - -1.0
  - 0.06356600977963422
  transmission: rocker
  lever_mm: 56.94201833308091
  half_range_deg: 18.80466263127749
  stroke_mm: 19.522
  rotation_range_deg: 3.676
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
    - 0.032732611686180794
    - 0.16773275327826018
    - -0.06959091135920174
    translation_m:
    - -0.013658798982786864
    - 0.0027239531699091656
    - 0.016073606397320472
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.002130176916252647
      - 0.0067626860066267525
      - 0.037687701540059404
      translation_m:
      - 0.0007456847160839666
      - -0.00791500160788931
      - 0.001663877268414163
    lever_mm: 40.54816600021996
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.07546826914164036
      - -0.036393944444436194
      - 0.09797962553547435
      translation_m:
      - 0.0028608871776505287
      - -0.002751935002005941
      - 0.001348223564417552
    lever_mm: 20.928894987507626
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.04874122667954481
      - -0.020203462877485704
      - -0.02682308473663401
      translation_m:
      - 0.007778218735047811
      - -0.00859512500392734
      - -0.005188908071714733
    lever_mm: 63.403243748571576
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05084183911534727
      - 0.03758983176399271
      - -0.014578466799828039
      translation_m:
      - -0.008344507299017322
      - -0.008703018644314567
      - -0.00538474167010075
    lever_mm: 65.92140652658789
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.03807822351409964
      - 0.04568254782400259
      - 0.10297675989892592
      translation_m:
      - -0.0101261163386233
      - -0.0001108835181485624
      - -0.004648515875780695
    lever_mm: 55.62648304345782
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.007470026238505792
      - -0.03579473878438075
      - -0.03066793900896811
      translation_m:
      - 0.01161287615654011
      - -0.003159491172777292
      - -0.0050454551552607824
    lever_mm: 65.1473481431018
  command_limits:
  - -1.0
  - 0.7308180494371128
  transmission: rocker
  lever_mm: 106.17598422426359
  half_range_deg: 11.555229624803307
  stroke_mm: 36.812
  rotation_range_deg: 18.299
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
    - 0.017275099891298752
    - -0.09815954943588605
    - -0.155380034718944
    translation_m:
    - -0.005339340812284128
    - 0.02262432954660762
    - 0.0015119183488281995
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008684836241086138
      - 0.007503112989012841
      - 0.017585472742384332
      translation_m:
      - 0.0007268234514988415
      - -0.0030957228283274743
      - 0.0009655109068738205
    lever_mm: 13.496555318112518
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.05410101714212209
      - -0.019638797492948206
      - -0.0870114648493932
      translation_m:
      - -0.0015994108215690826
      - 0.0020080665312958426
      - 0.0009217132086985075
    lever_mm: 11.077622823694904
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.004203944413764098
      - -0.03635885361371977
      - 0.013034247236538399
      translation_m:
      - 0.0019162757158627296
      - -0.006855654197522
      - -0.004599229351743994
    lever_mm: 34.41897524946258
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002669658523853453
      - 0.028896113863099766
      - -0.00562837419843677
      translation_m:
      - -0.006074965749339763
      - -0.0008216954024772187
      - -0.0031193961784245655
    lever_mm: 27.93452187082643
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004469610756019583
      - 0.045208866162305315
      - 0.01328499420573373
      translation_m:
      - -0.002014317272722655
      - 0.01784019811101251
      - -0.008563264054733013
    lever_mm: 80.78317860971315
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0009767631103455162
      - -0.021166608588147926
      - 0.02181891556635972
      translation_m:
      - 0.006153049674368789
      - 0.0005089716116236171
      - -0.003235616451410772
    lever_mm: 28.309086513384596
  command_limits:
  - -1.0
  - 0.4030656959900336
  transmission: rocker
  lever_mm: 94.60669421300975
  half_range_deg: 14.254500026021637
  stroke_mm: 32.684
  rotation_range_deg: 14.84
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
    - 0.09906415891039287
    - 0.12828199845955152
    - 0.11494401060813005
    translation_m:
    - 0.01843761505648461
    - -0.005925803838999639
    - -0.004874358373829744
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0004555394809624036
      - 0.00436193301461623
      - -0.0018710256437881063
      translation_m:
      - 0.0001757178419351064
      - 0.0005894019300195125
      - -0.0006506759609573309
    lever_mm: 4.847552242299251
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.1263287533280655
      - -0.23630009051631046
      - -0.13796582239858957
      translation_m:
      - -0.010740942261360764
      - -8.329716374720918e-05
      - -0.011928025133043916
    lever_mm: 86.90548148815637
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.036183501898788294
      - 0.019967466013077907
      - 0.01175830364837939
      translation_m:
      - 0.007946021052682883
      - -0.012515811614399698
      - -0.0027511312352215874
    lever_mm: 81.63582244384901
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.050050425343626456
      - -0.04566417749565474
      - 0.016622455483798884
      translation_m:
      - -0.0059108406246259635
      - -0.009782669285366396
      - -0.0027563924068095547
    lever_mm: 63.65625323621788
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.014897498844500865
      - 0.02046937840822971
      - 0.06069624714430497
      translation_m:
      - -0.011074979955247735
      - 0.0013698098025765844
      - -0.006007911207089967
    lever_mm: 68.61808792313819
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.05635697167792803
      - 0.005973685814586565
      - -0.10628327909249419
      translation_m:
      - 0.011660841701798494
      - -0.005573304259971493
      - -0.0037112962197458784
    lever_mm: 72.80177425510806
  command_limits:
  - -1.0
  - 0.8790421501106581
  transmission: rocker
  lever_mm: 108.1231012338463
  half_range_deg: 10.643720790841325
  stroke_mm: 37.525
  rotation_range_deg: 21.392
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
    - 0.040544729029433554
    - 0.18118417661415054
    - 0.4186700248549008
    translation_m:
    - 0.0036826407676285888
    - 0.025095255116387983
    - -0.009515759062491393
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.002501333114127884
      - -0.0017130743151203818
      - 0.007591196111657453
      translation_m:
      - 0.00023770618273003728
      - 0.0036646157452200614
      - -0.0006481306007851605
    lever_mm: 14.812732766133127
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.02400738915468857
      - 0.009280421479019222
      - -0.10975731714015698
      translation_m:
      - 0.001750678355929956
      - 0.0006805307394290283
      - 0.0007761746756054858
    lever_mm: 8.072957348056898
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.006781291528797705
      - 0.008309937041173821
      - 0.025521163507707487
      translation_m:
      - 0.002706480570720473
      - 0.0003341621079085319
      - 0.002049621650952127
    lever_mm: 13.550862687006342
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.008900378512625963
      - -0.008029994856256134
      - -0.015891304162248848
      translation_m:
      - 0.003731351265967439
      - -0.006209327346724817
      - -0.00012775969842956667
    lever_mm: 28.78017786277825
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.003415346449649619
      - -0.007306070114214212
      - -0.025605457769093308
      translation_m:
      - -0.002254620821330504
      - -0.0027182859016861814
      - 0.0033377954987796952
    lever_mm: 19.302447441647352
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.01151457532096585
      - -0.017410658811205165
      - -0.020908325817087153
      translation_m:
      - -0.0002445180876166871
      - 0.017933015324823855
      - -0.008165680277869113
    lever_mm: 78.27722375034261
  command_limits:
  - -1.0
  - 0.3716515242847183
  transmission: rocker
  lever_mm: 107.60880491609478
  half_range_deg: 14.580962909241467
  stroke_mm: 37.158
  rotation_range_deg: 35.993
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
    - -0.054563580764128296
    - -0.32845512013155514
    - 0.1004791711793523
    translation_m:
    - -0.0034608486223691123
    - 0.0024331202232769004
    - 0.009019395369945192
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010111443391929483
      - -0.0016750120964397278
      - 0.0030144309344814226
      translation_m:
      - 0.0002212474158296978
      - -0.00048254289034802857
      - -4.548251350899811e-05
    lever_mm: 2.345916089760017
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.09271289196748506
      - 0.13296551693837177
      - -0.10124106230046181
      translation_m:
      - 0.003101984882284505
      - 0.00043889877894361004
      - 0.005965204018436362
    lever_mm: 29.667193984463815
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.010111983870722227
      - 0.042927115543358804
      - -0.01423075047868203
      translation_m:
      - -0.005343342762685006
      - 0.003536536782146819
      - 0.00475652795993701
    lever_mm: 35.13717681585977
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.024995890789620213
      - -0.003857684513200904
      - -0.00411679205805344
      translation_m:
      - 0.0017600254527171488
      - 0.0024380368945263768
      - 0.004887739718871843
    lever_mm: 25.26750708259275
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.05838584130380377
      - -0.05559983155868697
      - 0.008587126145673252
      translation_m:
      - 0.00394625164759613
      - -0.001805528791670698
      - 0.0031764959214841083
    lever_mm: 23.67972328296593
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.007667414858090482
      - 0.11440893693429599
      - -0.004753480912703325
      translation_m:
      - 0.000786154199937089
      - 0.000439733009973132
      - 0.00227928475940722
    lever_mm: 10.791144652272445
  command_limits:
  - -0.5235487384804224
  - 1.0
  transmission: rocker
  lever_mm: 43.86458414491119
  half_range_deg: 13.127246601869704
  stroke_mm: 15.178
  rotation_range_deg: 30.359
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
    - -0.08638746736941631
    - -0.009849065906096046
    - 0.042258090770187974
    translation_m:
    - 0.005826673787383316
    - -0.00627205520295736
    - 0.0004724666261323728
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.002374052429938753
      - 0.00018001409682621224
      - 0.0029325461318197594
      translation_m:
      - -6.40680468789751e-05
      - 0.000498290021917194
      - -0.00011134264858546518
    lever_mm: 2.697380517443056
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.2159508293846891
      - 0.397697715285767
      - 0.13649731477568988
      translation_m:
      - 0.00013341100359096588
      - 0.0031378772508238195
      - 0.013561321816837507
    lever_mm: 72.96837397609221
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04635489826765677
      - 0.10906930151380692
      - -0.098068814697151
      translation_m:
      - 0.000518570242418735
      - -0.0005405995930119432
      - -0.00513839823860395
    lever_mm: 27.21961784264496
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.05519234409632475
      - -0.02853064966641889
      - 0.06318758159573415
      translation_m:
      - 0.0032836815901505583
      - -0.0042489136919440324
      - -0.0021386599558610646
    lever_mm: 30.29868168092555
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.014488045542194817
      - -0.09720658712511678
      - 0.01582287403923248
      translation_m:
      - -0.003149419237290899
      - 0.004234832348958319
      - 0.00035136827461026797
    lever_mm: 27.725608512417196
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.06894390793161105
      - 0.009770404326187195
      - -0.023971131107682987
      translation_m:
      - 0.00039177430251723984
      - 0.0006076312236289275
      - -0.0033499272231766446
    lever_mm: 17.9642337596654
  command_limits:
  - -1.0
  - 0.8185476454271092
  transmission: rocker
  lever_mm: 44.94347578313985
  half_range_deg: 10.997787190394313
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
    - 0.06328658410278085
    - 0.016468026786066903
    - 0.02025873071294752
    translation_m:
    - 0.006342898846552392
    - 0.009043082960754449
    - 0.0024476878081453398
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0005321318189295226
      - -0.0028138188749589513
      - -0.005635794474431146
      translation_m:
      - -0.00030838404196316296
      - -0.0031776121314538715
      - 0.0010114048671094164
    lever_mm: 18.830909940157174
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07863010929509923
      - 0.10235202819540495
      - -0.17980361808805306
      translation_m:
      - 0.006904490070283437
      - -0.0006201305147642758
      - 0.00835739634584636
    lever_mm: 61.05600310724971
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.15973913807359466
      - 0.1123361702288618
      - 0.2199575851155695
      translation_m:
      - -0.004517781980629179
      - 0.002616779823437091
      - -0.0017425330761012808
    lever_mm: 30.94904080247346
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06216584099376957
      - -0.012304082740544899
      - 0.04535395121377326
      translation_m:
      - -0.0019202957530406772
      - 0.009659557044465767
      - 0.004531569945703921
    lever_mm: 60.95936956104874
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.07251259142741336
      - 0.02712308537947604
      - -0.007985448426427396
      translation_m:
      - 0.005298333060041379
      - -0.004256212546485407
      - 0.0063305583302043665
    lever_mm: 52.22525309494668
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.02327427150884112
      - -0.07989150192737872
      - 0.0335341377047802
      translation_m:
      - -0.0041470962464834555
      - -0.0013496121564540067
      - 0.0008782889809708077
    lever_mm: 25.015159550421192
  command_limits:
  - -0.9523501178419636
  - 1.0
  transmission: rocker
  lever_mm: 63.616993580486486
  half_range_deg: 10.244064226608629
  stroke_mm: 22.088
  rotation_range_deg: 7.658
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
    - -0.10312586054467135
    - 0.02124918755943642
    - 0.10437342582785819
    translation_m:
    - 0.0021726607526915106
    - 0.005524549623423102
    - -0.0017713233580726776
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0012568255244001505
      - 0.008959102525598017
      - 0.025720972491511226
      translation_m:
      - 0.00046344404126458135
      - -0.0049998733631811095
      - 0.001267873222231811
    lever_mm: 28.292415916933095
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0894800527572494
      - -0.0021893905678223645
      - -0.0383909876431783
      translation_m:
      - -0.0008654599517445977
      - 0.005686479171718034
      - 0.009754846310184
    lever_mm: 61.865384340912605
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04318263342565289
      - -0.25482595575895056
      - 0.015759872470986733
      translation_m:
      - 0.0036883310371427173
      - -0.003260925809287037
      - 0.0017680340699783041
    lever_mm: 28.57703640690934
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.003878439442944783
      - 0.02225101861731082
      - 0.004640477407345193
      translation_m:
      - 0.007415000715455151
      - -0.013754606193831405
      - -0.007809085348592002
    lever_mm: 95.43142536015615
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019591983908206212
      - 0.10077417121552511
      - 0.03069939823547424
      translation_m:
      - -0.007408232372320063
      - -0.011881208074722288
      - -0.010964365776979056
    lever_mm: 97.15298514984367
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0014969481578818583
      - -0.03982973795383796
      - -0.03229498593642839
      translation_m:
      - 0.01130203706319331
      - -0.0023550395066308867
      - -0.006384221870317674
    lever_mm: 72.07051578326768
  command_limits:
  - -1.0
  - 0.8961998369944143
  transmission: rocker
  lever_mm: 33.843672882448345
  half_range_deg: 10.547411517396366
  stroke_mm: 11.747
  rotation_range_deg: 16.107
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
    - 0.07865131457952802
    - -0.006240243112774765
    - 0.11034444420931493
    translation_m:
    - 0.0033429268274986416
    - 0.00018956003135179694
    - -0.0003516602837020504
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002904476455185934
      - -0.00042761254446093593
      - -0.00019669502668871936
      translation_m:
      - 2.1914158328020366e-06
      - -0.0007326449943718594
      - 0.0005077879770948872
    lever_mm: 4.727354155863314
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.03657413490622521
      - -0.16275271955093754
      - 0.05402083299487059
      translation_m:
      - 0.00800708016468217
      - -0.0019403154595676127
      - 0.0029924811157527823
    lever_mm: 46.4849097784731
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.10766232619760724
      - -0.2599306315192615
      - -0.09515878766326898
      translation_m:
      - 7.961151898832697e-05
      - 0.001710719133541123
      - 0.006656575418562608
    lever_mm: 36.450715879620155
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.010143079094487525
      - 0.047111132739494216
      - 0.020930510696622426
      translation_m:
      - -0.006033196534465057
      - 0.013962151400319712
      - 0.007229480289658909
    lever_mm: 89.30914210099264
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.01872647958550035
      - 0.07928071912858861
      - 0.009860193234681368
      translation_m:
      - 0.003633381734907708
      - 0.012418881434343351
      - 0.004730897865539226
    lever_mm: 73.06325973350867
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01653355172850907
      - -0.006644637452273937
      - -0.057202483933978
      translation_m:
      - 0.009131812590698346
      - -0.0032348997557298674
      - 0.006382043876999145
    lever_mm: 61.522821301859
  command_limits:
  - -1.0
  - 0.8400823187239346
  transmission: rocker
  lever_mm: 17.854345524765034
  half_range_deg: 10.86907895178823
  stroke_mm: 6.195
  rotation_range_deg: 14.301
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
