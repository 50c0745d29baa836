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
    - 0.16
    y:
    - -2.96
    - 1.76
    z:
    - -14.07
    - 16.72
  rotation_bounds_deg:
    x:
    - -2.42
    - 19.71
    y:
    - -5.19
    - 5.11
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
    - -32.49
    - 32.48
    y:
    - -32.44
    - 32.45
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
    - -32.51
    - 32.5
    y:
    - -32.45
    - 32.44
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
    - -1.28
    - 3.71
    y:
    - -8.96
    - 11.96
    z:
    - -1.78
    - 0.93
  rotation_bounds_deg:
    x:
    - -2.66
    - 1.92
    y:
    - -1.49
    - 2.22
    z:
    - -4.48
    - 3.78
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
    - -3.71
    - 1.31
    y:
    - -8.86
    - 12.11
    z:
    - -1.75
    - 0.87
  rotation_bounds_deg:
    x:
    - -2.63
    - 1.93
    y:
    - -2.13
    - 1.45
    z:
    - -3.86
    - 4.73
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
    - -3.41
    - 3.53
    y:
    - -2.96
    - 3.62
    z:
    - -4.5
    - 5.51
  rotation_bounds_deg:
    x:
    - -13.54
    - 11.06
    y:
    - -14.16
    - 11.57
    z:
    - -6.55
    - 8.02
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
    - -3.55
    - 3.44
    y:
    - -2.96
    - 3.63
    z:
    - -4.5
    - 5.52
  rotation_bounds_deg:
    x:
    - -13.49
    - 11.01
    y:
    - -11.56
    - 14.17
    z:
    - -8.09
    - 6.6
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
    - -2.59
    - 0.97
    y:
    - -15.57
    - 4.86
    z:
    - -3.41
    - 11.8
  rotation_bounds_deg:
    x:
    - -8.99
    - 32.17
    y:
    - -5.39
    - 18.49
    z:
    - -12.14
    - 30.89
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
    - -0.99
    - 2.59
    y:
    - -15.71
    - 4.84
    z:
    - -3.41
    - 11.89
  rotation_bounds_deg:
    x:
    - -8.77
    - 32.04
    y:
    - -18.42
    - 5.38
    z:
    - -30.8
    - 12.31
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
    - -1.92
    - 1.52
    y:
    - -9.9
    - 12.36
    z:
    - -8.21
    - 10.18
  rotation_bounds_deg:
    x:
    - -10.87
    - 11.06
    y:
    - -5.55
    - 3.29
    z:
    - -5.57
    - 4.32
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
    - -1.66
    - 2.12
    y:
    - -10.29
    - 13.02
    z:
    - -8.66
    - 10.89
  rotation_bounds_deg:
    x:
    - -10.78
    - 11.21
    y:
    - -3.37
    - 5.82
    z:
    - -4.33
    - 5.74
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
    - -0.42
    - 0.87
    y:
    - -2.51
    - 5.31
    z:
    - -2.17
    - 1.03
  rotation_bounds_deg:
    x:
    - -0.68
    - 0.31
    y:
    - -0.33
    - 0.13
    z:
    - -0.48
    - 0.22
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
    - -0.77
    - 0.3
    y:
    - -1.84
    - 4.75
    z:
    - -1.9
    - 0.74
  rotation_bounds_deg:
    x:
    - -0.78
    - 0.51
    y:
    - -0.14
    - 0.24
    z:
    - -0.5
    - 0.72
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
    - -5.38
    - 2.36
    y:
    - -9.38
    - 12.23
    z:
    - -3.2
    - 10.8
  rotation_bounds_deg:
    x:
    - -2.46
    - 2.06
    y:
    - -1.8
    - 6.43
    z:
    - -3.71
    - 2.95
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
    - -2.19
    - 5.2
    y:
    - -9.41
    - 12.44
    z:
    - -3.34
    - 11.12
  rotation_bounds_deg:
    x:
    - -2.79
    - 2.21
    y:
    - -6.93
    - 2.2
    z:
    - -2.55
    - 3.75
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
    - -59.34
    - 58.78
    y:
    - -49.25
    - 32.69
    z:
    - -100.0
    - 93.77
  rotation_bounds_deg:
    x:
    - -22.53
    - 24.27
    y:
    - -75.92
    - 75.83
    z:
    - -63.75
    - 58.85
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
    - -50.2
    - 51.69
    y:
    - -49.99
    - 29.47
    z:
    - -32.35
    - 32.9
  rotation_bounds_deg:
    x:
    - -25.29
    - 27.25
    y:
    - -69.2
    - 69.99
    z:
    - -51.22
    - 59.38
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
    - -35.69
    - 36.96
    y:
    - -84.83
    - 87.16
    z:
    - -41.85
    - 38.17
  rotation_bounds_deg:
    x:
    - -16.24
    - 19.2
    y:
    - -5.24
    - 6.44
    z:
    - -17.36
    - 16.12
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
    - -40.09
    - 39.61
    y:
    - -86.89
    - 87.51
    z:
    - -44.21
    - 37.97
  rotation_bounds_deg:
    x:
    - -17.84
    - 18.88
    y:
    - -8.8
    - 7.25
    z:
    - -12.19
    - 11.95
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
    - -38.54
    - 36.69
    y:
    - -43.64
    - 47.82
    z:
    - -37.16
    - 34.32
  rotation_bounds_deg:
    x:
    - -22.03
    - 21.35
    y:
    - -15.71
    - 21.29
    z:
    - -21.99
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
    - -27.29
    - 27.53
    y:
    - -32.65
    - 35.07
    z:
    - -20.05
    - 23.92
  rotation_bounds_deg:
    x:
    - -20.34
    - 18.68
    y:
    - -20.16
    - 16.49
    z:
    - -20.54
    - 21.45
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - -0.00010992143737357308
    - 0.08636897170701928
    - -0.00019405546499533122
    translation_m:
    - -0.00013886676743451106
    - 6.567763073521091e-06
    - -3.274275652548299e-05
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01927330217344435
      - 0.0021282510109635515
      - -0.017000012665293825
      translation_m:
      - -0.0006407104087429115
      - 0.0003029963354530319
      - 3.676239793180759e-05
    lever_mm: 4.0865874569309435
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.016241482114118133
      - -0.0030963026552466443
      - -0.012459105538749262
      translation_m:
      - -0.0004546044601292486
      - 0.00023782723728302054
      - 0.0002226970560198385
    lever_mm: 3.2205980470968965
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.017836973955104234
      - 0.08148104966850815
      - -0.05823105624729414
      translation_m:
      - 0.008399333258552442
      - 0.0024253159395368875
      - 0.017172057520617193
    lever_mm: 110.95763916371966
  command_limits:
  - -1.0
  - 0.9998083865498865
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000958159048647
  stroke_mm: 0.286
  rotation_range_deg: 9.896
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
    - -0.21981925231362523
    - -0.002765131669498516
    - -1.712651465814359e-05
    translation_m:
    - 9.805768931299941e-06
    - -0.001744754098256775
    - 0.014006298028527778
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.016276320110307566
      - -0.13041450859020903
      - 0.05774902915447788
      translation_m:
      - -0.005075444979620796
      - -0.0013645612097245758
      - 0.0062817153987653395
    lever_mm: 28.331350914103293
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.041318750950243
      - 0.18512305813152807
      - -0.0067802088930628245
      translation_m:
      - 0.00838816344343322
      - 0.01629628797672696
      - 0.006077467698651093
    lever_mm: 66.79442824270893
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.004429814006111546
      - -0.02324478798335938
      - -0.024603732436541518
      translation_m:
      - 0.0028820938413966018
      - -0.01447856684004776
      - 0.007314450857689737
    lever_mm: 56.989922811775685
  command_limits:
  - -1.0
  - 0.19022084831007188
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.80360416169561
  stroke_mm: 16.799
  rotation_range_deg: 14.992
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
    - 0.12395222115027882
    - -0.0036607676247867147
    - -2.0502493585090637e-05
    translation_m:
    - 1.2478412285460884e-05
    - -0.0026136135951094707
    - 0.014013842654671609
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.04363010281067464
      - -0.1990642391917309
      - -0.065289448721685
      translation_m:
      - -0.0049318866731740815
      - -0.007898886492558538
      - -0.001544072855656475
    lever_mm: 27.655938763423194
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.04770450146858122
      - 0.19115303461580008
      - 0.08463123769111565
      translation_m:
      - 0.0073596310349722015
      - -0.008316077139634117
      - 0.004467305561466984
    lever_mm: 35.07028683225399
  command_limits:
  - -0.0021654833127111245
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.956783917451375
  stroke_mm: 14.286
  rotation_range_deg: 7.12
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
    - -0.4483136980042553
    - 0.11982151843459214
    - 0.00018258323431047136
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9996161165036126
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.001919785969012
  stroke_mm: 0.0
  rotation_range_deg: 53.166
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
    - 0.11871713241517726
    - 0.44642588701456537
    - 0.0004155534999649795
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999458893809899
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000270560415146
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
    - -0.44812847469546263
    - -0.11999272483480956
    - -0.00018054217508646232
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9996212920679329
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.001893898277485
  stroke_mm: 0.0
  rotation_range_deg: 53.151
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
    - 0.11916939591159288
    - -0.44623864011960496
    - -0.0004186613619560495
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.999947774506219
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.00026113428784
  stroke_mm: 0.0
  rotation_range_deg: 52.926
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
    - 0.04036199468374378
    - 0.016703195903545975
    - -0.04859162575567908
    translation_m:
    - -0.0009036459926062069
    - -0.009404354781195248
    - -0.0004890759000473929
  couplings:
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0431502568502905
      - -0.029314461667705936
      - 0.047563977561290854
      translation_m:
      - 0.001038767989313919
      - 0.00463770940293205
      - -0.001999214530123184
    lever_mm: 21.280717385336676
  command_limits:
  - -1.0
  - 0.42638885717963737
  transmission: rocker
  lever_mm: 39.04630387351121
  half_range_deg: 14.021421928060695
  stroke_mm: 13.494
  rotation_range_deg: 5.34
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1428.0
    max_pulse_us: 1661.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.04007314232537921
    - -0.016837873034644568
    - 0.049757562561094225
    translation_m:
    - 0.0009096568469083899
    - -0.009397522866207694
    - -0.0004558418810807298
  couplings:
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04417344502809886
      - 0.02878860984328677
      - -0.04716682933799368
      translation_m:
      - -0.0010478868185404072
      - 0.0048225405975426605
      - -0.002165416761959732
    lever_mm: 22.121447344444583
  command_limits:
  - -1.0
  - 0.4184044228612369
  transmission: rocker
  lever_mm: 38.799800605936014
  half_range_deg: 14.100350843277516
  stroke_mm: 13.407
  rotation_range_deg: 5.369
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1338.0
    max_pulse_us: 1571.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - 0.20987788027348883
    - 0.21869995552806307
    - -0.07974532880088488
    translation_m:
    - -0.0022257767792483152
    - -0.002729382158765296
    - -0.005056622017585443
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.02903288112719983
      - -0.026229865637108555
      - 0.058464156738198526
      translation_m:
      - -0.0016034837073479493
      - -0.0009098646499912096
      - -0.0004957104233229934
    lever_mm: 9.998000032163684
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - 0.10508905557662095
      - 0.047398663019204326
      - 0.052001643017080254
      translation_m:
      - 0.0007471368960683547
      - -0.005075534808261476
      - -0.001886957999378276
    lever_mm: 28.626556866348388
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - 0.06419385537150955
      - 0.0017468584308163724
      - -0.037183892831141936
      translation_m:
      - 0.0007557379281272891
      - 0.004688678975940806
      - 0.00553936842588759
    lever_mm: 38.21171237255983
  command_limits:
  - -1.0
  - 0.816819790460033
  transmission: rocker
  lever_mm: 32.271367238305295
  half_range_deg: 11.008246445254674
  stroke_mm: 11.196
  rotation_range_deg: 32.627
  servo:
    board: 0
    channel: 9
    min_pulse_us: 1395.0
    max_pulse_us: 1628.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_1.a0
  module: face
  control_point: brow_right_1
  pose_per_unit:
    rotation_rad:
    - -0.2063234221217811
    - 0.22096315433584285
    - -0.0826604206085852
    translation_m:
    - -0.002239023103398002
    - 0.002714102917256106
    - 0.005018156569370872
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - -0.026370276869085666
      - -0.02834698007333675
      - 0.0601453355138212
      translation_m:
      - -0.0015909024580211767
      - 0.0008866764657877751
      - 0.0004529551886837862
    lever_mm: 9.823390918444687
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.06398307324204779
      - -0.00041705236076107705
      - -0.03613897758995278
      translation_m:
      - 0.0006675201955845496
      - -0.00435047211079003
      - -0.005122838656551343
    lever_mm: 35.351118657722886
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.10552491741766423
      - 0.05006213474836011
      - 0.05042639211810681
      translation_m:
      - 0.0008443953437654669
      - 0.005353325031414764
      - 0.0021560365195576027
    lever_mm: 30.528865047490207
  command_limits:
  - -0.8158307788782074
  - 1.0
  transmission: rocker
  lever_mm: 32.07875198767886
  half_range_deg: 11.014242203976572
  stroke_mm: 11.129
  rotation_range_deg: 32.607
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1395.0
    max_pulse_us: 1628.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.4493895747378961
    - -0.29008481243177997
    - -0.5045879356540005
    translation_m:
    - 0.0014897895193237813
    - 0.009792309229080472
    - -0.008981161023704552
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.00017913405611077278
      - -0.020418896327003937
      - 0.03424514956072786
      translation_m:
      - -0.0027199575906741848
      - 0.004404585157023132
      - 0.001247125752893289
    lever_mm: 19.32605868741581
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.005559133757000867
      - -0.005453281996119704
      - -0.018880462594797365
      translation_m:
      - -0.0008385065009659079
      - 0.005359502470724852
      - -0.0013560518342617676
    lever_mm: 20.294342465554653
  command_limits:
  - -1.0
  - 0.2505180627856634
  transmission: rocker
  lever_mm: 48.52712440883942
  half_range_deg: 15.993371543508816
  stroke_mm: 16.72
  rotation_range_deg: 52.686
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
    - 0.4478902432795732
    - -0.28982481327764253
    - -0.5047489606971446
    translation_m:
    - 0.0014805365020728696
    - -0.009766006126469098
    - 0.008931637300718198
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00024481608347615147
      - -0.01888293019739362
      - 0.03369669444316366
      translation_m:
      - -0.0027161134588251654
      - -0.004405852791658463
      - -0.0012465814502888029
    lever_mm: 19.344721559247876
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.005983423480306478
      - -0.00388142523029303
      - -0.015786346631405563
      translation_m:
      - -0.0007934194127685061
      - -0.005641181607994676
      - 0.0014988124236138033
    lever_mm: 21.404201680859526
  command_limits:
  - -0.2520093534053096
  - 1.0
  transmission: rocker
  lever_mm: 48.388913935434964
  half_range_deg: 15.974321554070254
  stroke_mm: 16.673
  rotation_range_deg: 52.684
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
    - -0.05498461516247442
    - 0.048932173256777636
    - 0.009027906491703519
    translation_m:
    - 0.0006259475360828439
    - -0.003731409999990805
    - -0.004104693384602414
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.015988392752870402
      - -0.011130663084567359
      - 0.023223168338460918
      translation_m:
      - 0.00021012978333519896
      - -0.0014426265008350568
      - 0.00031879414088338104
    lever_mm: 5.940028491327563
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - -0.06878278753383621
      - 0.008824662879668254
      - 0.037877555675991104
      translation_m:
      - -0.00015218497291926534
      - 0.0011306083465765207
      - -0.0008165986187411486
    lever_mm: 5.58438006341074
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.008196862856985263
      - 0.004670825924831311
      - 0.019189323543568587
      translation_m:
      - 0.0008797907119431805
      - -0.004948289205765237
      - 0.001286732782272512
    lever_mm: 20.650577747014484
  command_limits:
  - -1.0
  - 0.37455502437724675
  transmission: rocker
  lever_mm: 22.22068999349158
  half_range_deg: 14.550163249420415
  stroke_mm: 7.673
  rotation_range_deg: 5.84
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1434.0
    max_pulse_us: 1667.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.05710369821331012
    - 0.049985041782530534
    - 0.012529803557801788
    translation_m:
    - 0.0006531962876205683
    - 0.003832914039810003
    - 0.004208113886739478
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - 0.016856014337580636
      - -0.011227573041813967
      - 0.027953677111508382
      translation_m:
      - 0.00023959044118880346
      - 0.0015965535372971715
      - -0.0003033699299107016
    lever_mm: 6.293339568550728
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.06712522985853885
      - 0.00864131122841512
      - 0.040466409745952635
      translation_m:
      - -0.00017285002410482483
      - -0.0011209932905586147
      - 0.0007855970152629623
    lever_mm: 5.285933970173591
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.009575218413938952
      - 0.004479691392513944
      - 0.018506564913421213
      translation_m:
      - 0.0009001419417690202
      - 0.0053529817274965445
      - -0.0014407181982981718
    lever_mm: 21.51590187274577
  command_limits:
  - -0.32182570616028766
  - 1.0
  transmission: rocker
  lever_mm: 21.95008201070854
  half_range_deg: 15.130587873114607
  stroke_mm: 7.573
  rotation_range_deg: 5.825
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1440.0
    max_pulse_us: 1674.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.00989604483920512
    - 0.005410738938418212
    - 0.007239075630447468
    translation_m:
    - -0.0007461249353609118
    - -0.004627466692819018
    - 0.0018839477595012464
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00021811216103628382
      - -0.011348634798924026
      - 0.00040956698556690856
      translation_m:
      - 0.00012647310541911394
      - -0.002585096078162978
      - 0.0006464173885632984
    lever_mm: 10.607619059306876
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.04318862362379905
      - -0.008884740226062816
      - 0.058554403060016115
      translation_m:
      - -0.0012342109256679745
      - 0.002667622679758013
      - 0.001507846247952846
    lever_mm: 13.135792953504614
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.021789945220843394
      - -0.012101315478033513
      - 0.005207288848869911
      translation_m:
      - 0.0008047227050960759
      - -0.0008825170492218459
      - 0.004182843615083338
    lever_mm: 17.29708132104595
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.010353113816441438
      - -0.018300727741643815
      - -0.00016285240849726445
      translation_m:
      - -0.0002541934863675273
      - -0.0010931623821288559
      - 0.001623082919674328
    lever_mm: 7.846597312915083
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.002383999020227538
      - 0.024397755284529903
      - 0.008657851236301244
      translation_m:
      - -0.0005702333890613513
      - -0.0010208432551155756
      - -0.002345810071274453
    lever_mm: 10.422319430573944
  command_limits:
  - -1.0
  - 0.373099128632844
  transmission: rocker
  lever_mm: 20.08712505519805
  half_range_deg: 14.565590774144205
  stroke_mm: 6.936
  rotation_range_deg: 1.054
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1434.0
    max_pulse_us: 1667.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.006317878674952023
    - -0.0028988684770148206
    - -0.007131232427327176
    translation_m:
    - 0.0007505314740823334
    - -0.00463881583647229
    - 0.0018611413643207168
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00952418453231292
      - 0.006660001215044905
      - -0.013635096907728784
      translation_m:
      - -0.00028512906983039246
      - -0.002158418114424815
      - 1.8458503429920423e-05
    lever_mm: 8.666662958731573
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.03552425581976766
      - -0.016143972570023316
      - 0.011468515889103926
      translation_m:
      - -0.00182311628594764
      - 0.0004693125294895719
      - 0.0037052315494178517
    lever_mm: 16.543399709437548
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02053129389067939
      - 0.05509730008561337
      - 0.004641885356218265
      translation_m:
      - 0.000534431662291724
      - 0.0004223985758655818
      - 0.005002012501508817
    lever_mm: 20.09459526240039
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.006241643774260712
      - -0.003228080393226404
      - 0.017810585519034302
      translation_m:
      - 0.0008657740867523554
      - -0.00033582736033320877
      - -0.0015923283636300903
    lever_mm: 7.337471481609731
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0038300226793476387
      - -0.0177457544413454
      - -0.011739212941197293
      translation_m:
      - -0.00028765386411029506
      - -0.0009410377393669417
      - -0.003768394933909627
    lever_mm: 15.50329139311042
  command_limits:
  - -1.0
  - 0.3745915145063759
  transmission: rocker
  lever_mm: 20.118862948399478
  half_range_deg: 14.5497769984286
  stroke_mm: 6.948
  rotation_range_deg: 0.784
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1333.0
    max_pulse_us: 1566.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.010317396604499967
    - 0.07593197682665608
    - -0.01853641947559185
    translation_m:
    - -0.003387182032816797
    - 0.0021159672096005212
    - 0.008653608755892743
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.008776144341518237
      - 0.009279286922501104
      - 0.06778407705416467
      translation_m:
      - 0.00457406458615229
      - 0.0029655309650379064
      - 0.0008140904866290045
    lever_mm: 17.620403085602714
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.014337424199358033
      - 0.007355459401712706
      - -0.004088328665861171
      translation_m:
      - -0.006219743851699476
      - 0.010864435894822212
      - 0.021141243230167445
    lever_mm: 78.54685253599413
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.03416926929305153
      - -0.0034392152087581937
      - 0.008273089272660088
      translation_m:
      - 0.011750354702581118
      - 0.01134529983788568
      - 0.01805971957983376
    lever_mm: 77.8454458972201
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.021400682647211386
      - 0.03128555273847863
      - -0.011291923313256739
      translation_m:
      - -0.0028054234754779635
      - -0.004938771346959064
      - 0.00022427038594966073
    lever_mm: 18.172337132134533
  command_limits:
  - -0.0971955991031214
  - 1.0
  transmission: rocker
  lever_mm: 30.468777373703197
  half_range_deg: 18.228290394482592
  stroke_mm: 10.457
  rotation_range_deg: 4.956
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1292.0
    max_pulse_us: 1525.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - 0.009687088062417195
    - 0.07957466182204531
    - -0.01473825523591457
    translation_m:
    - -0.0032810130953314733
    - -0.002142612899474603
    - -0.008717257787726663
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.010923312292317537
      - 0.02293139078487723
      - 0.01714742351820267
      translation_m:
      - 0.004246762541209369
      - 0.0037689017254530967
      - 0.0019984900332453487
    lever_mm: 19.825456814686312
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.010391716981384375
      - -0.009647367019964716
      - -0.04375190380509678
      translation_m:
      - -0.006627013066534791
      - 0.007762138090853269
      - 0.02033674717065912
    lever_mm: 74.9425113598822
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.008474349100990765
      - 0.0027461255336264315
      - 0.02125443567144663
      translation_m:
      - 0.01369672163018726
      - 0.011657423104444242
      - 0.016752622424353797
    lever_mm: 80.9540505688155
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.018242737842851898
      - 0.03276082758593739
      - -0.019709940220147684
      translation_m:
      - -0.003339721400330028
      - -0.0014046265483319176
      - 0.0016503751131049973
    lever_mm: 13.112588978147228
  command_limits:
  - -1.0
  - 0.13152612729187751
  transmission: rocker
  lever_mm: 31.478452802682227
  half_range_deg: 17.675243653336334
  stroke_mm: 10.815
  rotation_range_deg: 5.284
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1298.0
    max_pulse_us: 1531.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.021778811424872827
    - -0.06216739004694993
    - 0.0787557203684707
    translation_m:
    - 0.01102704814752352
    - -6.334636232246682e-05
    - -0.008908697600089392
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.02844306198608273
      - 0.018653372874758947
      - -0.0648039605604878
      translation_m:
      - -0.002825992018984458
      - -0.0002606132669336631
      - -0.0015266036706902558
    lever_mm: 17.367803506555134
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.049655134795036575
      - -0.00796017641160229
      - 0.008811110028095223
      translation_m:
      - -0.005849775030015192
      - -0.013542947443089183
      - 0.0006631394241034951
    lever_mm: 79.5879967953951
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.053596143149593316
      - -0.01245372411354621
      - 0.04544599395352033
      translation_m:
      - 0.0055843935957309064
      - -0.011693915771486858
      - 0.0010132669225179876
    lever_mm: 70.05518725284983
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.04308145607042324
      - -0.03608179970990612
      - -0.06831823497408351
      translation_m:
      - 0.00880031728887217
      - 0.005196604967872947
      - 0.004256577502409269
    lever_mm: 59.667580718161794
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.02191136548240853
      - 0.017355006827960085
      - 0.0439883878742662
      translation_m:
      - -0.00422314744453215
      - 0.004661809257215991
      - 0.0003949026529164141
    lever_mm: 33.96813558308973
  command_limits:
  - -0.8703889787148282
  - 1.0
  transmission: rocker
  lever_mm: 76.40265577134416
  half_range_deg: 10.692962922473107
  stroke_mm: 26.515
  rotation_range_deg: 11.003
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1376.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.03582643277181227
    - 0.3203462762443516
    - 0.2373475295607744
    translation_m:
    - 0.005130778923228103
    - -0.01669618345674304
    - 0.012867039179078386
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.006357019008464495
      - -0.026291580725413412
      - -0.003194298969369728
      translation_m:
      - -0.00011276834803703241
      - 0.0011255256544309802
      - 0.00020337396859766048
    lever_mm: 5.428685331699635
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.03235935051607441
      - -0.03811974554983332
      - -0.0247267512748055
      translation_m:
      - -0.004727123892067655
      - 0.003814761433845711
      - -0.0020096487696707956
    lever_mm: 30.22170516850423
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.002997285306164885
      - 0.0046718041180392736
      - 0.021170941097320487
      translation_m:
      - 0.004333604154674991
      - -0.00675680260021221
      - -0.0011081347452491803
    lever_mm: 38.275481154682446
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0066929349809581856
      - 0.023225502925620322
      - 0.007518986651440454
      translation_m:
      - 0.002263308539211591
      - -0.0099150665527167
      - 0.0071720118688010604
    lever_mm: 58.78196660362544
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.014606326766089693
      - -0.015777949367300415
      - 0.012388059566940453
      translation_m:
      - -0.0027717488120181655
      - 0.007007491533220156
      - -0.0025286472365551233
    lever_mm: 37.545450181810935
  command_limits:
  - -0.63632865208622
  - 1.0
  transmission: rocker
  lever_mm: 102.47318245508606
  half_range_deg: 12.222483530127771
  stroke_mm: 35.499
  rotation_range_deg: 37.53
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1408.0
    max_pulse_us: 1641.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - 0.035755156867195985
    - 0.0415439911684428
    - 0.06434442747870191
    translation_m:
    - 0.016048178062172843
    - -0.0016746187641123163
    - -0.0023058635887467094
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004758789729042252
      - 0.049054145584096896
      - -0.04663008243991982
      translation_m:
      - -0.00979424378339158
      - -0.002160132282286397
      - -0.016494530890645866
    lever_mm: 110.3472090003831
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.03573825985047424
      - -0.014677717617893986
      - 0.033623534315311274
      translation_m:
      - 0.00513216908430213
      - 0.009052950455477103
      - 0.0002587440617540952
    lever_mm: 59.503402592538535
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05225479087100989
      - -0.04724039700612986
      - 0.01408072134133039
      translation_m:
      - -0.0037510916438755213
      - 0.011553387986362115
      - -0.0002157258262564048
    lever_mm: 69.44540120392617
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.01752965729886148
      - 0.000436968934635927
      - 0.026450789579833347
      translation_m:
      - -0.006982630653198834
      - -0.003994957520608444
      - -0.004752316669258557
    lever_mm: 53.408906366273044
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.050284947540586905
      - -0.030049927983632162
      - -0.060474089077987736
      translation_m:
      - 0.004455572493034967
      - -0.004842951648822724
      - 0.001265143713485069
    lever_mm: 38.30537965879757
  command_limits:
  - -1.0
  - 0.9850436504316125
  transmission: rocker
  lever_mm: 93.16884926603335
  half_range_deg: 10.075345192359551
  stroke_mm: 32.355
  rotation_range_deg: 9.613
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
    - 0.05695360856834434
    - 0.25313435701700476
    - 0.21079252340008325
    translation_m:
    - 0.003682206404994818
    - 0.00968222771419538
    - -0.008266620635338234
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005911214101055122
      - -0.015601443871299749
      - -0.006382429514972618
      translation_m:
      - -0.00017300559111415207
      - -0.0009313051700874748
      - 3.936193062055156e-05
    lever_mm: 4.760181429818123
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0060956459519982235
      - 0.0013050294778842036
      - -0.05386577265981907
      translation_m:
      - -0.004085353525600545
      - 0.0032425055738799233
      - 0.001301628921766178
    lever_mm: 26.991374401388402
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.022448595361539606
      - 0.013996200969018437
      - 0.06733125577499265
      translation_m:
      - 0.004891167747223749
      - 0.002642905965746441
      - 0.0007433358079356925
    lever_mm: 28.162815102673715
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.00877018116067768
      - -0.034584931037632105
      - -0.01881731120125975
      translation_m:
      - -0.004952324730966282
      - -0.00012701588706873746
      - -0.0015159804127789802
    lever_mm: 26.01235617623918
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0023195068346830864
      - -0.011457636436679663
      - -0.04037326944336289
      translation_m:
      - 0.0003344521238926177
      - 0.00416926964347702
      - -0.004756617772824459
    lever_mm: 31.80317998601242
  command_limits:
  - -1.0
  - 0.7409375073749705
  transmission: rocker
  lever_mm: 66.54307122437723
  half_range_deg: 11.488063135681706
  stroke_mm: 23.073
  rotation_range_deg: 33.346
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1367.0
    max_pulse_us: 1600.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a2
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.054601424465877055
    - -0.3487534437611706
    - 0.10580590527727389
    translation_m:
    - -0.0038502308307119255
    - 0.002582069532202767
    - 0.007766497959379889
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.029452613813120684
      - 0.20252021281765095
      - -0.1246610952846942
      translation_m:
      - 0.0031127332728047505
      - 0.003883449138440787
      - 0.009543011077801072
    lever_mm: 58.49093906354116
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.00671957540399874
      - 0.0006557475110571423
      - -0.02057101507630424
      translation_m:
      - -0.002778011127316049
      - -0.0028788005953038678
      - 0.0013653938775311722
    lever_mm: 22.9727168920467
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.009866484243362034
      - 0.001029441259390207
      - 0.024029439033100185
      translation_m:
      - 0.0011060397293915331
      - -0.003934033167054134
      - 0.001019574497665222
    lever_mm: 22.88921519476601
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.02162776586756712
      - -0.009175861824281747
      - -0.012042128340719806
      translation_m:
      - 0.002500548193952621
      - 0.0019946080845002876
      - 0.00048648995744255357
    lever_mm: 17.582871923702168
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.014305888029961186
      - 0.056214399256669934
      - 0.01520585650078891
      translation_m:
      - 0.0009419945121654922
      - 0.0015289648394193282
      - -4.561923280958942e-06
    lever_mm: 9.759614720796144
  command_limits:
  - -1.0
  - 0.8861927771897579
  transmission: rocker
  lever_mm: 49.15450719524527
  half_range_deg: 10.603370048844127
  stroke_mm: 17.06
  rotation_range_deg: 39.826
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1390.0
    max_pulse_us: 1623.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - 0.06536226730654128
    - 0.008486986638422492
    - -0.016577774577699045
    translation_m:
    - -0.0016787269507939377
    - 0.0008285856583581992
    - -0.0017738358443536513
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.13784667495135228
      - -0.1957886655687221
      - -0.22264500323605294
      translation_m:
      - -0.0007219912497591143
      - -0.0038809885958945994
      - -0.007931279324209894
    lever_mm: 48.1322898341869
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0862825149342586
      - -0.019603970501215994
      - 0.24352275503645734
      translation_m:
      - 0.001731863674816794
      - 0.0020379567846322915
      - 0.002105679163160542
    lever_mm: 18.49309604694669
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.03203397307574737
      - -0.001124790968771387
      - -0.03639052649713805
      translation_m:
      - -0.0028635011799685445
      - -0.0019854926537001953
      - -0.001651402288347537
    lever_mm: 20.949494824773264
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.030480074337984334
      - 0.05551507907151001
      - 0.02320414918189146
      translation_m:
      - 0.0012703700891757309
      - -0.0052916930754775115
      - 0.001242548759915933
    lever_mm: 30.327081873532137
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.027188396729505605
      - -0.005325554352029001
      - 0.00998921894225178
      translation_m:
      - 0.0013749894787387737
      - 0.0003914061970606378
      - 0.0019305001279651412
    lever_mm: 13.051032164144235
  command_limits:
  - -0.8856343033619268
  - 1.0
  transmission: rocker
  lever_mm: 14.011431200074403
  half_range_deg: 10.60651047997042
  stroke_mm: 4.863
  rotation_range_deg: 7.343
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1390.0
    max_pulse_us: 1623.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - -0.08620132546727928
    - -0.013531956723801695
    - -0.027132173528731263
    translation_m:
    - -0.0023209699049067216
    - 0.0025754940376165355
    - 0.00316464780085134
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.07585402355827096
      - -0.04923161541030246
      - 0.260947724830048
      translation_m:
      - -0.004219945393854869
      - -0.004285909994689814
      - -0.010436761909641427
    lever_mm: 61.38416367568381
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.1027949033905565
      - -0.12908724331777394
      - -0.2210262940079986
      translation_m:
      - 0.0045962717782447576
      - 0.00367597739198108
      - 0.002465962289679075
    lever_mm: 32.517667782679084
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.017733868954140922
      - 0.014315556770690132
      - -0.02683939335089581
      translation_m:
      - -0.001896272180809127
      - 0.006781276368586362
      - 0.001998549074342058
    lever_mm: 37.29944384054022
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.029829328187374358
      - -0.009021746869730724
      - 0.02289351251490647
      translation_m:
      - -0.002266639805600579
      - -0.002431902327574479
      - -0.002198516605226029
    lever_mm: 20.31026748380216
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.012318479977266844
      - 0.04343474852957225
      - 0.011048784458814721
      translation_m:
      - 0.0015788543640382182
      - 0.004808415985750882
      - -0.0008515784896190169
    lever_mm: 26.152695280134424
  command_limits:
  - -1.0
  - 0.7672499106742581
  transmission: rocker
  lever_mm: 23.92078272308048
  half_range_deg: 11.317018537785303
  stroke_mm: 8.296
  rotation_range_deg: 9.253
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1398.0
    max_pulse_us: 1631.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.20237832575078643
    - 0.09734013327906425
    - 0.15682128532806425
    translation_m:
    - 0.002629707631880356
    - -0.005687815978651012
    - -0.0017679267939992307
  couplings:
  - control_point: nose_right_0
    pose_per_unit:
      rotation_rad:
      - -0.007178808673229422
      - -0.0013346820532141137
      - -0.005920794287547375
      translation_m:
      - -1.5339030349831897e-05
      - 0.00011049166743467344
      - -3.7387320094292394e-05
    lever_mm: 1.0
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.04568397259690406
      - -0.2444825264387748
      - -0.030120862692601086
      translation_m:
      - 0.005042145520020445
      - 0.0033429542270872045
      - 0.002399700076093359
    lever_mm: 35.564643342184205
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0171694753083977
      - -0.0009558979561217094
      - 0.026957202837678797
      translation_m:
      - 0.005103347177772054
      - 0.024407344327272245
      - -0.0032561495754472726
    lever_mm: 137.4165760785256
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.031152682404575544
      - 0.011308941795833178
      - 0.020271095612953264
      translation_m:
      - -0.004006098529364052
      - 0.021028261648161062
      - -0.0065882648996448195
    lever_mm: 122.39172317163568
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.012687857616801055
      - -0.034294490210152406
      - -0.054913226261795185
      translation_m:
      - 0.0013904306419920773
      - -0.0029898142525025444
      - -0.0009034735371311127
    lever_mm: 18.682522294727516
  command_limits:
  - -0.8967420093919952
  - 1.0
  transmission: rocker
  lever_mm: 35.579352061479156
  half_range_deg: 10.544396602683484
  stroke_mm: 12.35
  rotation_range_deg: 29.767
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1389.0
    max_pulse_us: 1623.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - -0.19242640548881745
    - -0.07974569284550106
    - -0.11705387720351673
    translation_m:
    - -0.009750802573342203
    - -0.004601317660200366
    - 0.005983219092827971
  couplings:
  - control_point: nose_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0018983116324192896
      - -0.0002542623282910362
      - 0.0011304827970514283
      translation_m:
      - -0.00013274773465965197
      - -0.0007828527239410886
      - 0.0003235421051647566
    lever_mm: 4.608372678317491
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.07319449751542673
      - 0.282207267575321
      - 0.016856540409219672
      translation_m:
      - -0.008178152799772053
      - 0.0019765763860140357
      - -0.0128759440071059
    lever_mm: 82.6693979645757
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.04289943530019347
      - -0.020196309905594016
      - -0.03477660183657164
      translation_m:
      - 0.001627228808503467
      - 0.018114955617976675
      - -0.004268455360348616
    lever_mm: 100.41101697456601
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.019379643610729545
      - 0.0034669856885218486
      - -0.014318450148935862
      translation_m:
      - -0.0028352140252610567
      - 0.019033166285012667
      - -0.001881914412374666
    lever_mm: 103.92031077505735
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.015486752298137797
      - 0.034821713165866276
      - 0.048146443527836535
      translation_m:
      - -0.004512390298833323
      - -0.0021005023257540255
      - -0.008487286094276039
    lever_mm: 52.88248852926738
  command_limits:
  - -0.8652025398847321
  - 1.0
  transmission: rocker
  lever_mm: 66.2748501703314
  half_range_deg: 10.722696099929172
  stroke_mm: 22.999
  rotation_range_deg: 25.534
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1375.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 21.060000000000002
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
