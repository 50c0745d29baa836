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
    - 0.15
    y:
    - -3.45
    - 2.08
    z:
    - -15.51
    - 18.98
  rotation_bounds_deg:
    x:
    - -2.39
    - 19.69
    y:
    - -4.96
    - 4.96
    z:
    - -0.01
    - 0.01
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
    - -27.69
    - 27.69
    y:
    - -27.47
    - 27.48
    z:
    - -0.06
    - 0.06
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
    - -27.69
    - 27.69
    y:
    - -27.48
    - 27.47
    z:
    - -0.06
    - 0.06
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
    - -1.14
    - 3.46
    y:
    - -5.72
    - 8.68
    z:
    - -1.42
    - 1.21
  rotation_bounds_deg:
    x:
    - -5.62
    - 2.86
    y:
    - -2.36
    - 1.3
    z:
    - -4.49
    - 8.89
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
    - -3.42
    - 1.12
    y:
    - -5.62
    - 8.64
    z:
    - -1.4
    - 1.19
  rotation_bounds_deg:
    x:
    - -5.58
    - 2.84
    y:
    - -1.29
    - 2.37
    z:
    - -8.85
    - 4.47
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
    - -2.01
    - 2.06
    y:
    - -3.1
    - 3.55
    z:
    - -4.46
    - 5.05
  rotation_bounds_deg:
    x:
    - -10.07
    - 8.84
    y:
    - -9.46
    - 8.28
    z:
    - -3.7
    - 4.23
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
    - -2.06
    - 2.01
    y:
    - -3.1
    - 3.54
    z:
    - -4.46
    - 5.05
  rotation_bounds_deg:
    x:
    - -10.12
    - 8.88
    y:
    - -8.33
    - 9.52
    z:
    - -4.24
    - 3.71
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
    - -4.13
    - 1.44
    y:
    - -14.02
    - 3.64
    z:
    - -3.91
    - 12.81
  rotation_bounds_deg:
    x:
    - -4.39
    - 17.64
    y:
    - -4.9
    - 19.86
    z:
    - -7.43
    - 27.46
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
    - -1.43
    - 4.09
    y:
    - -14.02
    - 3.64
    z:
    - -3.87
    - 12.76
  rotation_bounds_deg:
    x:
    - -4.37
    - 17.53
    y:
    - -19.75
    - 4.86
    z:
    - -27.19
    - 7.36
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
    - -0.69
    - 0.19
    y:
    - -1.83
    - 5.14
    z:
    - -1.51
    - 4.96
  rotation_bounds_deg:
    x:
    - -5.04
    - 8.01
    y:
    - -5.47
    - 2.25
    z:
    - -2.46
    - 3.99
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
    - -0.19
    - 0.69
    y:
    - -1.82
    - 5.15
    z:
    - -1.51
    - 5.0
  rotation_bounds_deg:
    x:
    - -5.04
    - 8.1
    y:
    - -2.24
    - 5.47
    z:
    - -3.98
    - 2.45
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
    - -0.09
    - 0.62
    y:
    - -0.52
    - 3.81
    z:
    - -1.52
    - 0.21
  rotation_bounds_deg:
    x:
    - -1.08
    - 0.15
    y:
    - -0.07
    - 0.47
    z:
    - -0.08
    - 0.59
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
    - -0.62
    - 0.09
    y:
    - -0.52
    - 3.81
    z:
    - -1.52
    - 0.21
  rotation_bounds_deg:
    x:
    - -1.1
    - 0.15
    y:
    - -0.46
    - 0.07
    z:
    - -0.56
    - 0.08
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
    - -3.01
    - 0.25
    y:
    - -3.24
    - 8.48
    z:
    - -3.29
    - 7.74
  rotation_bounds_deg:
    x:
    - -0.74
    - 0.96
    y:
    - -3.51
    - 6.31
    z:
    - -2.71
    - 1.22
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
    - -0.37
    - 3.08
    y:
    - -11.87
    - 16.92
    z:
    - -6.82
    - 11.31
  rotation_bounds_deg:
    x:
    - -0.61
    - 0.59
    y:
    - -3.38
    - 0.47
    z:
    - -2.51
    - 3.84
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
    - -28.2
    - 26.49
    y:
    - -37.71
    - 20.56
    z:
    - -40.02
    - 41.44
  rotation_bounds_deg:
    x:
    - -8.52
    - 6.0
    y:
    - -26.96
    - 37.5
    z:
    - -32.87
    - 52.03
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
    - -27.42
    - 29.36
    y:
    - -38.75
    - 20.77
    z:
    - -38.37
    - 41.04
  rotation_bounds_deg:
    x:
    - -8.4
    - 5.71
    y:
    - -37.12
    - 25.9
    z:
    - -53.4
    - 33.26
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
    - -4.44
    - 4.74
    y:
    - -9.05
    - 10.04
    z:
    - -17.41
    - 16.18
  rotation_bounds_deg:
    x:
    - -4.37
    - 4.14
    y:
    - -3.07
    - 3.17
    z:
    - -4.02
    - 3.52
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
    - -4.68
    - 4.41
    y:
    - -9.43
    - 10.23
    z:
    - -17.28
    - 16.06
  rotation_bounds_deg:
    x:
    - -4.2
    - 3.99
    y:
    - -2.9
    - 2.83
    z:
    - -3.5
    - 3.96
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
    - -18.27
    - 19.28
    y:
    - -11.21
    - 11.17
    z:
    - -13.56
    - 14.11
  rotation_bounds_deg:
    x:
    - -12.73
    - 11.8
    y:
    - -6.99
    - 6.02
    z:
    - -13.4
    - 14.08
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
    - -20.1
    - 17.92
    y:
    - -14.95
    - 17.73
    z:
    - -15.25
    - 14.82
  rotation_bounds_deg:
    x:
    - -12.64
    - 11.61
    y:
    - -6.12
    - 7.99
    z:
    - -14.23
    - 13.61
actuators:
- name: jaw.a0
  module: jaw
  control_point: jaw
  pose_per_unit:
    rotation_rad:
    - 1.6239506724371154e-05
    - -0.08643531011153263
    - 0.00012056379986708253
    translation_m:
    - 0.0001459291947294834
    - 3.242159168951522e-07
    - 7.683906198840404e-07
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00013335421699598132
      - -0.06153791759275484
      - 0.0067503270962846074
      translation_m:
      - 0.0004977186872433022
      - -0.00012786352859270835
      - -0.0016976563358827466
    lever_mm: 10.214311044342054
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0028892045343257775
      - -0.05907536303575281
      - 0.00959521437537913
      translation_m:
      - 0.0006511068371728942
      - 6.675320289913243e-05
      - 0.0015677255308407046
    lever_mm: 9.783230511856601
  command_limits:
  - -0.9999644395276823
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000177805523013
  stroke_mm: 0.292
  rotation_range_deg: 9.905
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
    - -0.17913017395581016
    - -5.9974481814982685e-05
    - -3.276778965363543e-05
    translation_m:
    - 5.456607561801556e-06
    - -0.0020656108349804757
    - 0.015459506234596883
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.004940549749547359
      - 0.01763358601473985
      - 0.0027833558530188838
      translation_m:
      - 0.004806989336057474
      - 0.004100151940162044
      - 0.012441953935363908
    lever_mm: 49.80614554177925
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0037709019210065073
      - -0.017284175822137062
      - -0.0018699560305391319
      translation_m:
      - -0.005215360652102097
      - 0.004170049719420645
      - 0.011505559514271478
    lever_mm: 47.481383365628616
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.00022892751744247212
      - -0.019439418417205315
      - 0.0022065636189768896
      translation_m:
      - 0.0016251703260069825
      - -0.005066531034996514
      - 0.002087733043016002
    lever_mm: 20.400861742515705
  command_limits:
  - -1.0
  - 0.22922570872455364
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 16.27040490452484
  stroke_mm: 19.172
  rotation_range_deg: 12.616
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
    - -0.1644496729704411
    - 2.4979073116026843e-05
    - 1.7985718549935787e-05
    translation_m:
    - -2.6724198678079134e-06
    - 0.002972043378614765
    - -0.015428114140304273
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0006249981721366068
      - 0.011048531731037365
      - 0.04394113447645474
      translation_m:
      - -0.003024696850497544
      - -0.0006570151367002165
      - -0.006586373729602826
    lever_mm: 21.339337020855975
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00046176553695934
      - -0.010186292145720477
      - -0.04336317192095644
      translation_m:
      - 0.0029436174401855897
      - -0.0007044712972781369
      - -0.0066187515937913945
    lever_mm: 21.341000495238656
  command_limits:
  - -1.0
  - 0.00301830773910084
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 19.93981550055842
  stroke_mm: 15.759
  rotation_range_deg: 9.451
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
    - -0.479245741545523
    - 0.0038654708214915226
    - 3.7640351280982695e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999348083415349
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000325968917553
  stroke_mm: 0.0
  rotation_range_deg: 54.918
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
    - 0.00393313265925105
    - 0.4755961698777637
    - 0.0009905744862731764
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.999819440304559
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000902879989074
  stroke_mm: 0.0
  rotation_range_deg: 54.496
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
    - -0.47924597504297645
    - -0.0038619511917470538
    - -3.809206026970915e-05
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.9999445462656863
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.000277276359574
  stroke_mm: 0.0
  rotation_range_deg: 54.918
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
    - 0.003929945537041875
    - -0.47561202542323666
    - -0.0010005077498995536
    translation_m:
    - 0.0
    - 0.0
    - 0.0
  couplings: []
  command_limits:
  - -0.999818360324344
  - 1.0
  transmission: linkage
  lever_mm: 20.0
  half_range_deg: 10.0009082808682
  stroke_mm: 0.0
  rotation_range_deg: 54.498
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
    - 0.09676944372190331
    - 0.04011675789758311
    - -0.15334520384899586
    translation_m:
    - -0.0013065485194627428
    - -0.0082015012486464
    - -0.0009651422875603411
  couplings:
  - control_point: eyelid_left_0
    pose_per_unit:
      rotation_rad:
      - 0.0010679003082360661
      - 0.0001887498459336037
      - 0.013301101780010153
      translation_m:
      - 0.001958270641971159
      - 0.0008671356067598168
      - 0.0008495327351338831
    lever_mm: 9.748595737194131
  command_limits:
  - -1.0
  - 0.46297471357417613
  transmission: rocker
  lever_mm: 35.375821705466954
  half_range_deg: 13.670776271408162
  stroke_mm: 12.232
  rotation_range_deg: 15.567
  servo:
    board: 0
    channel: 7
    min_pulse_us: 1424.0
    max_pulse_us: 1657.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: brow_right_0.a0
  module: face
  control_point: brow_right_0
  pose_per_unit:
    rotation_rad:
    - 0.09612775659472386
    - -0.040283398058108606
    - 0.1525157931813587
    translation_m:
    - 0.0013014329446787746
    - -0.00818736019399795
    - -0.0009513811974076708
  couplings:
  - control_point: eyelid_right_0
    pose_per_unit:
      rotation_rad:
      - 0.0010232827527649451
      - -1.0038590780010588e-05
      - -0.01321237664000417
      translation_m:
      - -0.0019423835261506677
      - 0.00086842182338342
      - 0.0008207815718956334
    lever_mm: 9.641132594813607
  command_limits:
  - -1.0
  - 0.46173700001660994
  transmission: rocker
  lever_mm: 35.27776208714019
  half_range_deg: 13.682351886675058
  stroke_mm: 12.198
  rotation_range_deg: 15.471
  servo:
    board: 0
    channel: 8
    min_pulse_us: 1342.0
    max_pulse_us: 1576.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: brow_left_1.a0
  module: face
  control_point: brow_left_1
  pose_per_unit:
    rotation_rad:
    - -0.1740788372838734
    - -0.1445083731539601
    - 0.048939028873681546
    translation_m:
    - 0.0013075581131550711
    - 0.0033537038543142513
    - 0.004892218898472885
  couplings:
  - control_point: brow_right_1
    pose_per_unit:
      rotation_rad:
      - 0.0018876161700720393
      - 0.020584790971711817
      - -0.024597404828269397
      translation_m:
      - 0.0008570077198778311
      - 0.00018972057782468924
      - -0.0001784691301026925
    lever_mm: 4.838249085657092
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.05053968875188011
      - -0.02171345849855098
      - -0.029005889067153602
      translation_m:
      - -4.2222367986235535e-05
      - 0.0010283370240898391
      - -0.0005162443871588019
    lever_mm: 6.219444637100434
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.02051461841892678
      - 0.006655516146865993
      - 0.005235569833071533
      translation_m:
      - 1.5450408466582585e-05
      - -5.186975716908479e-05
      - -2.9556464462190282e-05
    lever_mm: 1.0
  command_limits:
  - -0.8746171535419578
  - 1.0
  transmission: rocker
  lever_mm: 32.80780144120709
  half_range_deg: 10.66884508242731
  stroke_mm: 11.386
  rotation_range_deg: 24.862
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
    - -0.17492191629335832
    - 0.1454877947051014
    - -0.04924946770925033
    translation_m:
    - -0.0013095231053623937
    - 0.0033454937579213166
    - 0.004887147564443926
  couplings:
  - control_point: brow_left_1
    pose_per_unit:
      rotation_rad:
      - 0.0019121846580888405
      - -0.020561897867337933
      - 0.02483582368458863
      translation_m:
      - -0.0008580793766299424
      - 0.00018801800015184856
      - -0.00017948433838159352
    lever_mm: 4.844215421338502
  - control_point: eyelid_left_1
    pose_per_unit:
      rotation_rad:
      - -0.020547093219422958
      - -0.006569492423643032
      - -0.005207832095920737
      translation_m:
      - -1.6520685150019017e-05
      - -4.625953440876991e-05
      - -2.491593812534351e-05
    lever_mm: 1.0
  - control_point: eyelid_right_1
    pose_per_unit:
      rotation_rad:
      - -0.05067909683539752
      - 0.021772895265157306
      - 0.029126774448213714
      translation_m:
      - 4.023942718987109e-05
      - 0.0010301002521289843
      - -0.0005300539175061821
    lever_mm: 6.262966906803124
  command_limits:
  - -0.8751145699590246
  - 1.0
  transmission: rocker
  lever_mm: 32.772141678957645
  half_range_deg: 10.66601493072343
  stroke_mm: 11.374
  rotation_range_deg: 25.01
  servo:
    board: 0
    channel: 10
    min_pulse_us: 1391.0
    max_pulse_us: 1624.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_0.a0
  module: face
  control_point: eyelid_left_0
  pose_per_unit:
    rotation_rad:
    - -0.3072913371037253
    - -0.34651905821358125
    - -0.4729526310790688
    translation_m:
    - 0.002167160517679629
    - 0.013142965015576715
    - -0.012416294994251639
  couplings:
  - control_point: brow_left_0
    pose_per_unit:
      rotation_rad:
      - -0.0050064353314031446
      - -0.004105328333580332
      - 0.007326733670367186
      translation_m:
      - -0.002151704660811966
      - 0.0019167742556498758
      - 0.0009665681698778409
    lever_mm: 10.990485727612787
  command_limits:
  - -0.9999999999999999
  - 0.24576095843399112
  transmission: rocker
  lever_mm: 65.84633171003114
  half_range_deg: 16.054444365587923
  stroke_mm: 22.685
  rotation_range_deg: 47.248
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
    - -0.30536774655603655
    - 0.34461929209842446
    - 0.46837014210507094
    translation_m:
    - -0.0021437297190486757
    - 0.013149972119312897
    - -0.012371383229437382
  couplings:
  - control_point: brow_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00505295974343675
      - 0.003909663327107542
      - -0.007442220524300909
      translation_m:
      - 0.0021092721886059296
      - 0.001832496243177511
      - 0.0009592811978120861
    lever_mm: 10.684383436122166
  command_limits:
  - -0.9999999999999999
  - 0.24600962402476917
  transmission: rocker
  lever_mm: 65.75676239807856
  half_range_deg: 16.051240387211028
  stroke_mm: 22.654
  rotation_range_deg: 46.889
  servo:
    board: 0
    channel: 12
    min_pulse_us: 1316.0
    max_pulse_us: 1549.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: eyelid_left_1.a0
  module: face
  control_point: eyelid_left_1
  pose_per_unit:
    rotation_rad:
    - -0.07756321386910278
    - 0.06708759416254573
    - -0.03969673717005787
    translation_m:
    - 0.0006301964274384555
    - -0.004064170781627741
    - -0.004478900959644068
  couplings: []
  command_limits:
  - -0.9999999999999999
  - 0.2157571354148875
  transmission: rocker
  lever_mm: 21.472277013978122
  half_range_deg: 16.450654014195717
  stroke_mm: 7.393
  rotation_range_deg: 7.66
  servo:
    board: 0
    channel: 13
    min_pulse_us: 1455.0
    max_pulse_us: 1688.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: eyelid_right_1.a0
  module: face
  control_point: eyelid_right_1
  pose_per_unit:
    rotation_rad:
    - 0.0789165906926565
    - 0.06699597894946208
    - -0.03934285840404645
    translation_m:
    - 0.0006309788844364384
    - 0.00407429972534656
    - 0.004502544201065037
  couplings: []
  command_limits:
  - -0.2109024292392218
  - 0.9999999999999999
  transmission: rocker
  lever_mm: 21.47428551882914
  half_range_deg: 16.51660738063386
  stroke_mm: 7.393
  rotation_range_deg: 7.683
  servo:
    board: 0
    channel: 14
    min_pulse_us: 1456.0
    max_pulse_us: 1689.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: nose_left_0.a0
  module: face
  control_point: nose_left_0
  pose_per_unit:
    rotation_rad:
    - 0.01876372727517567
    - -0.008153956476178418
    - -0.010233538636572786
    translation_m:
    - -0.0006130315391671413
    - -0.0038062874930500225
    - 0.0015177495829565453
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00038004460188909505
      - -0.0027069342256430527
      - -0.0015949148322607911
      translation_m:
      - 4.549133697210072e-06
      - -1.6744088680750698e-05
      - 1.3829252954778047e-05
    lever_mm: 1.0
  command_limits:
  - -1.0
  - 0.13566024045694003
  transmission: rocker
  lever_mm: 13.694644076655164
  half_range_deg: 17.610900943360377
  stroke_mm: 4.705
  rotation_range_deg: 1.488
  servo:
    board: 0
    channel: 15
    min_pulse_us: 1468.0
    max_pulse_us: 1701.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: nose_right_0.a0
  module: face
  control_point: nose_right_0
  pose_per_unit:
    rotation_rad:
    - 0.01912986931723819
    - 0.008008707981397911
    - 0.009742616693460429
    translation_m:
    - 0.0006135379669396402
    - -0.0038079211737304702
    - 0.0015187744897994402
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - 0.00017410798720127304
      - 0.0013088423219739438
      - 0.0015181835373779334
      translation_m:
      - -8.378559812599675e-06
      - 1.1674288616476876e-05
      - -1.2719877732790185e-05
    lever_mm: 1.0
  command_limits:
  - -0.9999999999999999
  - 0.13513337271512454
  transmission: rocker
  lever_mm: 13.694938273435717
  half_range_deg: 17.61907497456622
  stroke_mm: 4.705
  rotation_range_deg: 1.49
  servo:
    board: 1
    channel: 0
    min_pulse_us: 1299.0
    max_pulse_us: 1532.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a0
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.0026029355723479076
    - 0.07474235869533558
    - -0.03523475667498302
    translation_m:
    - -0.002782138713204537
    - 0.0051140726661141524
    - 0.004604186711045206
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.006704011423318163
      - -0.010244415870316149
      - -0.02769006904502705
      translation_m:
      - 0.0005594129722066511
      - -0.00820351753292592
      - 0.00816484854840266
    lever_mm: 35.21308712201592
  command_limits:
  - -0.04098320349311066
  - 1.0
  transmission: rocker
  lever_mm: 22.5554969418922
  half_range_deg: 19.2126058642332
  stroke_mm: 7.727
  rotation_range_deg: 4.931
  servo:
    board: 1
    channel: 1
    min_pulse_us: 1281.0
    max_pulse_us: 1514.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: cheek_left_0.a1
  module: face
  control_point: cheek_left_0
  pose_per_unit:
    rotation_rad:
    - -0.010498854503852764
    - 0.03445660356811676
    - 0.011383750953820333
    translation_m:
    - -0.00012870961032733768
    - -0.0033132007734241716
    - 0.003063629079231429
  couplings:
  - control_point: cheek_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0036369821600009114
      - -0.005298000397006125
      - -0.013050609748592268
      translation_m:
      - 0.0002254119484029763
      - -0.003261187927711937
      - 0.0032474277394858057
    lever_mm: 25.39257318382861
  command_limits:
  - -1.0
  - 0.9129623135180369
  transmission: rocker
  lever_mm: 24.877721608945375
  half_range_deg: 10.454989028622819
  stroke_mm: 8.636
  rotation_range_deg: 4.14
  servo:
    board: 1
    channel: 2
    min_pulse_us: 1378.0
    max_pulse_us: 1612.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 21.060000000000002
- name: cheek_right_0.a0
  module: face
  control_point: cheek_right_0
  pose_per_unit:
    rotation_rad:
    - -0.006254426624609048
    - 0.04245379294527517
    - -0.052569595058736415
    translation_m:
    - -0.002298305289995259
    - -0.013316048408061307
    - 0.003230742051140126
  couplings:
  - control_point: cheek_left_0
    pose_per_unit:
      rotation_rad:
      - -0.005944267120391161
      - 0.02329228020494322
      - -0.007730695841563764
      translation_m:
      - 0.00010575164670385216
      - -2.6863262604196553e-05
      - -0.0003337460421906636
    lever_mm: 1.0763371635427637
  command_limits:
  - -0.9999999999999999
  - 0.05042842914736587
  transmission: rocker
  lever_mm: 42.58946249851255
  half_range_deg: 19.039850260178152
  stroke_mm: 14.594
  rotation_range_deg: 4.084
  servo:
    board: 1
    channel: 3
    min_pulse_us: 1484.0
    max_pulse_us: 1717.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a0
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - -0.016937427603022363
    - -0.10538951355203925
    - -0.06484359888666641
    translation_m:
    - 0.017152236579175823
    - 0.003774034903382139
    - -0.0023561539247519137
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.004345152251258963
      - 0.04162780752494764
      - -0.013657990102512712
      translation_m:
      - 0.002015244499911324
      - -0.0014710811421028032
      - -0.0018693119970137288
    lever_mm: 16.404753133648185
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.000956275722656841
      - 0.0001410099296673706
      - -0.01221376109002593
      translation_m:
      - 0.0023248508329492892
      - 0.0008052174914557829
      - 0.0017878023618407223
    lever_mm: 16.00314247328262
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.006759448948962232
      - 0.006174922664509048
      - 0.013581202837854182
      translation_m:
      - -0.0019990210025044213
      - -0.0020036011013075923
      - 0.001397893780273276
    lever_mm: 16.610214924443362
  command_limits:
  - -1.0
  - 0.8255886471153884
  transmission: rocker
  lever_mm: 93.24075936154661
  half_range_deg: 10.955370494663182
  stroke_mm: 32.349
  rotation_range_deg: 13.064
  servo:
    board: 1
    channel: 4
    min_pulse_us: 1373.0
    max_pulse_us: 1606.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_left_0.a1
  module: face
  control_point: mouth_left_0
  pose_per_unit:
    rotation_rad:
    - 0.09106323279990715
    - -0.34943980984288875
    - -0.6160583526160006
    translation_m:
    - -0.0027188454263321836
    - 0.027774047762871828
    - -0.014883051654145553
  couplings:
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.0008975395937287924
      - -0.003658683042304878
      - 0.08029110834663909
      translation_m:
      - 0.0003888792018565793
      - 0.0002250606965626379
      - 0.007265511389123847
    lever_mm: 31.393120923460447
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.0019075509396762028
      - 0.02018218701465922
      - 0.04118754629160036
      translation_m:
      - 0.0006123124837861092
      - 0.004753231928263072
      - -0.0038322122802341824
    lever_mm: 26.463357708992785
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - -0.0026789512758209834
      - -0.021843078112885196
      - 0.022251160104277336
      translation_m:
      - 0.0007255959524749891
      - -0.0020250789209498216
      - 0.0021218945973794042
    lever_mm: 13.030820255466448
  command_limits:
  - -1.0
  - 0.4916807482375363
  transmission: rocker
  lever_mm: 136.39658716505556
  half_range_deg: 13.407694658277634
  stroke_mm: 47.178
  rotation_range_deg: 61.031
  servo:
    board: 1
    channel: 5
    min_pulse_us: 1421.0
    max_pulse_us: 1654.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a0
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.016053975739460272
    - 0.10386216262245164
    - 0.06736331636109406
    translation_m:
    - -0.0172742270485043
    - 0.0037680647685808173
    - -0.0022275962154760394
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.00625612678529866
      - -0.04337884243771597
      - 0.010855513871556595
      translation_m:
      - -0.0019016705076242842
      - -0.0014218998797666496
      - -0.0016016541575829956
    lever_mm: 15.05918492682131
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.0011579584971539772
      - 0.000930361114199758
      - 0.014441530468229631
      translation_m:
      - -0.002484292190080566
      - 0.0005396561514937816
      - 0.0017760490401049916
    lever_mm: 16.30532966952425
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.007513115616742602
      - -0.00863376701933589
      - -0.01478734401179353
      translation_m:
      - 0.002447268938107268
      - -0.0011705286251160703
      - 0.0011096103942662833
    lever_mm: 15.410348773543996
  command_limits:
  - -1.0
  - 0.8241346225015896
  transmission: rocker
  lever_mm: 93.69486762547714
  half_range_deg: 10.964103061961683
  stroke_mm: 32.506
  rotation_range_deg: 13.047
  servo:
    board: 1
    channel: 6
    min_pulse_us: 1373.0
    max_pulse_us: 1606.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_0.a1
  module: face
  control_point: mouth_right_0
  pose_per_unit:
    rotation_rad:
    - -0.09203534477565052
    - -0.36073248282977327
    - -0.6330261720432443
    translation_m:
    - -0.002820740314033998
    - -0.028687575842209292
    - 0.01509486629090864
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.002498428695023982
      - -0.006034117739092839
      - 0.08037619978079495
      translation_m:
      - 0.00023349482396523857
      - -0.00029642283183535647
      - -0.007477885883578694
    lever_mm: 31.98114898927987
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - 0.0035061813831897036
      - -0.024758373152674536
      - 0.022578788030597163
      translation_m:
      - 0.00104551067108418
      - 0.003390521511973566
      - -0.0029547842046014506
    lever_mm: 19.722015513132998
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0023575338061955766
      - 0.02439729206866682
      - 0.045657874146282404
      translation_m:
      - 0.0009494668717696451
      - -0.0058519445790087095
      - 0.004120036908451159
    lever_mm: 30.836937463615016
  command_limits:
  - -0.47713683350369474
  - 1.0
  transmission: rocker
  lever_mm: 138.98490394438804
  half_range_deg: 13.539707051080027
  stroke_mm: 48.065
  rotation_range_deg: 62.154
  servo:
    board: 1
    channel: 7
    min_pulse_us: 1344.0
    max_pulse_us: 1577.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_1.a0
  module: face
  control_point: mouth_left_1
  pose_per_unit:
    rotation_rad:
    - 0.05340204719251523
    - -0.03400068196796226
    - 0.031788358809467614
    translation_m:
    - 0.0005345416448249198
    - -0.005859532972868997
    - -0.002943888948815581
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - 0.01030472164326612
      - -0.07699951398871414
      - -0.10760843707221954
      translation_m:
      - 0.0008616257400869899
      - 8.314548495056795e-05
      - -0.004423374699342649
    lever_mm: 24.390097327745547
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - 0.022694463473702287
      - -0.0075624987804285854
      - 0.020231248040061742
      translation_m:
      - 0.002268383108433302
      - -0.0005272746438260968
      - 0.0037347280650165647
    lever_mm: 23.816825681485888
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.003191724804642107
      - 0.01102780552793342
      - -0.034311711838550425
      translation_m:
      - 0.0006771094218177541
      - 8.304126993284251e-06
      - -0.0005056994177674773
    lever_mm: 4.573332996432109
  command_limits:
  - -1.0
  - 0.8780323596818935
  transmission: rocker
  lever_mm: 35.60201919943582
  half_range_deg: 10.649443763252119
  stroke_mm: 12.356
  rotation_range_deg: 7.623
  servo:
    board: 1
    channel: 8
    min_pulse_us: 1376.0
    max_pulse_us: 1609.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_1.a0
  module: face
  control_point: mouth_right_1
  pose_per_unit:
    rotation_rad:
    - -0.05083186565221416
    - -0.029864441540052668
    - 0.033618291257180265
    translation_m:
    - 0.00045519921733298135
    - 0.005933069242435503
    - 0.002811999474911736
  couplings:
  - control_point: mouth_left_0
    pose_per_unit:
      rotation_rad:
      - -0.023864124691038015
      - -0.012093816043011808
      - 0.022664861763894335
      translation_m:
      - 0.0020884328381192098
      - 0.0004199169118630434
      - -0.003912661847618973
    lever_mm: 24.2077638824218
  - control_point: mouth_right_0
    pose_per_unit:
      rotation_rad:
      - -0.00959525467640921
      - -0.07012206373164798
      - -0.10954468571138204
      translation_m:
      - 0.0010120926309046977
      - -0.0001497585110736506
      - 0.00416825500157972
    lever_mm: 23.322078969867228
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0031512219026331154
      - 0.011164979309015171
      - -0.03435561773659748
      translation_m:
      - 0.0006865101307570968
      - -6.924073863180852e-05
      - 0.0005192111631636403
    lever_mm: 4.692269069140169
  command_limits:
  - -0.885967987764905
  - 1.0
  transmission: rocker
  lever_mm: 35.76290900781126
  half_range_deg: 10.604633869582466
  stroke_mm: 12.412
  rotation_range_deg: 7.334
  servo:
    board: 1
    channel: 9
    min_pulse_us: 1377.0
    max_pulse_us: 1610.0
    neutral_pulse_us: 1500.0
    direction: -1
    angle_range_deg: 20.970000000000002
- name: mouth_left_2.a0
  module: face
  control_point: mouth_left_2
  pose_per_unit:
    rotation_rad:
    - -0.20247643359699274
    - 0.06048145725414563
    - 0.15278135297753928
    translation_m:
    - 0.01465101908025343
    - 0.0038995788876848418
    - 0.005458553251093503
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - 0.008872325877558847
      - -0.00988147615464441
      - -0.007850735676911167
      translation_m:
      - 0.000613769388931265
      - -4.217894852481615e-06
      - -0.004074650765808608
    lever_mm: 22.639864528144404
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - 0.014296151675392445
      - 0.01244016078484237
      - 0.014082952263893587
      translation_m:
      - 0.0015295194036672709
      - 0.003292684293056217
      - -0.009063121755009697
    lever_mm: 53.64217807722036
  - control_point: mouth_right_2
    pose_per_unit:
      rotation_rad:
      - 0.0066596365879917985
      - -0.005218979247287168
      - -0.0026760458368950114
      translation_m:
      - 0.0001488015639450326
      - 0.0014419621262283903
      - -0.002541378552726437
    lever_mm: 16.07489619301793
  command_limits:
  - -0.9071777076556986
  - 1.0
  transmission: rocker
  lever_mm: 88.5338799518941
  half_range_deg: 10.486699755202144
  stroke_mm: 30.732
  rotation_range_deg: 28.494
  servo:
    board: 1
    channel: 10
    min_pulse_us: 1389.0
    max_pulse_us: 1622.0
    neutral_pulse_us: 1500.0
    direction: 1
    angle_range_deg: 20.970000000000002
- name: mouth_right_2.a0
  module: face
  control_point: mouth_right_2
  pose_per_unit:
    rotation_rad:
    - 0.20231023830042844
    - 0.05855413977800664
    - 0.1514452781272037
    translation_m:
    - 0.014895460123826617
    - -0.0043345165771998375
    - -0.005191844702411135
  couplings:
  - control_point: mouth_left_1
    pose_per_unit:
      rotation_rad:
      - -0.015285673173659302
      - 0.012837139295075605
      - 0.016031460164876853
      translation_m:
      - 0.0013000588020749492
      - -0.003727479811432337
      - 0.008967728528279248
    lever_mm: 53.62652425097782
  - control_point: mouth_right_1
    pose_per_unit:
      rotation_rad:
      - -0.009344052407880745
      - -0.010303090073136767
      - -0.0091966792262832
      translation_m:
      - 0.0005594093262456846
      - 0.00037398277455232004
      - 0.003936467465950119
    lever_mm: 21.857225533660863
  - control_point: mouth_left_2
    pose_per_unit:
      rotation_rad:
      - -0.007424847498478063
      - -0.004455904991558344
      - -0.0009175005158109083
      translation_m:
      - 0.000737706099588502
      - -0.00036010365759414604
      - 0.002205602267422442
    lever_mm: 12.88050021361157
  command_limits:
  - -0.9999999999999999
  - 0.8997432069386473
  transmission: rocker
  lever_mm: 89.53477047389259
  half_range_deg: 10.527738658020589
  stroke_mm: 31.078
  rotation_range_deg: 28.236
  servo:
    board: 1
    channel: 11
    min_pulse_us: 1389.0
    max_pulse_us: 1622.0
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
