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
    (rest_time 0.0))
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
    (seed 2)
    (generation 28)
    (fitness 1.1157716218238047)
    (population 400)
    (generations 50)
    (luxogp "0.1.0"))
  (joint j0 (% (- t t) (* a1 px)))
  (joint j1 (+ (ifltz px
                      (- py 8.164698732473688)
                      (- (ifltz px px s0) 8.164698732473688))
               (ifltz px (ifltz px px s0) (- (ifltz px px s0) 8.164698732473688))))
  (joint j2 (ifltz (- a2 goal_met)
                   (% (% (ifltz 28.396781653487984 -1.0179649205229708 vx)
                         (% 1.9628451884449483 vz))
                      (% goal_dist vx))
                   (+ (* (+ vz py)
                         (% (ifltz t goal_met (ifltz pz goal_dist t))
                            (% 1.9628451884449483 vz)))
                      (- (% goal_dist vx) (* vy py))))))
