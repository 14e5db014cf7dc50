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
    (rest_time 1.0)
    (goal_sensor "allotment")
    (end_on_fall false)
    (pace 0.1))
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
    (phase_clock "generations")
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.5)
      (fall 3.0)
      (neutral 0.25))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05))
  (origin
    (run "lamp_hop_tuned")
    (seed 3)
    (generation 50)
    (fitness 0.4116422222619784)
    (population 250)
    (generations 60)
    (luxogp "0.1.0"))
  (joint j0 (% (- a2 a2) a2))
  (joint j1 (* (% 15.199464659078316 goal_met)
               (+ (+ a1 (% 15.199464659078316 goal_met))
                  (% 15.199464659078316 goal_met))))
  (joint j2 (ifltz (* t
                      (* t
                         (% (+ (+ -0.9003488200319261 pz)
                               (* t
                                  (% (+ (+ (+ (+ -0.9003488200319261 pz)
                                              (% goal_met a1))
                                           (% goal_met (+ -0.9003488200319261 pz)))
                                        (% goal_met a0))
                                     vz)))
                            vz)))
                   (% (+ (+ (- t -26.074402596841637) vz)
                         (% (+ (+ -0.9003488200319261 pz) (+ -0.9003488200319261 pz))
                            vz))
                      vz)
                   (+ (- t -26.074402596841637) vz))))
