- round: 0
  driver: teachers
  samples: 20884
  loss: 0.04691
  success:
    0:mixed: 0.375
    1:gaps: 0.75
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 0.64
- round: 1
  driver: student
  samples: 41901
  loss: 0.04231
  success:
    0:mixed: 0.75
    1:gaps: 0.625
    2:stairs: 0.625
    3:slopes: 1.0
  wall_minutes: 1.42
- round: 2
  driver: student
  samples: 63911
  loss: 0.03969
  success:
    0:mixed: 0.75
    1:gaps: 0.625
    2:stairs: 0.625
    3:slopes: 0.875
  wall_minutes: 2.44
- round: 3
  driver: student
  samples: 86709
  loss: 0.03924
  success:
    0:mixed: 1.0
    1:gaps: 0.625
    2:stairs: 0.75
    3:slopes: 0.875
  wall_minutes: 3.83
- round: 4
  driver: student
  samples: 107200
  loss: 0.03845
  success:
    0:mixed: 0.625
    1:gaps: 0.625
    2:stairs: 0.875
    3:slopes: 1.0
  wall_minutes: 4.87
- round: 5
  driver: student
  samples: 127337
  loss: 0.03835
  success:
    0:mixed: 0.5
    1:gaps: 0.375
    2:stairs: 0.875
    3:slopes: 1.0
  wall_minutes: 5.84
- round: 6
  driver: student
  samples: 146348
  loss: 0.03813
  success:
    0:mixed: 0.375
    1:gaps: 0.75
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 6.75
- round: 7
  driver: student
  samples: 167695
  loss: 0.0383
  success:
    0:mixed: 0.5
    1:gaps: 0.875
    2:stairs: 1.0
    3:slopes: 0.875
  wall_minutes: 7.8
- round: 8
  driver: student
  samples: 190785
  loss: 0.03705
  success:
    0:mixed: 0.75
    1:gaps: 0.75
    2:stairs: 0.625
    3:slopes: 0.75
  wall_minutes: 9.13
- round: 9
  driver: student
  samples: 210995
  loss: 0.03687
  success:
    0:mixed: 0.625
    1:gaps: 0.75
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 10.38
- round: 10
  driver: student
  samples: 231742
  loss: 0.03678
  success:
    0:mixed: 0.5
    1:gaps: 0.625
    2:stairs: 0.75
    3:slopes: 0.875
  wall_minutes: 11.55
- round: 11
  driver: student
  samples: 252652
  loss: 0.03703
  success:
    0:mixed: 0.625
    1:gaps: 0.75
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 12.68
