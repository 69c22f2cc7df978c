- round: 0
  driver: teachers
  samples: 21176
  loss: 0.00402
  success:
    0:mixed: 0.625
    1:stairs: 0.625
    2:gaps: 0.5
    3:slopes: 1.0
  wall_minutes: 0.99
- round: 1
  driver: student
  samples: 40318
  loss: 0.00441
  success:
    0:mixed: 0.25
    1:stairs: 0.625
    2:gaps: 0.625
    3:slopes: 1.0
  wall_minutes: 1.93
- round: 2
  driver: student
  samples: 62256
  loss: 0.00451
  success:
    0:mixed: 0.75
    1:stairs: 0.75
    2:gaps: 0.625
    3:slopes: 1.0
  wall_minutes: 2.96
- round: 3
  driver: student
  samples: 81838
  loss: 0.00436
  success:
    0:mixed: 0.375
    1:stairs: 0.5
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 3.91
- round: 4
  driver: student
  samples: 101779
  loss: 0.00445
  success:
    0:mixed: 0.375
    1:stairs: 0.5
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 4.89
- round: 5
  driver: student
  samples: 124079
  loss: 0.00461
  success:
    0:mixed: 0.875
    1:stairs: 0.75
    2:gaps: 0.625
    3:slopes: 1.0
  wall_minutes: 6.17
- round: 6
  driver: student
  samples: 144015
  loss: 0.00467
  success:
    0:mixed: 0.5
    1:stairs: 0.625
    2:gaps: 0.5
    3:slopes: 1.0
  wall_minutes: 7.32
- round: 7
  driver: student
  samples: 163094
  loss: 0.00498
  success:
    0:mixed: 0.5
    1:stairs: 0.25
    2:gaps: 0.25
    3:slopes: 1.0
  wall_minutes: 8.42
