;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "stool")
  (character_digest "9b3dee2a1de205ed")
  (terminals t a0 a1 a2 a3 s0 px py pz vx vy vz goal_met goal_dist)
  (task
    (name "hop")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 0.0)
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
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.5)
      (fall 1.0)
      (neutral 0.25))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05))
  (origin
    (run "stool_hop_quick")
    (seed 1)
    (generation 8)
    (fitness 1.0518685977623958)
    (population 200)
    (generations 16)
    (luxogp "0.1.0")
    (config "configs/stool_hop_quick.yaml"))
  (joint front_left_hip (% (- (% t px) px) (* py (% goal_met a3))))
  (joint front_right_hip (% (% (% (% 7.06605075395926 pz) a1) a1) (- goal_met s0)))
  (joint back_left_hip (+ a0 (ifltz goal_dist a3 a1)))
  (joint back_right_hip (* (+ 5.291117319388938 a1) (- a3 a2))))
