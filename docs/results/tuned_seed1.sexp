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
    (run "lamp_hop_tuned")
    (seed 1)
    (generation 29)
    (fitness 0.3593214378991332)
    (population 250)
    (generations 30)
    (luxogp "0.1.0")
    (config "configs/lamp_hop_tuned.yaml"))
  (joint j0 (+ (% goal_met goal_met) (% goal_met px)))
  (joint j1 (+ (+ s0 -20.2353772711487) -20.2353772711487))
  (joint j2 (ifltz (- a2 vx)
                   (+ goal_dist
                      (ifltz goal_dist
                             a0
                             (ifltz goal_dist
                                    a0
                                    (+ goal_dist
                                       (+ (ifltz goal_dist
                                                 a0
                                                 (+ goal_dist (+ goal_dist a0)))
                                          a0)))))
                   (% (% (* a2 a1) (% s0 a2)) a2))))
