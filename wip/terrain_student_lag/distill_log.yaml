- round: 0
  driver: teachers
  samples: 21588
  loss: 0.04556
  success:
    0:mixed: 0.375
    1:gaps: 0.75
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 0.75
- round: 1
  driver: student
  samples: 43192
  loss: 0.04137
  success:
    0:mixed: 0.875
    1:gaps: 0.75
    2:stairs: 0.625
    3:slopes: 1.0
  wall_minutes: 1.75
- round: 2
  driver: student
  samples: 65356
  loss: 0.03901
  success:
    0:mixed: 0.75
    1:gaps: 0.5
    2:stairs: 0.625
    3:slopes: 0.875
  wall_minutes: 2.79
- round: 3
  driver: student
  samples: 87375
  loss: 0.03785
  success:
    0:mixed: 0.875
    1:gaps: 0.5
    2:stairs: 0.875
    3:slopes: 1.0
  wall_minutes: 3.76
- round: 4
  driver: student
  samples: 108663
  loss: 0.03837
  success:
    0:mixed: 0.5
    1:gaps: 0.625
    2:stairs: 0.875
    3:slopes: 1.0
  wall_minutes: 4.73
- round: 5
  driver: student
  samples: 130522
  loss: 0.03719
  success:
    0:mixed: 0.75
    1:gaps: 0.375
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 5.89
- round: 6
  driver: student
  samples: 153216
  loss: 0.03703
  success:
    0:mixed: 0.625
    1:gaps: 0.625
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 7.36
- round: 7
  driver: student
  samples: 176233
  loss: 0.03694
  success:
    0:mixed: 0.75
    1:gaps: 1.0
    2:stairs: 1.0
    3:slopes: 1.0
  wall_minutes: 9.32
- round: 8
  driver: student
  samples: 200085
  loss: 0.03682
  success:
    0:mixed: 0.75
    1:gaps: 0.625
    2:stairs: 0.625
    3:slopes: 1.0
  wall_minutes: 11.39
- round: 9
  driver: student
  samples: 220757
  loss: 0.03654
  success:
    0:mixed: 0.5
    1:gaps: 0.625
    2:stairs: 0.75
    3:slopes: 1.0
  wall_minutes: 13.39
- round: 10
  driver: student
  samples: 244063
  loss: 0.03593
  success:
    0:mixed: 1.0
    1:gaps: 0.625
    2:stairs: 1.0
    3:slopes: 1.0
  wall_minutes: 15.32
- round: 11
  driver: student
  samples: 267732
  loss: 0.03604
  success:
    0:mixed: 0.875
    1:gaps: 0.5
    2:stairs: 0.625
    3:slopes: 1.0
  wall_minutes: 17.78
