- round: 0
  driver: teachers
  samples: 20759
  loss: 0.00233
  success:
    0:mixed: 0.625
    1:stairs: 0.75
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 0.69
- round: 1
  driver: student
  samples: 39625
  loss: 0.00214
  success:
    0:mixed: 0.375
    1:stairs: 0.75
    2:gaps: 0.5
    3:slopes: 1.0
  wall_minutes: 1.45
- round: 2
  driver: student
  samples: 59601
  loss: 0.00219
  success:
    0:mixed: 0.625
    1:stairs: 0.25
    2:gaps: 0.5
    3:slopes: 1.0
  wall_minutes: 2.23
- round: 3
  driver: student
  samples: 81261
  loss: 0.00238
  success:
    0:mixed: 0.625
    1:stairs: 0.875
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 3.19
- round: 4
  driver: student
  samples: 100438
  loss: 0.00242
  success:
    0:mixed: 0.625
    1:stairs: 0.625
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 4.03
- round: 5
  driver: student
  samples: 122081
  loss: 0.00234
  success:
    0:mixed: 0.375
    1:stairs: 1.0
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 4.99
- round: 6
  driver: student
  samples: 143359
  loss: 0.00245
  success:
    0:mixed: 0.5
    1:stairs: 0.625
    2:gaps: 1.0
    3:slopes: 1.0
  wall_minutes: 6.05
- round: 7
  driver: student
  samples: 163276
  loss: 0.0024
  success:
    0:mixed: 0.5
    1:stairs: 0.5
    2:gaps: 0.75
    3:slopes: 1.0
  wall_minutes: 7.12
