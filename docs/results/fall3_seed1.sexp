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
    (goal_sensor "allotment"))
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
    (seed 1)
    (generation 36)
    (fitness 0.291897720839681)
    (population 250)
    (generations 60)
    (luxogp "0.1.0"))
  (joint j0 (+ goal_met goal_met))
  (joint j1 (+ (% vz 0.5240551048071623) a1))
  (joint j2 (ifltz (- a2 vx)
                   (ifltz a1
                          (- (- (- (- (ifltz a1
                                             (- (- (ifltz t t s0) (+ a2 a1))
                                                (ifltz a1 goal_met vz))
                                             goal_met)
                                      (ifltz a1 (- a2 vx) vz))
                                   (ifltz a1 goal_met vz))
                                (ifltz a1 goal_met vz))
                             (ifltz a1 goal_met vz))
                          goal_met)
                   (* (ifltz a1 (+ (+ (+ (ifltz a1 goal_met vz) px) px) px) goal_met)
                      (+ a0 11.880626546166752)))))
