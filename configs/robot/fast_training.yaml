# models/a1's training settings on any task (docs/performance.md): five 2 ms physics steps per
# control step, the 8 envs over two worker processes, torch's update on both cores while they wait
extends: physics_2ms.yaml
training:
  vec: subproc
  workers: 2
  update_threads: 2
