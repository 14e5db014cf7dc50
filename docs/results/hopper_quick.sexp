;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "hopper")
  (character_digest "9e7ab00400d5362a")
  (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
  (task
    (name "hop")
    (duration 2.0)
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
    (run "hopper_hop_quick")
    (seed 1)
    (generation 11)
    (fitness 0.8615514605097045)
    (population 150)
    (generations 12)
    (luxogp "0.1.0")
    (config "configs/hopper_hop_quick.yaml"))
  (joint ankle (ifltz (+ (+ s0 -27.97758543528085) (* a0 a2))
                      s0
                      (ifltz (% vy vx) (% vy vx) (* px goal_met))))
  (joint knee (ifltz (+ a1 t) (* (- goal_met goal_met) goal_met) pz))
  (joint hip (ifltz (+ a2 a2) pz (ifltz s0 goal_dist px))))
