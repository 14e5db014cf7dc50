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
    (run "hopper_hop_aimed")
    (seed 1)
    (generation 19)
    (fitness 0.6578170263416112)
    (population 150)
    (generations 20)
    (luxogp "0.1.0")
    (start_from "../docs/results/gait_hopper.sexp"))
  (joint ankle (ifltz (- goal_dist 1.5)
                      (* -2.0941841013336386 goal_met)
                      (ifltz (sin (+ (* 1.124
                                        (ifltz (* 14.0 t)
                                               (+ 0.45 (% goal_dist 10.0))
                                               1.0))
                                     (* 14.0 t)))
                             (- -7.656
                                (* 1.124
                                   (ifltz 1.124
                                          (ifltz (- goal_dist 5.5)
                                                 (+ 0.45 (% goal_dist 10.0))
                                                 1.0)
                                          1.0)))
                             (+ -7.656 (* 1.124 (* -2.0941841013336386 goal_met))))))
  (joint knee (ifltz (- goal_dist 1.5)
                     0.0
                     (ifltz (sin (+ 2.104 (* 14.0 t)))
                            (- 8.45
                               (* 2.899
                                  (ifltz (- goal_dist 5.5)
                                         (+ 0.45 (% goal_dist 10.0))
                                         1.0)))
                            (+ 8.45
                               (* 2.899
                                  (ifltz (- goal_dist 5.5)
                                         (+ 0.45 (% goal_dist 10.0))
                                         1.0))))))
  (joint hip (ifltz (- goal_dist 1.5)
                    0.0
                    (ifltz (sin (+ 3.991 (* 14.0 t)))
                           (- 9.949
                              (* 28.0
                                 (ifltz (- goal_dist 5.5)
                                        (+ 0.45 (% goal_dist 10.0))
                                        1.0)))
                           (+ 9.949
                              (* 28.0
                                 (ifltz (* 28.0
                                           (ifltz (- goal_dist 5.5)
                                                  (+ 0.45 (% goal_dist 10.0))
                                                  1.0))
                                        (+ 0.45 (% goal_dist 10.0))
                                        1.0)))))))
