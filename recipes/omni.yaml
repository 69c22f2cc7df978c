# models/omni: planar velocity commands (vx, vy, yaw rate) through the CPG's step directions,
# fine-tuned from models/flat_nominal: its forward-speed tracking carries over, the steering prior
# (configs/cpg/steering.yaml) turns the strides the way the command asks and the policy learns the rest.
# The first stage steers while walking forwards but rolls over stepping sideways or backwards; the
# second widens the stance and lengthens the stance phase (omni_wide) and trains on;
# the third adds Raibert's foot placement to the gait (omni_feedback), which makes
# side-steps and turns on the spot stand with constant actions; the fourth lets the steering prior
# shorten the strides of slow commands (omni_slow), so turning on the spot at 1 rad/s
# is not the gait's 2 rad/s; the fifth acts in the mirror world whenever the command turns right
# (omni_mirror), so its right turns are its left turns mirrored; the sixth narrows the
# tracking kernels; the seventh trains on (its mirrored straight commands changed nothing, its
# steps mended the side-steps); the eighth puts the mirror-symmetry term on the straight commands,
# which stops the straight walk turning; the ninth lets the prior shorten the strides of every
# command slower than 0.8 m/s, so 0.5 m/s straight is not the gait's 0.8; the tenth halves the
# planar-velocity kernel, so 0.13 m/s too fast costs what it should; the eleventh draws more
# commands where uniform draws miss: walking while turning and the box's corners; the twelfth doubles
# the yaw term's weight, for the commands that move sideways and turn at once (docs/steering.md).
name: omni
description: Omnidirectional velocity tracking (vx, vy, yaw rate) on flat ground, from models/flat_nominal.
shipped: models/omni
stages:
  - name: omni
    # configs/ppo.yaml's coupled CPG with the planar command and the steering channel; its
    # forward-speed input becomes the command's vx entry, the new inputs and the step-direction
    # outputs start at zero weight
    config: [configs/task/planar_command.yaml, configs/cpg/steering.yaml]
    seed: 22
    steps: 2000000
    start: models/flat_nominal
    hp: {learning_rate: 2.0e-4}
    overrides:
      training: {checkpoint_freq: 250000, eval_freq: 100000, eval_episodes: 8,
                 critic_warmup_steps: 100000}   # the critic fits the new rewards first
  - name: omni_wide
    # the critic meets the wider, slower gait first
    overrides:
      env:
        action_options:
          cpg: {y_offset_m: 0.06}
          cpg_duty_factor: 0.7
      training: {critic_warmup_steps: 50000}
    seed: 23
    steps: 2877760
    start: previous
  - name: omni_feedback
    # the critic meets the feedback gait first
    overrides:
      env:
        action_options: {cpg_velocity_feedback_max_m: 0.08, cpg_velocity_feedback_s: 0.1}
        task_options: {single_axis_share: 0.3}
      training: {critic_warmup_steps: 50000}
    seed: 25
    steps: 1175400
    start: previous
  - name: omni_slow
    # the critic meets the slower strides first
    overrides: {env: {action_options: {cpg_steering_slow_m_s: 0.5}}, training: {critic_warmup_steps: 50000}}
    seed: 26
    steps: 3000000
    start: previous
    # Selected on the corners of the command box, where drawn commands rarely go and where the policy
    # falls if it falls (side-steps, turns on the spot, back-ups); none of them is a held-out command.
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 1750000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4]]
  - name: omni_mirror
    overrides: {env: {mirror_right_commands: true}}
    seed: 27
    steps: 1064160
    start: previous
    # The fourth stage's corner grid plus a turn each way while walking, where it was lopsided.
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 500000
      include_start: true
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6]]
  - name: omni_track
    # the critic meets the narrower kernels first
    overrides:
      env:
        task_options: {tracking_sigma_m2_s2: 0.1, tracking_yaw_sigma_rad2_s2: 0.1}
      training: {critic_warmup_steps: 50000}
    seed: 29
    steps: 1000000
    start: previous
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 250000
      include_start: true
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6]]
  # The sixth stage's grid plus walking straight at 0.45 and 0.7 m/s, where it turned.
  - name: omni_straight
    overrides: {env: {mirror_straight_share: 0.5}}
    seed: 31
    steps: 1095008
    start: previous
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 750000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6], [0.45, 0, 0], [0.7, 0, 0]]
  - name: omni_straight_symmetry
    config: stage:omni_track
    overrides: {training: {symmetry: {states: straight, weight: 0.02}}}
    seed: 33
    steps: 500000
    start: previous
  - name: omni_slow_symmetry
    overrides: {env: {action_options: {cpg_steering_slow_m_s: 0.8}}}
    seed: 34
    steps: 1000000
    start: previous
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 500000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6], [0.45, 0, 0], [0.7, 0, 0]]
  # The ninth stage's grid plus two walking turns near 0.8 m/s, where the ninth stage overshot.
  - name: omni_narrow
    overrides: {env: {task_options: {tracking_sigma_m2_s2: 0.05}}}
    seed: 37
    steps: 1000000
    start: previous
    select:
      seed: 6000
      episodes: 84
      metric: tracking_max
      from_steps: 750000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6], [0.45, 0, 0], [0.7, 0, 0],
                 [0.85, 0, 0.55], [0.75, 0, -0.65]]
  # The grid above plus a back-diagonal corner and a fast turning side-step.
  - name: omni_narrow_cover
    overrides: {env: {task_options: {edge_share: 0.2, walk_turn_share: 0.4}}}
    seed: 40
    steps: 1000000
    start: previous
    select:
      seed: 6000
      episodes: 96
      metric: tracking_max
      from_steps: 500000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6], [0.45, 0, 0], [0.7, 0, 0],
                 [0.85, 0, 0.55], [0.75, 0, -0.65], [-0.45, 0.45, 0], [1.3, -0.4, 0.7]]
  # The same grid as the eleventh stage.
  - name: omni_yaw
    overrides: {env: {task_options: {extra_weights: {yaw_tracking: 1.0}}}}
    seed: 41
    steps: 1000000
    start: previous
    select:
      seed: 6000
      episodes: 96
      metric: tracking_max
      from_steps: 500000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6], [0.45, 0, 0], [0.7, 0, 0],
                 [0.85, 0, 0.55], [0.75, 0, -0.65], [-0.45, 0.45, 0], [1.3, -0.4, 0.7]]
