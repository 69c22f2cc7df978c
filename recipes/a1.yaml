# models/a1: one CPG-mode policy driven by planar commands across the terrain grid, with what a
# robot could have in its observation (proprioception, the command, the CPG state, a noisy 11 x 7
# heightmap in its yaw frame and height samples around each foot) and no helper reading the true
# geometry in the control path. The first stage puts models/omni's planar-command policy on the
# grid; the second trains it under the randomisation the A1 must survive (friction, payload, motor
# strength, pushes, motor latency) in 20 s episodes, all at once; the third brings that
# randomisation in by a ramp; the fourth gives the policy its feet's swing height and stance height
# (the CPG's clearance and foot height channels) and the curriculum a row per kind; the fifth the
# height samples around each foot and the tilt against the ground's slope; the sixth weights the
# kinds that lag, with pits to climb out of and a cost on toes against risers; the seventh charges
# swings below the ground ahead; the eighth lets the swings rise to 20 cm and levels the feet by
# half the trunk's tilt; the ninth gives each foot a stride-centre shift and charges feet standing
# on edges. The tenth (slopes to 32 deg, 32 envs) and the eleventh (the terrain heights where each
# foot is predicted to land) were not kept (fewer successes on the selection seeds); the twelfth,
# from the ninth, puts two of the eight envs on models/terrain's mixed course with its section
# curriculum, the ninth's grid on six (a tie with the ninth on the selection seeds); the thirteenth,
# from it, half the envs on the course: its final model is models/a1. The fourteenth (in progress)
# ends a course episode when a foot is down a gap and runs two envs on gaps alone. Not reached: the
# courses' gaps (models/terrain acts in another action space, stride scales on a fixed trot, so it
# cannot label this policy's actions directly).
name: a1
description: Planar commands across the terrain grid, from models/omni.
shipped: models/a1
stages:
  - name: a1_grid
    # models/omni's last stage as it trained, onto the grid: the 2 ms physics step, the grid and its
    # curriculum, the 2-D heightmap; no heading assist, edge distances or terrain-aware swing
    config: [recipes/omni.yaml:omni_yaw, configs/robot/physics_2ms.yaml, configs/terrain/grid.yaml,
             configs/observation/heightmap_2d.yaml]
    overrides:
      training: {checkpoint_freq: 100000, vec: subproc, workers: 2}
      replay: !replace {env: {initial_joint_noise_rad: 0.02, action_options: {initial_phase_noise_rad: 0.1}}}
    hp: {learning_rate: 1.0e-4}
    seed: 301
    steps: 1541016
    start: models/omni
  - name: a1_grid_robust
    # the randomisation the A1 must survive, all at once, in 20 s episodes (the held-out tile
    # test's length), the heightmap read from the world description (the rays' heights, cheaper)
    overrides:
      env:
        max_episode_steps: 2000
        observation_options: {heightmap_source: world}
        randomization:
          enabled: true
          friction_range: [0.3, 1.25]
          added_mass_kg_range: [0.0, 5.0]
          payload_offset_m_range: [-0.05, 0.05]
          motor_strength_range: [0.9, 1.1]
          push_interval_s: 5.0
          push_velocity_m_s: [0.0, 1.0]
          latency_s_range: [0.0, 0.01]
      replay: {env: {randomization: {enabled: false}}}
    seed: 302
    steps: 4216784
    start: previous
  - name: a1_grid_ramp
    seed: 303
    steps: 3384296
    start: previous
    overrides:
      training:
        randomization_ramp_steps: 2500000
    note: >-
      the same config, its randomisation brought in from nominal over the first 2.5 M steps, so the
      grid's rows are climbed before pushes, low friction and latency come back in full
  - name: a1_grid_swing
    # the hardest rows' stairs (15 cm) and obstacles (10 cm) stand higher than the trot's fixed
    # 7 cm swing: per leg, a swing height of 0 to 14 cm (its centre, the action's 0, is the 7 cm
    # the policy walked with) and a foot height shift of ±8 cm (the trunk's pitch and height on
    # stairs and slopes); a row per kind, so rough ground's promotions no longer lift the stairs
    seed: 304
    steps: 2177824
    start: previous
    overrides:
      env:
        action_options: {cpg_clearance_range_m: [0.0, 0.14], cpg_foot_z_offset_m: 0.08}
        terrain_options: {rows_per_kind: true}
      training: {update_threads: 2}  # the update on both cores while the workers wait (from its second start)
  - name: a1_grid_feet
    # what the feet are about to step on: the terrain heights under each foot and on two rings
    # of 8 points 6 and 12 cm around it (a gap or a stone's edge between the 15 cm heightmap's
    # samples), with the heightmap's noise; and the trunk's tilt charged against the ground's
    # slope along its heading, not against the horizon (a trunk level with a 25 deg pyramid or
    # a flight it climbs is not tilted)
    seed: 305
    steps: 2036712  # stopped there: the stairs' rows stayed at 4-5 of 10, stones' and gaps' at 0-1
    start: previous
    overrides:
      env:
        observation_options: {foot_heights_rings_m: [0.06, 0.12], foot_heights_ring_points: 8}
        task_options: {extra_weights: {orientation: 0.0, terrain_orientation: 0.5}}
  - name: a1_grid_hard
    # the kinds that lag get the training: 13 columns, three of pyramid stairs (two of them pits,
    # which a robot spawned at the centre climbs out of: the raised pyramid has it walk down first,
    # and climbing is what failed) and two each of stepping stones and gaps, one of each other
    # kind, the pyramid slopes also as a pit; and the
    # swing height, which PPO left at its 7 cm centre with its starting noise (std 0.2 of the
    # action, 1.4 cm), explores again at std 0.5 (3.5 cm), the other channels keeping theirs;
    # and a toe pushing against a riser or a box's side costs 0.1 a foot and step (foot_stumble):
    # the feet stage's rear feet swung 6-8 cm high into the first 10 cm riser and stayed there
    seed: 306
    steps: 6000000
    start: previous
    reset_log_std: {clearance: -0.7}
    overrides:
      env:
        terrain_options:
          kinds: [flat, rough, pyramid_slopes, pyramid_slopes_pit, pyramid_stairs, pyramid_stairs_pit,
                  discrete_obstacles, stepping_stones, gap, wave]
          proportions: [1, 1, 1, 1, 1, 2, 1, 2, 2, 1]
          columns: 13
        task_options: {extra_weights: {foot_stumble: 0.1}}
      training: {eval_workers: 2}  # the periodic evaluation on both cores
  - name: a1_grid_climb
    # the sixth stage's policy still swings its feet as high on stairs as on flat ground (front 8,
    # rear 4-5 cm commanded against 10 cm risers) and stops at the first riser: a swinging sole
    # below the true ground from under it to 10 cm ahead along the commanded travel, plus 3 cm,
    # costs 2 a metre a foot and step (foot_clearance; the reward reads the world, the policy its
    # heightmap and foot rings), from lift-off, while a higher swing can still help
    seed: 307
    steps: 3000000
    start: previous
    overrides:
      env:
        task_options: {extra_weights: {foot_clearance: 2.0}}
  - name: a1_grid_reach
    # the rear feet swing lower than the front ones for the same command (the zero-action trot at
    # the 14 cm top: front 12, rear 10 cm), so a 10 cm riser is at their limit and a 15 cm one past
    # it: swing heights of 0 to 20 cm, the policy carried over commanding the swings it did
    # (--init-from rescales the channel); and the foot targets turned back by half the trunk's
    # measured roll and pitch: the seventh stage's policy pitched up at the first riser, its
    # trunk-frame legs throwing the front feet up and the rear ones forward, and fell in 8 of 8
    # episodes before x = 2.1 m on the 10 cm stair course; with this alone, untrained, 3 of 8
    # walked the 10 s and every one passed x = 2.2 m (selection seeds 46400-46407)
    seed: 308
    steps: 3000000
    start: previous
    overrides:
      env:
        action_options: {cpg_clearance_range_m: [0.0, 0.2], cpg_attitude_compensation: 0.5}
  - name: a1_grid_place
    # gaps and stepping stones stay at their first rows (the eighth stage's 15 cm gaps: the rear
    # feet drop into the gap behind a front pair that crossed): where a foot lands is the skill, and
    # the policy could choose it only through the stride's length. A per-leg stride-centre shift of
    # +-7 cm (cpg_foot_x_offset_m, models/terrain's; its weights start at 0, so the stage starts as
    # the eighth ended, exploring it at std 0.5, 3.5 cm) and models/terrain's cost on a foot standing
    # within 4 cm of an edge (foot_edge 0.3; on tiles the distance to the nearest edge in the plane)
    seed: 309
    steps: 3000000
    start: previous
    reset_log_std: {foot_x_offset: -0.7}
    overrides:
      env:
        action_options: {cpg_foot_x_offset_m: 0.07}
        task_options: {extra_weights: {foot_edge: 0.3}}
  - name: a1_grid_steep
    # the eighth and ninth stages' falls on the courses (selection seeds 46400+): on 20 and 30 deg
    # ramps the trunk turns off its heading while it climbs and rolls over (the ninth: 8 of 8 falls
    # on 30 deg ramps a roll), and the grid never built a slope past 25 deg: the slopes' columns
    # now rise to 32 deg at their top row. The
    # batch of each update comes from 32 envs of 128 steps instead of 8 of 512 (the same 4,096
    # samples, four times the tiles and episodes in each), and every env starts on the rows where
    # the ninth stage's envs ended instead of climbing back from the lower half
    seed: 310
    steps: 3000000
    start: previous
    hp: {n_steps: 128}
    overrides:
      env:
        terrain_options:
          kind_options:
            pyramid_slopes: {ranges: {slope_deg: [5.0, 32.0]}}
            pyramid_slopes_pit: {ranges: {slope_deg: [5.0, 32.0]}}
      training: {n_envs: 32, carry_grid_rows: true}
    note: >-
      not kept: on the selection seeds (46400+, 8 episodes a row, 2 a flat command) 41 successes
      against the ninth stage's 45 (flat 11/15 against 13/15, 25 deg pyramids 1/8 against 3/8,
      MuJoCo flat and rough 3 cm 7/8 each against 8/8), every course row 0/8 in both
  - name: a1_grid_land
    # where a foot lands decides a gap or a riser, and the policy saw the ground only around where
    # each foot is now: the terrain heights at each foot's predicted next touchdown (the CPG's
    # stride along its step direction, the trunk's velocity times the time to touchdown) and on a
    # 6 cm ring of 8 around it, relative to the foot (landing_heights; the same perceived source
    # and noise as the heightmap, no edge or label), 36 new inputs that start at zero weight. The
    # ninth stage's config otherwise; every env starts on the rows where the ninth's ended
    config: stage:a1_grid_place
    seed: 311
    steps: 3000000
    start: stage:a1_grid_place
    overrides:
      env:
        observation_options: {landing_heights: true, landing_heights_rings_m: [0.06]}
      training: {carry_grid_rows: true}
    note: >-
      not kept: 3,003,584 steps, 133.7 min, two starts; on the selection seeds (46400+, 8 episodes
      a row, 2 a flat command) at its end 43 successes over the sixteen rows after flat against the
      ninth stage's 45 (25 deg pyramids 2/8 against 3/8, MuJoCo 10 deg 6/8 against 8/8), flat 12/15
      against 13/15, rows met 1 against 4; at 2,225,344 steps 45 against 45; its gap and stone rows
      did not move (0.38 to 0.75, 0.38 to 0.12 of 9); its folder is at commit 0c09b91
  - name: a1_grid_course
    # every course row of the held-out table is 0/20 while the tiles of the same heights are not:
    # the grid never asks for a straight crossing of a 20-35 cm gap, a flight of 4 steps or a
    # ramp past ~13 deg (the slope pits' rows stall at 3.4-4.0), and a course is crossed on a
    # heading the policy must hold itself. Two of the eight envs (training.env_groups) run
    # models/terrain's mixed course (gaps, stairs up and down, ramps in a random order) with its
    # per-section curriculum (13 levels: gaps 5-35 cm, steps 2-18 cm, ramps 5-35 deg), driven by
    # the heading command a course replay gives (vx 0.5-1.2 m/s, vy 0, heading 0: the policy turns
    # itself back, the env does not steer); the other six keep the ninth stage's grid, starting
    # where its envs ended
    config: stage:a1_grid_place
    seed: 312
    steps: 3000000
    start: stage:a1_grid_place
    overrides:
      training:
        carry_grid_rows: true
        env_groups:
          - envs: 2
            env:
              terrain: mixed
              terrain_options: {sections: [gaps, stairs, slopes], section_order: random, num_gaps: 4,
                                gap_spacing: [0.3, 0.8], num_stairs: 4, stair_depth: [0.22, 0.35],
                                ramp_length_m: 2.0, join_length_m: [0.6, 1.2]}
              task_options: {command_vx_m_s: [0.5, 1.2], command_vy_m_s: 0.0, command_heading_rad: 0.0,
                             command_yaw_rad_s: [-1.0, 1.0], zero_command_share: 0.0, edge_share: 0.0,
                             walk_turn_share: 0.0, single_axis_share: 0.0}
            curriculum:
              parameter: difficulty
              num_levels: 13
              per_section: true
              ranges: {gap_width: [0.05, 0.35], slope_deg: [5.0, 35.0], stair_height: [0.02, 0.18]}
    note: >-
      not kept: 3,001,656 steps, 134.0 min, three starts; on the selection seeds (46400+ and 46500+,
      8 episodes a row each, 2 a flat command) 114 successes over both tables (flat commands met
      included) at 2,151,736 steps and 112 at its end, against the ninth stage's 112: no candidate
      ahead by more than the swing of one checkpoint to the next; every course, stair-tile and
      stone row 0/8 in all three (but 1/8 on raised stairs at its end). On the easier courses
      (46400+, 8 episodes) its end crosses 20 deg ramps 8/8 (the ninth 0/8) and 10 cm stairs 8/8
      (8/8), 20 cm gaps 0/8 (0/8); the thirteenth stage starts from it
  - name: a1_grid_course_half
    # the twelfth stage's course envs learnt what the grid never asked for (the 20 deg ramp course
    # 0/8 -> 8/8 with the 10 cm stairs kept) while its section levels climbed slowly (ramps to
    # 20-27.5 deg, steps to 7-11 cm, gaps 7.5-12.5 cm at its end): half of the eight envs on the
    # course, the other half on the grid from the rows where the twelfth's grid envs ended
    config: stage:a1_grid_course
    seed: 313
    steps: 3000000
    start: previous
    overrides:
      training:
        carry_grid_rows: true
        env_groups:
          - envs: 4
            env:
              terrain: mixed
              terrain_options: {sections: [gaps, stairs, slopes], section_order: random, num_gaps: 4,
                                gap_spacing: [0.3, 0.8], num_stairs: 4, stair_depth: [0.22, 0.35],
                                ramp_length_m: 2.0, join_length_m: [0.6, 1.2]}
              task_options: {command_vx_m_s: [0.5, 1.2], command_vy_m_s: 0.0, command_heading_rad: 0.0,
                             command_yaw_rad_s: [-1.0, 1.0], zero_command_share: 0.0, edge_share: 0.0,
                             walk_turn_share: 0.0, single_axis_share: 0.0}
            curriculum:
              parameter: difficulty
              num_levels: 13
              per_section: true
              ranges: {gap_width: [0.05, 0.35], slope_deg: [5.0, 35.0], stair_height: [0.02, 0.18]}
    note: >-
      3,001,152 steps, 126.2 min, two starts; on the selection seeds (46400+ and 46500+, 8 episodes
      a row each, 2 a flat command) at its end 59 and 59 successes (flat commands met included)
      against the ninth stage's 58 and 54, rows met 5 and 4 against 4 and 3: 98 successes over the
      rows after flat against 86 (15 cm stairs 4/8 on the second table, obstacles, pushes), flat
      commands 10/15 on both against 13/15 (1.5 m/s 0.17 m/s short, the walk-and-turn pair 0.19 m/s
      fast, the side steps 0.22 rad/s off the yaw rate)
    shipped: models/a1
  - name: a1_grid_gaps
    # the thirteenth's course envs cross the course's stairs and ramps and then stay wedged at its
    # first gap for the rest of the episode (selection seeds 46400-46402 at 1.95 M steps: to x =
    # 11.8 m at 0.85 m/s, or 1.8 m when the gaps come first, there with the rear feet 15-22 cm down
    # the 20 cm gap and the trunk pitched -0.6 rad, no fall to end it), so their gap levels stay at 1-3
    # (7.5-12.5 cm). Here a foot 12 cm down a gap ends a course env's episode (models/terrain's
    # fall_foot_depth_m: a new attempt instead of 20 s stuck), and two of the four course envs run
    # six gaps alone, each 5-30 cm wide, drawn per episode (one curriculum drives a run's envs: the
    # other two's)
    config: stage:a1_grid_course_half
    seed: 314
    steps: 3000000
    start: previous
    overrides:
      training:
        carry_grid_rows: true
        env_groups:
          - envs: 2
            env:
              terrain: mixed
              terrain_options: {sections: [gaps, stairs, slopes], section_order: random, num_gaps: 4,
                                gap_spacing: [0.3, 0.8], num_stairs: 4, stair_depth: [0.22, 0.35],
                                ramp_length_m: 2.0, join_length_m: [0.6, 1.2]}
              task_options: {command_vx_m_s: [0.5, 1.2], command_vy_m_s: 0.0, command_heading_rad: 0.0,
                             command_yaw_rad_s: [-1.0, 1.0], zero_command_share: 0.0, edge_share: 0.0,
                             walk_turn_share: 0.0, single_axis_share: 0.0, fall_foot_depth_m: 0.12}
            curriculum:
              parameter: difficulty
              num_levels: 13
              per_section: true
              ranges: {gap_width: [0.05, 0.35], slope_deg: [5.0, 35.0], stair_height: [0.02, 0.18]}
          - envs: 2
            env:
              terrain: mixed
              terrain_options: {sections: [gaps], num_gaps: 6, gap_width: [0.05, 0.3], gap_spacing: [0.3, 0.8],
                                join_length_m: [0.6, 1.2]}
              task_options: {command_vx_m_s: [0.5, 1.2], command_vy_m_s: 0.0, command_heading_rad: 0.0,
                             command_yaw_rad_s: [-1.0, 1.0], zero_command_share: 0.0, edge_share: 0.0,
                             walk_turn_share: 0.0, single_axis_share: 0.0, fall_foot_depth_m: 0.12}
