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
    - 0.15
    y:
    - -1.43
    - 0.5
    z:
    - -7.73
    - 8.85
  rotation_bounds_deg:
    x:
    - -2.4
    - 19.83
    y:
    - -5.18
    - 5.0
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
    - -29.22
    - 29.2
    y:
    - -29.11
    - 29.11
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
    - 2.98
    y:
    - -7.28
    - 9.16
    z:
    - -1.5
    - 2.05
  rotation_bounds_deg:
    x:
    - -4.84
    - 2.0
    y:
    - -6.39
    - 10.1
    z:
    - -3.39
    - 5.49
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
    - -2.96
    - 1.32
    y:
    - -7.25
    - 9.15
    z:
    - -1.49
    - 2.03
  rotation_bounds_deg:
    x:
    - -4.77
    - 1.99
    y:
    - -10.03
    - 6.36
    z:
    - -5.43
    - 3.38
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
    - -2.24
    - 2.36
    y:
    - -3.72
    - 4.72
    z:
    - -4.98
    - 6.23
  rotation_bounds_deg:
    x:
    - -6.29
    - 8.64
    y:
    - -7.99
    - 8.7
    z:
    - -4.28
    - 4.46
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
    - -2.36
    - 2.24
    y:
    - -3.72
    - 4.72
    z:
    - -4.98
    - 6.23
  rotation_bounds_deg:
    x:
    - -6.36
    - 8.7
    y:
    - -8.69
    - 8.02
    z:
    - -4.51
    - 4.31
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
    - 1.1
    y:
    - -12.58
    - 3.93
    z:
    - -3.13
    - 9.22
  rotation_bounds_deg:
    x:
    - -8.26
    - 26.3
    y:
    - -5.2
    - 16.22
    z:
    - -8.9
    - 25.99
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
    - -1.08
    - 2.54
    y:
    - -12.56
    - 3.93
    z:
    - -3.12
    - 9.21
  rotation_bounds_deg:
    x:
    - -8.27
    - 26.38
    y:
    - -16.06
    - 5.15
    z:
    - -25.83
    - 8.84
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
    - -0.75
    - 0.29
    y:
    - -1.04
    - 2.77
    z:
    - -1.95
    - 4.11
  rotation_bounds_deg:
    x:
    - -4.2
    - 5.47
    y:
    - -2.32
    - 1.25
    z:
    - -1.11
    - 1.19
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
    - -0.29
    - 0.76
    y:
    - -1.04
    - 2.78
    z:
    - -1.96
    - 4.12
  rotation_bounds_deg:
    x:
    - -4.22
    - 5.5
    y:
    - -1.24
    - 2.32
    z:
    - -1.19
    - 1.11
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
    - -0.06
    - 0.73
    y:
    - -0.35
    - 4.45
    z:
    - -1.78
    - 0.14
  rotation_bounds_deg:
    x:
    - -0.23
    - 0.02
    y:
    - -0.15
    - 0.02
    z:
    - -0.29
    - 0.03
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
    - -0.73
    - 0.06
    y:
    - -0.37
    - 4.46
    z:
    - -1.78
    - 0.15
  rotation_bounds_deg:
    x:
    - -0.34
    - 0.03
    y:
    - -0.02
    - 0.13
    z:
    - -0.03
    - 0.32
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
    - -4.4
    - 1.64
    y:
    - -2.31
    - 8.28
    z:
    - -3.41
    - 8.67
  rotation_bounds_deg:
    x:
    - -1.61
    - 1.48
    y:
    - -1.74
    - 4.05
    z:
    - -2.58
    - 1.07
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
    - -1.03
    - 4.3
    y:
    - -1.64
    - 8.13
    z:
    - -3.19
    - 8.18
  rotation_bounds_deg:
    x:
    - -1.96
    - 1.98
    y:
    - -4.54
    - 2.52
    z:
    - -0.68
    - 2.39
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
    - -35.06
    - 35.09
    y:
    - -54.1
    - 26.95
    z:
    - -51.05
    - 55.19
  rotation_bounds_deg:
    x:
    - -18.83
    - 20.19
    y:
    - -43.82
    - 47.75
    z:
    - -62.46
    - 60.1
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
    - -43.47
    - 40.81
    y:
    - -52.43
    - 26.54
    z:
    - -57.23
    - 62.37
  rotation_bounds_deg:
    x:
    - -14.08
    - 24.65
    y:
    - -46.58
    - 48.96
    z:
    - -59.57
    - 66.34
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
    - -28.06
    - 24.46
    y:
    - -26.43
    - 24.3
    z:
    - -22.39
    - 27.68
  rotation_bounds_deg:
    x:
    - -21.87
    - 20.58
    y:
    - -26.46
    - 20.02
    z:
    - -23.03
    - 19.7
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
    - -24.34
    - 29.86
    y:
    - -23.67
    - 26.3
    z:
    - -16.22
    - 25.71
  rotation_bounds_deg:
    x:
    - -17.4
    - 19.76
    y:
    - -22.82
    - 25.35
    z:
    - -34.51
    - 36.57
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
    - -66.47
    - 64.71
    y:
    - -59.01
    - 79.71
    z:
    - -45.82
    - 36.99
  rotation_bounds_deg:
    x:
    - -23.62
    - 21.79
    y:
    - -19.22
    - 22.48
    z:
    - -14.61
    - 21.11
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
    - -58.39
    - 49.06
    y:
    - -27.52
    - 35.04
    z:
    - -42.97
    - 38.37
  rotation_bounds_deg:
    x:
    - -22.12
    - 17.64
    y:
    - -15.01
    - 10.54
    z:
    - -23.36
    - 16.43
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.2947575374921354
    - -0.003270029111336935
    - 0.00017963782367850758
    translation_m:
    - -9.287199079195327e-08
    - 0.0004847013619312425
    - -0.007677880083633623
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0026292744140470024
      - -0.0038710656340218133
      - -0.00453210119877572
      translation_m:
      - 0.00040261552130428283
      - -0.0008776481020767439
      - 0.0006237586485424795
    lever_mm: 3.8155763579904987
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0029575103579117094
      - 0.06841294171891747
      - -0.19186699540839758
      translation_m:
      - 0.006635404351854051
      - -0.013254888634671298
      - -0.006791053205877671
    lever_mm: 54.11850334430665
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.025047051966774488
      - -0.025812223919551677
      - 0.15317844195149488
      translation_m:
      - -0.006289692989994189
      - -0.018855954845667048
      - -0.0050761996955034335
    lever_mm: 68.09464787560907
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015414410576175716
      - -0.06461879338503673
      - 0.09794208597661969
      translation_m:
      - -0.002035197525240478
      - -0.012416979177859064
      - 0.005927827531931527
    lever_mm: 46.16733632599235
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.010449606911712888
      - 0.061122686578752715
      - -0.10675613062266137
      translation_m:
      - 0.0034844732507339003
      - 0.000832797336946533
      - 0.00713601541707764
    lever_mm: 26.503492648759938
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.02090469062656266
      - 0.03834492478282826
      - 0.016359453714666607
      translation_m:
      - -0.0036223915898541217
      - 0.035346919033167536
      - -0.010624245835305503
    lever_mm: 123.09801337912522
  command_limits:
  - -0.1406266800820068
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 17.53422074833641
  stroke_mm: 8.775
  rotation_range_deg: 19.265
  servo:
    board: 0
    channel: 0
    min_pulse_us: 1467.0
    max_pulse_us: 1700.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: jaw.a1
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 0.0002761125786462466
    - -0.0867873349142238
    - 0.00021380815844554974
    translation_m:
    - 0.00014625181567590493
    - 6.012537727804303e-06
    - -3.543216281626413e-05
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.011679207240606957
      - -0.015432926591596653
      - -0.07089919512643625
      translation_m:
      - -0.003176167511555111
      - 0.0011752589547342283
      - -0.006557537531874381
    lever_mm: 42.49260081168699
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.02444867188539147
      - 0.14650144994896333
      - -0.09430115773492474
      translation_m:
      - -0.012352384984982052
      - -0.001304688743274818
      - -0.009041048653969258
    lever_mm: 88.45259960295077
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.02542951198082223
      - 0.04330822029384682
      - 0.005478312920696147
      translation_m:
      - 0.00031387196711000673
      - -0.001379638133632878
      - 0.004023101784552983
    lever_mm: 24.553648920552824
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.03148489290683301
      - -0.08751837892547522
      - 0.06962119223422901
      translation_m:
      - 0.0018719153810266408
      - 0.0032084626312344658
      - -0.003146017109286705
    lever_mm: 28.02640088737403
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.036636516982401265
      - -0.06124312507967674
      - 0.005085313787754368
      translation_m:
      - 0.006960961176312435
      - 0.003809233554385681
      - -0.0005782284758982472
    lever_mm: 45.80709914119867
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.06712875024490801
      - -0.047953497406177
      - -0.006618802319906676
      translation_m:
      - 0.0031421485658029587
      - 0.0008305784838407954
      - 0.0035193326966687496
    lever_mm: 27.581064177096447
  command_limits:
  - -0.9995467792704399
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002266617286772
  stroke_mm: 0.301
  rotation_range_deg: 9.943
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
    - 0.05099747581998797
    - -0.00032578388428385665
    - -6.296338897461571e-06
    translation_m:
    - -6.216895482142183e-07
    - -0.0013544535901016909
    - 0.0077307498832000585
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.003784456652158319
      - -0.00269170417213777
      - 0.003374746144010337
      translation_m:
      - 0.00047029625451006313
      - -0.0002487187187833503
      - -0.0010223205419543717
    lever_mm: 3.3737396222947518
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.001049140207905623
      - 0.009729047449631979
      - -0.00047843728989109275
      translation_m:
      - -0.0003351846975347903
      - -0.00043776232210783516
      - -0.0009607137403345815
    lever_mm: 3.242632193062561
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06486683973805014
      - -0.14599947321988951
      - -0.106409943030616
      translation_m:
      - -0.0014408298302088511
      - -0.0014263551326057083
      - 0.002201523531297122
    lever_mm: 8.761310308541239
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03100124612400649
      - 0.16242329157076577
      - 0.07109391035904765
      translation_m:
      - 0.0015169549997028334
      - -0.002928104671191681
      - 0.0025916147760968408
    lever_mm: 12.278171260907621
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.027237768903570977
      - 0.050451610619895865
      - 0.001292003414422386
      translation_m:
      - 0.002730185065674734
      - 0.0041728340362031146
      - -0.0035480460427171423
    lever_mm: 17.91590183835537
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0021767699199638393
      - -0.07156158536234677
      - 0.030565199856631264
      translation_m:
      - -0.0012502344725231099
      - 0.0022615639511687443
      - -0.0026309138429799223
    lever_mm: 10.795535707270293
  command_limits:
  - -0.001285151489839558
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.97432996009324
  stroke_mm: 7.859
  rotation_range_deg: 2.926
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
    - -0.4794061585494609
    - 0.030766807018258666
    - 0.00019959542165189298
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9994546406010096
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002727540739942
  stroke_mm: 0.0
  rotation_range_deg: 55.034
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
    - 0.030198934320828708
    - 0.47701913814854363
    - -5.016214283898338e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999824928151165
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000087536690678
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
    - 0.4793709268128312
    - 0.03102939244165589
    - 0.0001991709141861538
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -1.0
  - 0.9994543346424095
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.002729071367805
  stroke_mm: 0.0
  rotation_range_deg: 55.032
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
    - 0.030466892126259353
    - -0.47698453347372277
    - 4.863228720313023e-06
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999826218369089
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000086891570463
  stroke_mm: 0.0
  rotation_range_deg: 54.769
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
    - -0.001959036312534298
    - -0.028576340567372096
    - 0.07934181611208158
    translation_m:
    - 0.0008253171078941682
    - 0.007932923990929841
    - -8.732956243469073e-05
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0009114673616474058
      - 0.008546151812604553
      - 0.0019329698879989483
      translation_m:
      - 7.975380511132762e-06
      - -1.734829417278348e-05
      - 4.243149709316416e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.006015211884447376
      - -0.022885882550288953
      - -0.019446505222761687
      translation_m:
      - 0.0006830992826730284
      - -0.00022433816616589607
      - 4.413140443129512e-05
    lever_mm: 3.2058153218201326
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0023028739699575977
      - -0.002694733705758883
      - 0.0003086321155951091
      translation_m:
      - -0.00017554229191813758
      - -8.696413902713872e-05
      - 4.29641003112089e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06433254785720748
      - -0.0021166571327146198
      - -0.006187125850928961
      translation_m:
      - -0.0007118233809727815
      - -0.0009882202902237885
      - 0.0004929656154930556
    lever_mm: 5.8472711630185765
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.002914213764568287
      - -0.01458050865387822
      - 0.003377109917982081
      translation_m:
      - -9.767289221560032e-05
      - 0.0002785449952526042
      - 0.00018237608218815105
    lever_mm: 1.5441481244130577
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.00045772914196871503
      - -0.0005261788985343759
      - 0.0009020029053301738
      translation_m:
      - -4.717610160911653e-06
      - -1.371172243967481e-05
      - -4.572724877820071e-05
    lever_mm: 1.0
  command_limits:
  - -0.5402098586791536
  - 1.0
  transmission: rocker
  lever_mm: 35.497173105247775
  half_range_deg: 12.985243463609248
  stroke_mm: 12.285
  rotation_range_deg: 7.444
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1350.0
    max_pulse_us: 1583.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.0016254794595184502
    - -0.028236887425981055
    - 0.0784824473671204
    translation_m:
    - 0.0008201477129897522
    - -0.007933487046436186
    - 9.016814029544759e-05
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.000981521512355143
      - 0.00858680497453595
      - 0.001961408651905217
      translation_m:
      - 8.017529158586533e-06
      - 1.8295282179273678e-05
      - -4.262771682568699e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0022907052648876484
      - -0.002776728611891932
      - 0.00026859886047523863
      translation_m:
      - -0.00017521044092410368
      - 8.747635667529337e-05
      - -4.2087780547802484e-05
    lever_mm: 1.0
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.006247816232993474
      - -0.0226102818438678
      - -0.01951441373947716
      translation_m:
      - 0.0006817549933445104
      - 0.00022599362315994204
      - -4.151706525976369e-05
    lever_mm: 3.197176692615009
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.06474867551957181
      - -0.002462977642815559
      - -0.006201769733770372
      translation_m:
      - -0.0006976007680282237
      - 0.0009821924115117268
      - -0.0004939011561525197
    lever_mm: 5.786243871533582
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0005395775771020563
      - -0.0004651649945171384
      - 0.0008913441452068339
      translation_m:
      - -4.818617939936219e-06
      - 1.3282036621522942e-05
      - 4.498997626849877e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0029584178305497133
      - -0.014247141298939899
      - 0.0033569839573981794
      translation_m:
      - -9.872925761875708e-05
      - -0.0002821282784907846
      - -0.00018989222234033212
    lever_mm: 1.573725101511666
  command_limits:
  - -1.0
  - 0.5379682877975047
  transmission: rocker
  lever_mm: 35.44665937724582
  half_range_deg: 13.004169304844135
  stroke_mm: 12.267
  rotation_range_deg: 7.351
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
    - -0.08465079444033433
    - -0.04953930689785345
    - 0.04674401686763619
    translation_m:
    - 0.0008302324573300778
    - 0.0032050578825297904
    - 0.004717868867761107
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0012488962935889754
      - 0.019079835058215946
      - 0.006184664049697326
      translation_m:
      - 0.0004368550020416534
      - -0.000435908740389909
      - 0.0009944429005547615
    lever_mm: 6.366800098469548
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0032208781305929544
      - -0.026557124283308756
      - -0.0012425930876343771
      translation_m:
      - -7.158432310529526e-05
      - -5.283219438575376e-05
      - -0.0001474844358801093
    lever_mm: 1.0
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.003413476600264142
      - 0.045158278513530305
      - 0.008117408555423332
      translation_m:
      - 0.0006339206188065675
      - 0.00034660083060606296
      - -0.00028389086421464485
    lever_mm: 4.22283811502123
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.014500404835736955
      - -0.011995196623779762
      - 0.0368569866100941
      translation_m:
      - -0.0003219968031038407
      - 0.00023414804144221104
      - -0.0006897026352024909
    lever_mm: 4.332201159010088
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.05375929944925456
      - -0.011134628345167381
      - -0.01404274592035893
      translation_m:
      - 7.761951856971037e-05
      - -0.00034573495678086417
      - -0.0011123187367059646
    lever_mm: 6.350592634902371
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.00912062234200527
      - -0.0004558608834137914
      - 0.0003156862822078319
      translation_m:
      - 2.0365629544078152e-05
      - 4.7717056236080555e-05
      - 2.706457037527398e-05
    lever_mm: 1.0
  command_limits:
  - -0.8881091882625813
  - 1.0
  transmission: rocker
  lever_mm: 31.354230102557118
  half_range_deg: 10.592607739176247
  stroke_mm: 10.882
  rotation_range_deg: 11.754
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
    - -0.08543039025139558
    - 0.05038375771832048
    - -0.047017499986780925
    translation_m:
    - -0.0008330496537945971
    - 0.003205722119453945
    - 0.004720054942951577
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0031712456010642245
      - 0.02644434961413107
      - 0.0013063940938092384
      translation_m:
      - 7.041440633028427e-05
      - -5.1744981271154255e-05
      - -0.00014597325877680265
    lever_mm: 1.0
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0015927561326709596
      - -0.01921438886103595
      - -0.005926227307571947
      translation_m:
      - -0.0004363313610489851
      - -0.0004342711936877049
      - 0.0009874845274619234
    lever_mm: 6.331119594723227
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.003112741200703011
      - -0.044972581069775405
      - -0.008032631267966517
      translation_m:
      - -0.0006331075690478799
      - 0.00034622086342756756
      - -0.00028103186622013387
    lever_mm: 4.213199623807848
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.01443859498518498
      - 0.011552580323390751
      - -0.036610325340105755
      translation_m:
      - 0.00031544759910663014
      - 0.00023612557296155475
      - -0.0006788190064401232
    lever_mm: 4.270369885878081
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.009217844249724695
      - 0.0005766134104532929
      - -0.00029189504319005496
      translation_m:
      - -2.0942183432263916e-05
      - 4.545427509790368e-05
      - 2.667539787688726e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05402958048891754
      - 0.011189820657665496
      - 0.014173927900393164
      translation_m:
      - -7.764554720812712e-05
      - -0.0003430481203614374
      - -0.0011186784584599806
    lever_mm: 6.380139848832318
  command_limits:
  - -0.8883654196613465
  - 1.0
  transmission: rocker
  lever_mm: 31.372392799278693
  half_range_deg: 10.591170433308791
  stroke_mm: 10.889
  rotation_range_deg: 11.876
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
    - -0.3781770913074171
    - -0.27041068059359386
    - -0.41197319976088875
    translation_m:
    - 0.0015317471903545637
    - 0.011344036808376185
    - -0.008099023371913922
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.07481480423466351
      - -0.10353449839861865
      - 0.006736492396026381
      translation_m:
      - -0.0016247559342607517
      - 0.0024691982026880683
      - -0.0008082148328167329
    lever_mm: 11.11563314374569
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.002191107729946986
      - 0.006542516466998287
      - 0.0023810286665921026
      translation_m:
      - 1.3834323220047476e-05
      - -1.0400759393053335e-05
      - 6.582673918701919e-05
    lever_mm: 1.0
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0646359231285679
      - -0.050690983821718646
      - -0.012760706804209482
      translation_m:
      - 0.00016913064195890246
      - -0.0008929096336013638
      - -0.0011247161034211063
    lever_mm: 5.245250899841358
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0008804718340598099
      - -0.00773514055310502
      - -0.002199004903769986
      translation_m:
      - -0.00023029366230074274
      - -0.00010024323981103226
      - 0.0001750503054102904
    lever_mm: 1.110536857264133
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.030117724314406014
      - 0.007765248987195344
      - -0.001524396643944748
      translation_m:
      - 0.000517206408839533
      - -0.0018134713721325354
      - -0.0025263572437654257
    lever_mm: 11.435779225898834
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002403361608759988
      - -0.0024259451245394158
      - 0.002432923392289754
      translation_m:
      - -1.300941763736562e-06
      - -1.4065290873164119e-05
      - -3.252584054548798e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.2498223332212635
  transmission: rocker
  lever_mm: 50.865585205223525
  half_range_deg: 16.002274458044337
  stroke_mm: 17.526
  rotation_range_deg: 44.482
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
    - -0.3792766242533797
    - 0.26797847727585145
    - 0.4096988804611504
    translation_m:
    - -0.0015171815877474445
    - 0.011334627198386876
    - -0.008094664681308364
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0022353293091013924
      - -0.0065143516541983585
      - -0.0023883296252036174
      translation_m:
      - -1.3816317036970644e-05
      - -1.0191962119972459e-05
      - 6.58580650309842e-05
    lever_mm: 1.0
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.07385205464181743
      - 0.10231970394467142
      - -0.007553174212204948
      translation_m:
      - 0.0016065919222750004
      - 0.0024591584209359796
      - -0.0007957206307002265
    lever_mm: 11.039878634015317
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0009604170986819299
      - 0.007754094958017367
      - 0.002195460846833009
      translation_m:
      - 0.00022939691271939243
      - -0.00010163766128343738
      - 0.00017161330623095895
    lever_mm: 1.1027152472590043
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - -0.06443862275004268
      - 0.050005415186814915
      - 0.013146893199803956
      translation_m:
      - -0.0001656496956138641
      - -0.000894646878776468
      - -0.0011254395384024726
    lever_mm: 5.249911881834922
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0024473301069580064
      - 0.002457647775053383
      - -0.002444859637584683
      translation_m:
      - 1.2902052983215211e-06
      - -1.3188976670050923e-05
      - -3.1174368665597606e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.030629412867812535
      - -0.008159469701765372
      - 0.0013793702804251232
      translation_m:
      - -0.0005182599966729821
      - -0.0018149609382285784
      - -0.00252276586767642
    lever_mm: 11.429490381961728
  command_limits:
  - -1.0
  - 0.24986819344346742
  transmission: rocker
  lever_mm: 50.82490796893961
  half_range_deg: 16.001687301841574
  stroke_mm: 17.512
  rotation_range_deg: 44.348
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
    - -0.0034192321918435657
    - 0.0036775206834079883
    - 0.0011902867231129732
    translation_m:
    - 4.062396668334331e-05
    - -0.00030326321609102817
    - -0.0003228767317311597
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.009193992025979616
      - 0.006341041745900417
      - -0.003707681472694983
      translation_m:
      - 1.2270211460536721e-05
      - -0.0001477241839167439
      - 8.511296748770419e-05
    lever_mm: 1.0
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.003534679664116879
      - 0.00896785057409698
      - 0.013333749292278757
      translation_m:
      - -3.823769402353908e-05
      - -0.00032571469034283786
      - 0.00014567020696872602
    lever_mm: 1.1453677783226786
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004637761875129763
      - 0.0014995075826212884
      - 0.013381217990283429
      translation_m:
      - 0.0008084772567842128
      - -0.004847782127159608
      - 0.001131839651337801
    lever_mm: 16.09740988675745
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00040915595571231487
      - -0.0007829609351104455
      - 7.578496561136525e-05
      translation_m:
      - 2.0264101980740158e-05
      - 6.816650494029499e-06
      - 5.268363314447091e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.09538326040903344
  transmission: rocker
  lever_mm: 1.4197841868282577
  half_range_deg: 18.25844955174108
  stroke_mm: 0.487
  rotation_range_deg: 0.324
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
    - 0.0033115476755456604
    - 0.0036852818094578956
    - 0.0011692435238212248
    translation_m:
    - 4.073112618051973e-05
    - 0.00030416213555885935
    - 0.0003241212625665809
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.009046060581648864
      - 0.00624816508424486
      - -0.003661544699742409
      translation_m:
      - 1.1450528254562005e-05
      - 0.0001489684313354027
      - -8.31629981149005e-05
    lever_mm: 1.0
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0034855097238265325
      - 0.00881222832256832
      - 0.013118570742561605
      translation_m:
      - -3.7604640742610866e-05
      - 0.00032355941465038375
      - -0.0001461601861476152
    lever_mm: 1.121413564554207
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00010370875411544182
      - -0.0006644102534237485
      - 0.0002858918624355241
      translation_m:
      - 2.7770247024415354e-05
      - -2.085335799176934e-05
      - -6.56576210208447e-05
    lever_mm: 1.0
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.004953426437378647
      - 0.0022502328678289316
      - 0.01349819256078094
      translation_m:
      - 0.0008118776760155664
      - 0.004833007678723848
      - -0.0011455875577775845
    lever_mm: 15.808076402130759
  command_limits:
  - -0.07732702029350208
  - 1.0
  transmission: rocker
  lever_mm: 1.4019784039881145
  half_range_deg: 18.56446522110927
  stroke_mm: 0.481
  rotation_range_deg: 0.314
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1479.0
    max_pulse_us: 1712.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.003954177502686616
    - 0.0025171410961355688
    - 0.004991858815768934
    translation_m:
    - -0.0007277778837767053
    - -0.004447032491762574
    - 0.0017775290673613204
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0006698020500730578
      - -0.0014240865373095395
      - -0.000315921790240972
      translation_m:
      - 7.5032702718449535e-06
      - -5.059052702553687e-06
      - -2.2123857516408797e-05
    lever_mm: 1.0
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00020066858999973278
      - 0.00021944761188593146
      - -0.0001063773971126734
      translation_m:
      - -7.893299946864254e-06
      - 9.541127653257397e-06
      - -2.0128629588729005e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008046687090145778
      - 0.004379359404364109
      - 0.003539856423488474
      translation_m:
      - 9.396561694485378e-05
      - 5.690688608332218e-05
      - -0.00014850288737373082
    lever_mm: 1.0
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.012389405392564478
      - -0.005326804402133897
      - -0.007529993800043851
      translation_m:
      - 2.5554207023898526e-05
      - -0.00011483077981002589
      - -3.892184025692522e-05
    lever_mm: 1.0
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.005859342884765773
      - 0.003749817509483413
      - 0.006426755112796764
      translation_m:
      - 3.9384676088841834e-05
      - 3.0869279248908975e-05
      - -0.0001045757691400796
    lever_mm: 1.0
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0009510303556664353
      - -0.002131629674975883
      - -0.0069045418596644275
      translation_m:
      - 4.138170722790541e-05
      - -0.0002643054550781029
      - -6.122698516601795e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.07752845657777412
  transmission: rocker
  lever_mm: 15.218011771691708
  half_range_deg: 18.560994726320192
  stroke_mm: 5.22
  rotation_range_deg: 0.423
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1479.0
    max_pulse_us: 1712.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.005894348192248315
    - -0.0022453909965865974
    - -0.005500203414206925
    translation_m:
    - 0.0007273621763201379
    - -0.00445038285041087
    - 0.0017782325827120147
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00030894159902215444
      - -0.00014900232434138805
      - 0.0001865737344977441
      translation_m:
      - 3.425197688048087e-06
      - 1.971967292915504e-05
      - -3.137536136550686e-05
    lever_mm: 1.0
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00013090308813110355
      - 0.00036724269889384275
      - -5.430013980226969e-05
      translation_m:
      - -1.5707656039989244e-05
      - -1.3238083557177327e-05
      - -1.8625821053576035e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.01255085694276716
      - 0.004025148563103876
      - 0.004238845211395269
      translation_m:
      - 7.23247333989723e-05
      - -3.330195920150324e-05
      - -8.231466657269954e-05
    lever_mm: 1.0
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.009326914788182832
      - -0.005963361980069378
      - -0.00785547233208538
      translation_m:
      - 3.9664029351100115e-05
      - -1.795610531652558e-05
      - -1.3404555778415761e-05
    lever_mm: 1.0
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.002122199461920745
      - 0.002671583852273999
      - 0.004986389170194568
      translation_m:
      - 3.995228367491558e-05
      - -0.00021364640870610475
      - -7.128063264642933e-05
    lever_mm: 1.0
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.006692112975128274
      - -0.002035230959534558
      - -0.012029994846361178
      translation_m:
      - 3.862847689956745e-05
      - -5.7964592881030006e-05
      - -9.111840117850652e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.082168282278129
  transmission: rocker
  lever_mm: 15.291557517109561
  half_range_deg: 18.481413960772304
  stroke_mm: 5.246
  rotation_range_deg: 0.519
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
    - -0.013402847402968631
    - 0.058449373369896244
    - -0.012027001753282687
    translation_m:
    - -0.0012351856704889096
    - 0.0018630922765056756
    - 0.0023652865150623945
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00535651422459027
      - 0.013125475053144446
      - 0.004885446878477984
      translation_m:
      - 0.0016282351015846196
      - 5.315986886537339e-05
      - 0.0030767563613954677
    lever_mm: 10.689070749425216
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.010222086468334154
      - -0.022348043111120267
      - -0.0008611756166837155
      translation_m:
      - 0.0045478258390856735
      - -0.004152421699497387
      - -0.010523949075047525
    lever_mm: 37.43742321620166
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.007357703478161553
      - 0.01070485341550851
      - -0.013307159892320848
      translation_m:
      - -0.004023209899398869
      - -0.0021153274610271355
      - -0.010319073519526118
    lever_mm: 34.62019411642059
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019911385220461396
      - -0.00550385620602937
      - 0.019662641189873275
      translation_m:
      - 0.00030636794079497723
      - -0.0009242315168040905
      - 0.0003434774236201701
    lever_mm: 3.1700676452726477
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01065813829209221
      - 0.05103908751987342
      - 0.012651115253592797
      translation_m:
      - 0.009609162415080554
      - -0.002684700497470925
      - -0.014184810995281506
    lever_mm: 53.24587787372699
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0017012100590757307
      - -0.0006055929000218273
      - -0.009025332395561959
      translation_m:
      - -0.009203415647387098
      - 0.0023392445662239188
      - -0.01340701973214001
    lever_mm: 50.44305841380981
  command_limits:
  - -0.05218696136732215
  - 1.0
  transmission: rocker
  lever_mm: 9.992118835279824
  half_range_deg: 19.008028738552227
  stroke_mm: 3.424
  rotation_range_deg: 3.687
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1283.0
    max_pulse_us: 1517.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.013322884116279242
    - 0.05995577114630263
    - -0.0070415866050082335
    translation_m:
    - -0.0011885779954508408
    - -0.0022510901226004735
    - -0.004009261779259507
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004345642839784068
      - 0.011533876212494427
      - 0.000800911658896673
      translation_m:
      - 0.0016201040771237308
      - -0.0004930293477285267
      - -0.00474793313634866
    lever_mm: 15.478007843911632
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.009500779915273913
      - -0.0049174405435670945
      - 0.016374543552917346
      translation_m:
      - 0.004578648168858134
      - -0.004169923561588167
      - -0.010675467583658229
    lever_mm: 37.89503738070894
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00977738679363581
      - 0.008914810082147064
      - -0.016297830353657533
      translation_m:
      - -0.004250593190574612
      - -0.0019706471728328937
      - -0.010940132313870927
    lever_mm: 36.54230939207805
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.014249884675874881
      - 0.0057133904594790265
      - 0.018585195793636756
      translation_m:
      - -1.0199432036725855e-05
      - 0.0004423952268274269
      - 0.00027670759947213166
    lever_mm: 1.6025006197011975
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.010613440231021651
      - -0.011454300607153836
      - -0.005300745977077217
      translation_m:
      - 0.009517278175478929
      - -0.0033433850848450025
      - -0.013283480901771071
    lever_mm: 51.21432277580679
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.02577126417266102
      - 0.0010723504735428002
      - 0.005846870859765728
      translation_m:
      - -0.008440648656054778
      - 0.0007259212454400865
      - -0.012357158059071817
    lever_mm: 46.00307628105539
  command_limits:
  - -1.0
  - 0.05225111706368143
  transmission: rocker
  lever_mm: 14.582151351579665
  half_range_deg: 19.006869820019983
  stroke_mm: 4.997
  rotation_range_deg: 3.727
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
    - -0.09744148669630803
    - 0.18180401369661556
    - 0.2747068120213701
    translation_m:
    - -0.010635841161423546
    - -0.015126860006914298
    - 0.010506837520541422
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.001927078221388676
      - 8.5435947964764e-05
      - 0.001044117156459225
      translation_m:
      - -0.00018056896029889567
      - 0.00035911386228583203
      - 0.00032553683657472493
    lever_mm: 2.125602131276148
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.004447877247653523
      - -0.008280369878601914
      - -0.0012618853219532303
      translation_m:
      - -6.109768448214468e-05
      - 0.0003109264794663724
      - 0.0003514389251299616
    lever_mm: 1.9445983413894965
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.014923710612415571
      - -0.16150639873187653
      - -0.05437891698142758
      translation_m:
      - 0.0016368241577685032
      - -0.007714261229796884
      - 0.014301398149206545
    lever_mm: 67.11395875329369
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0860811083408057
      - -0.08542332995338225
      - -0.14038711796836292
      translation_m:
      - 0.00052207376784609
      - 0.0016503717143918771
      - -0.004503251992413746
    lever_mm: 19.826041040648246
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0473283272924737
      - 0.04320605112873255
      - -0.11587356984345452
      translation_m:
      - -0.0040802634122340245
      - -0.006246369890737289
      - 0.0012966890273175698
    lever_mm: 31.12014131037951
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.02896007752169851
      - -0.048614489103251786
      - 0.03964912257328963
      translation_m:
      - -0.01184281022247938
      - -0.011413230509478178
      - 0.002391262002413958
    lever_mm: 68.3003547911046
  command_limits:
  - -0.4200738349983513
  - 1.0
  transmission: rocker
  lever_mm: 87.40107192488699
  half_range_deg: 14.08377473557438
  stroke_mm: 30.202
  rotation_range_deg: 27.951
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1338.0
    max_pulse_us: 1571.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.029791233833601365
    - 0.06618418232996744
    - -0.3207869805338761
    translation_m:
    - 0.0005185215868213702
    - -0.01322434268272739
    - -0.008801594778228158
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00013634764275713591
      - -0.00033103350190468806
      - 0.0021883413997870285
      translation_m:
      - -4.308534127013799e-05
      - 0.00012416270551440708
      - 0.000109986485913241
    lever_mm: 1.0
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.003676210821531674
      - -0.001545648811006652
      - -0.0009973964701560007
      translation_m:
      - -4.327734421689392e-05
      - 0.00025787930017304807
      - 6.559251714925998e-05
    lever_mm: 1.2237573631741618
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.008531023002043132
      - -0.029946493931969236
      - 0.0981894017073701
      translation_m:
      - 0.007379827944999916
      - -0.007359176156806599
      - -0.002099154550890176
    lever_mm: 48.25979421667383
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0623504462904437
      - 0.07949750533122621
      - -0.02145894408474732
      translation_m:
      - 0.0035799784336224298
      - 0.00038788517280590736
      - 0.0038987617247505054
    lever_mm: 24.091693738245613
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.0468276508086512
      - -0.0901221649972847
      - 0.13930088002900828
      translation_m:
      - 0.0018920743697977557
      - 0.004769949790517082
      - -0.0023618073738579893
    lever_mm: 25.642685712373815
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0037037080460178102
      - 0.021653900600938674
      - -0.04216573757839385
      translation_m:
      - 0.00589008673925923
      - -0.004072705757807141
      - 0.003366869905297908
    lever_mm: 35.92021277255766
  command_limits:
  - -0.5715461669308438
  - 1.0
  transmission: rocker
  lever_mm: 72.14906662386282
  half_range_deg: 12.726320372158753
  stroke_mm: 24.978
  rotation_range_deg: 29.615
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1414.0
    max_pulse_us: 1647.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.15920808781982798
    - 0.01612292518620156
    - 0.1516446858866453
    translation_m:
    - -0.0011154717470519574
    - 0.0004024708247902109
    - -0.001025788862229613
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.004483896531294843
      - 0.003790112129077525
      - 0.008088297375717854
      translation_m:
      - 0.0002812717206367133
      - -9.409198939270792e-05
      - 0.00011756692344746809
    lever_mm: 1.1136621325121163
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.06626225737561596
      - 0.012145308258712684
      - -0.007242883811115493
      translation_m:
      - -0.0005824973471398779
      - -0.004254411026527458
      - -0.0010326998893699904
    lever_mm: 15.416458267337923
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.015025879925953625
      - -0.003805611202841934
      - 0.02804194576276574
      translation_m:
      - 0.001455067885469545
      - 0.008357789200422624
      - -0.0040309965998161215
    lever_mm: 32.78562407698087
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.04141970394487895
      - -0.024387601691372107
      - 0.02531388060566363
      translation_m:
      - -0.0012886082526227677
      - 0.0057830027470546904
      - -0.0010500210805003012
    lever_mm: 21.003623336747157
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.016670978450591716
      - -0.06329131521328576
      - 0.016235157113544573
      translation_m:
      - -0.0015326343597283853
      - -0.012126980334176085
      - 0.0048854309154341465
    lever_mm: 45.94911801823611
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.006205923838650055
      - -0.013179330559905184
      - -0.07368844938330767
      translation_m:
      - -0.0036837358155053382
      - -0.004283086396980423
      - -0.0007640665625532446
    lever_mm: 19.89916218279299
  command_limits:
  - -0.20138547613700644
  - 1.0
  transmission: rocker
  lever_mm: 5.473161229871303
  half_range_deg: 16.64744613386619
  stroke_mm: 1.884
  rotation_range_deg: 15.175
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1310.0
    max_pulse_us: 1543.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - -0.13526215819845444
    - -0.12927646424479672
    - -0.023466014534826878
    translation_m:
    - 0.001955393664404345
    - -0.0010130515799718336
    - 0.003860759284646035
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.003675165283590077
      - -0.002288647859603754
      - 0.0028239997181296293
      translation_m:
      - 2.1861191525592243e-05
      - 0.0001580256050072873
      - 4.0999973425919045e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0004606693264355838
      - 0.2558289668296487
      - 0.01274044095718805
      translation_m:
      - -0.0010501863053429656
      - 0.0011480649188711411
      - 0.01424620879685265
    lever_mm: 64.91985905648747
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0029065378621720784
      - 0.016113571668461606
      - 0.08003840498953099
      translation_m:
      - 0.007367513263998016
      - 0.002343799775299268
      - 0.004942240850473815
    lever_mm: 41.56787556550605
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.009923378193147894
      - 0.021132841217506672
      - -0.05068816241589209
      translation_m:
      - 0.008155208134043761
      - -0.0021160538292443604
      - 0.004266482332586216
    lever_mm: 42.78154839155987
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.03211086995397185
      - -0.038560303208607406
      - 0.06494860273208367
      translation_m:
      - -0.0036337416572712385
      - -0.0005681864847846873
      - 0.0014070930634784385
    lever_mm: 17.838765351538456
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.03284119093391061
      - -0.008656737823307116
      - -0.033635354950068905
      translation_m:
      - -0.008994970819163258
      - -0.0007771481096620127
      - -0.0024906852345931876
    lever_mm: 42.42727737073435
  command_limits:
  - -0.5682625442972351
  - 1.0
  transmission: rocker
  lever_mm: 20.134700007181195
  half_range_deg: 12.752966697270919
  stroke_mm: 6.97
  rotation_range_deg: 16.944
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1414.0
    max_pulse_us: 1647.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - 0.10581692688496884
    - -0.032468433683165196
    - -0.08323311127080311
    translation_m:
    - 0.0011113621229326695
    - -0.002091399124501055
    - -0.004363243790527665
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0038092525021094594
      - -0.006149618479890533
      - 0.005995852184360852
      translation_m:
      - 5.3065650551809255e-05
      - -0.0002052078752361612
      - 4.8130620513324156e-05
    lever_mm: 1.0
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.006131800772914399
      - 0.12562796857182554
      - 0.09591148940038074
      translation_m:
      - 0.0018794789999629013
      - -0.002140276455202575
      - 0.005444214911675028
    lever_mm: 27.764973066351008
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.007247802881646441
      - 0.08847830506174593
      - 0.018604338892073084
      translation_m:
      - 0.004229997865332422
      - -0.001025805963906259
      - -0.0029431320436244944
    lever_mm: 23.742930181699645
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.03241683832854307
      - -0.06477171040705079
      - -0.004600794960036703
      translation_m:
      - 0.00905493965466048
      - -0.000555914455368658
      - -0.006044847523127729
    lever_mm: 49.26139154918404
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.06289704386027653
      - -0.03855671905296703
      - -0.048495629620405475
      translation_m:
      - -0.010087623554694666
      - -0.0001268112628566007
      - 0.002985533678060031
    lever_mm: 47.54192195158496
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.004965569221577742
      - -0.004066645814568292
      - 0.07766249845541974
      translation_m:
      - -0.0025049443092810303
      - -0.0010736714812379915
      - -0.0028142828133294493
    lever_mm: 17.702921948327514
  command_limits:
  - -1.0
  - 0.5643013591859869
  transmission: rocker
  lever_mm: 22.433913149022665
  half_range_deg: 12.785260258552334
  stroke_mm: 7.766
  rotation_range_deg: 12.412
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1414.0
    max_pulse_us: 1648.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.15108656042708335
    - -0.025756396318198697
    - 0.0966193256800446
    translation_m:
    - 0.013861555390498716
    - -0.004801945239898205
    - 0.008837065079076955
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0043987209615362335
      - -0.002747725561737862
      - -0.005041849939522436
      translation_m:
      - -0.00036008995427653064
      - 0.00020687391470534375
      - -0.00012834494018031236
    lever_mm: 2.4311542778385866
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.022339746163463958
      - -0.012561882731930802
      - -0.1595186774625148
      translation_m:
      - 0.003143642009767099
      - 0.0010002449877361086
      - 0.0017745530779231145
    lever_mm: 20.951611999798175
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.016411632735161722
      - -0.13818520425085035
      - 0.12233839339223301
      translation_m:
      - 0.0025648983965540877
      - 0.0006172076245323008
      - 0.003101999457928425
    lever_mm: 22.775952478187655
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0067424979068961355
      - -0.011556943086722272
      - 0.009838459376196394
      translation_m:
      - -0.0034043913440182493
      - 0.00085247679588714
      - -0.00013448682783859473
    lever_mm: 19.64361676909315
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.021190067128845115
      - 0.055810508593585995
      - -0.007548363639497312
      translation_m:
      - 0.003604359503158858
      - -0.002151556483586416
      - -0.001955955002459705
    lever_mm: 25.90205763252471
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.027000205803613238
      - 0.06177242364126835
      - -0.06583401693814826
      translation_m:
      - -0.003759266945681619
      - 0.0007622919223804765
      - 0.0013016057082444203
    lever_mm: 22.655660137109372
  command_limits:
  - -0.9418846953015747
  - 1.0
  transmission: rocker
  lever_mm: 95.78772462667851
  half_range_deg: 10.299272685134376
  stroke_mm: 33.256
  rotation_range_deg: 20.158
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1387.0
    max_pulse_us: 1620.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a1
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.0626478124460242
    - -0.01130993670478841
    - 0.0012304582489954929
    translation_m:
    - 0.006155638292891862
    - 0.01688616662776195
    - -0.0017470317423784287
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.003460028638170278
      - 0.003073561923364518
      - 0.0003836366747054722
      translation_m:
      - 1.8688082368386486e-05
      - 5.0267720554241834e-05
      - -0.0002345396981408573
    lever_mm: 1.2421397789136064
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.02632205849757876
      - 0.047472783110306005
      - 0.17112159344093014
      translation_m:
      - -0.0011755944805886239
      - 0.0022606069241185166
      - 0.0016369017425605862
    lever_mm: 15.63562380031405
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.11133639311525872
      - -0.11970399069199925
      - -0.17446514403572638
      translation_m:
      - 0.0010749367446480278
      - -0.001526860314522364
      - 0.004810476828236456
    lever_mm: 26.641129372731772
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.01665494037145315
      - -0.003848013475991951
      - -0.08431475416705446
      translation_m:
      - -0.00353641939038193
      - -0.003419416967820267
      - 0.0002398096780914289
    lever_mm: 25.427217628835802
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.03373528034651495
      - 0.05278194408505955
      - 0.03516871271892009
      translation_m:
      - 0.0012030938828084083
      - 0.0022092881738907744
      - 0.0006899291830002833
    lever_mm: 13.467353249751943
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.010649720397029735
      - -0.0029211337220521874
      - 0.02079193649424297
      translation_m:
      - -0.0014626067945940834
      - -0.0026949897739762378
      - 0.0009408604418664872
    lever_mm: 16.559246342468555
  command_limits:
  - -0.7907760348472209
  - 1.0
  transmission: rocker
  lever_mm: 93.22966031736996
  half_range_deg: 11.168342445294277
  stroke_mm: 32.338
  rotation_range_deg: 6.533
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1370.0
    max_pulse_us: 1604.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.14244444330401737
    - 0.035058355178087475
    - -0.050269244223961285
    translation_m:
    - -0.014070174158167215
    - -0.0033383255232858292
    - 0.009905160524576899
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.006264708523729286
      - 0.0024028703850184053
      - 0.003702671939882192
      translation_m:
      - 0.0002728374618256384
      - 0.0001823304446819108
      - -0.00018934414703790332
    lever_mm: 2.1611075019220816
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.020410710411672094
      - 0.1175589587910815
      - -0.05225810936076039
      translation_m:
      - -0.0013029920273916107
      - 0.0005516897319913205
      - 0.00019440202970451092
    lever_mm: 8.14713736959699
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0027579319135852933
      - 0.06430822976778422
      - 0.04846895530857912
      translation_m:
      - -0.004805301824555717
      - -0.00013776389832360425
      - -0.0010770666563572784
    lever_mm: 28.101585240946484
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.019287722960538864
      - -0.02462989341001921
      - -0.023110620729338945
      translation_m:
      - -0.004360829584605801
      - -0.0021812970332851602
      - -0.0004557416469579158
    lever_mm: 27.93471177028856
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.005858838139912992
      - -0.01551532159392716
      - -0.03226437928960764
      translation_m:
      - 0.0038371684014672377
      - 0.00028092313822577976
      - 0.0004627837635384149
    lever_mm: 22.104819566378517
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.010471388049129103
      - -0.048670570115491446
      - 0.052272647199797115
      translation_m:
      - 0.003438024066994649
      - 0.0026570020064244654
      - 0.0002761944559869982
    lever_mm: 24.835273240930075
  command_limits:
  - -1.0
  - 0.9808585085819899
  transmission: rocker
  lever_mm: 99.98282849308764
  half_range_deg: 10.096632300263146
  stroke_mm: 34.72
  rotation_range_deg: 17.6
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1382.0
    max_pulse_us: 1616.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_2.a1
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.06784126739351028
    - -0.008046737651300609
    - -0.027286483305325095
    translation_m:
    - -0.007863851908575846
    - 0.018623519514005805
    - -0.004121890982219965
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0030695115418624135
      - -0.0003368106191401713
      - -0.0013071628006528725
      translation_m:
      - 4.0375351647943605e-05
      - 4.46193633501744e-05
      - -0.00034655187567463817
    lever_mm: 1.5301174375141828
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.11528989264187
      - 0.0300539836706326
      - 0.1344770248440363
      translation_m:
      - 0.0014783637437814935
      - -0.0019257595544492612
      - -0.002343625070385535
    lever_mm: 14.679282001645456
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.009282633552287542
      - 0.015289549355539339
      - -0.1002789982373986
      translation_m:
      - -0.002011188988120217
      - 0.003829055142650231
      - -0.00412154391011504
    lever_mm: 25.989726118350447
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.044233727930164314
      - 0.003224783083236927
      - -0.04273590260747556
      translation_m:
      - -0.0016822271983275591
      - 0.0036617125692097034
      - 0.00020516170660484826
    lever_mm: 17.552334690262743
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.03949522785715375
      - -0.0237719807880114
      - 0.11510965743794876
      translation_m:
      - 0.002967830902836005
      - -0.0017822950600581316
      - 0.00045162058951599474
    lever_mm: 15.187358943996902
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.006212856408739814
      - -0.008355297997381992
      - -0.018103294078579826
      translation_m:
      - 0.0035691452543132993
      - -0.0023669885791835128
      - -6.081512706203351e-05
    lever_mm: 18.632302260938985
  command_limits:
  - -0.5049158592009803
  - 1.0
  transmission: rocker
  lever_mm: 89.75122857071086
  half_range_deg: 13.289779543302041
  stroke_mm: 31.049
  rotation_range_deg: 6.343
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1347.0
    max_pulse_us: 1580.0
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
