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
    (name "hop_flight")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (params
      (goal_sensor "allotment")
      (end_on_fall false)
      (pace 0.1)
      (min_flight 0.1)
      (max_take_offs 10.0)
      (lift 0.001)))
  (sim
    (backend "mujoco")
    (dt 0.004166666666666667)
    (gravity 9.81)
    (solver_iterations 5)
    (floor_friction 0.8)
    (self_collision false)
    (settle_time 0.25)
    (control_rate nil)
    (target_smoothing 0.0))
  (fitness
    (phase "sqrt")
    (phase_clock "generations")
    (distance_unit 0.1)
    (weights
      (early 0.25)
      (still 0.5)
      (fall 3.0)
      (neutral 0.25)
      (chatter 0.5)
      (shuffle 0.5))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "swivel_lamp_hop_aimed")
    (seed 1)
    (generation 4)
    (fitness 0.5896446239181924)
    (population 150)
    (generations 20)
    (luxogp "0.1.0")
    (start_from "../docs/results/clock_hop_swivel_line.sexp"))
  (joint swivel 0.0)
  (joint j0 (ifltz (- goal_dist 1.4)
                   0.0
                   (ifltz (sin (+ 0.0 (* 6.085 t)))
                          (- 18.052
                             (* 20.347
                                (ifltz (- goal_dist 11.6655)
                                       (+ 0.65 (% goal_dist 33.33))
                                       1.0)))
                          (+ 18.052
                             (* 20.347
                                (ifltz (- goal_dist 11.6655)
                                       (+ 0.65 (% goal_dist 33.33))
                                       1.0))))))
  (joint j1 (ifltz (- goal_dist 1.4)
                   0.0
                   (ifltz (sin (+ 0.54 (* 6.085 t)))
                          (- -34.402
                             (* 0.0
                                (ifltz (- goal_dist 11.6655)
                                       (+ 0.65 (% goal_dist 33.33))
                                       1.0)))
                          (+ -34.402
                             (* 0.0
                                (ifltz (- goal_dist 11.6655)
                                       (+ 0.65 (% goal_dist 33.33))
                                       1.0))))))
  (joint j2 (ifltz (- goal_dist 1.4)
                   0.0
                   (ifltz (sin (+ 0.337 (* 6.085 t)))
                          (- 8.774
                             (* 56.881
                                (ifltz (* 56.881
                                          (ifltz (- goal_dist 11.6655)
                                                 (+ 0.65 (% goal_dist 33.33))
                                                 1.0))
                                       (+ 0.65 (% goal_dist 33.33))
                                       1.0)))
                          (+ 8.774 (* 56.881 (* 6.085 t)))))))
