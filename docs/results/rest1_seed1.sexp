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
    (hit_tolerance 0.015)
    (rest_time 1.0))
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
    (run "lamp_hop_tuned")
    (seed 1)
    (generation 27)
    (fitness 0.34319261785182964)
    (population 250)
    (generations 30)
    (luxogp "0.1.0"))
  (joint j0 (- (% vy goal_dist) (% vy goal_dist)))
  (joint j1 (* (- t goal_met) (% px (% pz pz))))
  (joint j2 (ifltz (+ (- (- px goal_met) s0) (- (* a2 pz) (% pz px)))
                   (ifltz (+ t t)
                          (- px goal_met)
                          (* (+ a1 goal_met) (- (- -17.49904840785473 goal_met) pz)))
                   (- (- (- px goal_met) (* a2 pz)) (* (* t a2) pz)))))
