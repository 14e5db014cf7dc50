;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "lamp")
  (character_digest "13e16aa836c4d3ca")
  (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
  (task
    (name "hop")
    (duration 3.0)
    (hit_tolerance 0.015))
  (sim
    (backend "pybullet")
    (dt 0.004166666666666667)
    (gravity 9.81)
    (solver_iterations 5)
    (floor_friction 0.8)
    (self_collision false)
    (settle_time 0.25))
  (fitness
    (phase "sqrt")
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.5)
      (fall 1.0)
      (neutral 0.25))
    (failure_penalty 100.0))
  (origin
    (run "lamp_hop_table1")
    (seed 1)
    (generation 31)
    (fitness 1.1253455795401857)
    (population 400)
    (generations 50)
    (luxogp "0.1.0")
    (config "configs/lamp_hop_table1.yaml"))
  (joint j0 (ifltz (ifltz (- goal_dist pz)
                          (* (- (ifltz (* vy 24.55206290928041) (% pz vx) (% t a2))
                                goal_dist)
                             (ifltz px s0 vz))
                          (ifltz (* vy 24.55206290928041) (% pz vx) (% t a2)))
                   (% (+ goal_dist a2) (ifltz px s0 vz))
                   (- goal_dist (% (+ goal_dist a2) (ifltz px s0 vz)))))
  (joint j1 (ifltz (% px goal_met) (+ s0 goal_met) (% px goal_met)))
  (joint j2 (* (ifltz vx py (* py goal_met)) (ifltz (* (* py goal_met) goal_met) py a2))))
