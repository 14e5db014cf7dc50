;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "swivel_lamp")
  (character_digest "a769af837f95fd49")
  (terminals t a0 a1 a2 a3 s0 px py pz vx vy vz goal_met goal_dist)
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
    (run "swivel_lamp_hop_quick")
    (seed 1)
    (generation 9)
    (fitness 1.6276612364932905)
    (population 150)
    (generations 12)
    (luxogp "0.1.0")
    (config "configs/swivel_lamp_hop_quick.yaml"))
  (joint swivel (+ (ifltz a3 (ifltz vx (ifltz vx pz px) a1) (* a0 t)) (* a0 t)))
  (joint j0 (ifltz a2
                   (ifltz goal_met a0 goal_dist)
                   (* goal_met (ifltz a3 vy (- a2 pz)))))
  (joint j1 (- (ifltz t t 29.25351237405789) (* 3.50255604278977 (% px a1))))
  (joint j2 (% (- (% (ifltz a1 vx vy) goal_met) t) (% a0 (* goal_dist a3)))))
