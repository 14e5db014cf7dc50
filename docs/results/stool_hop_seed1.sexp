;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "stool")
  (character_digest "b3f83846fe4ba2f2")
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
    (dt 0.0020833333333333333)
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
    (miss_weight 1.0)
    (miss_radius 0.015))
  (origin
    (run "stool_hop_aimed")
    (seed 1)
    (generation 0)
    (fitness 0.9630289282804813)
    (population 150)
    (generations 20)
    (luxogp "0.1.0")
    (start_from "../docs/results/gait_stool.sexp"))
  (joint front_left_hip (ifltz (+ px 2.45795)
                               (ifltz (sin (+ 0.0 (* 12.258 t)))
                                      (- -18.727
                                         (* 2.785
                                            (ifltz (- goal_dist 0.299193)
                                                   (+ 0.977249 (% goal_dist 13.1508))
                                                   1.0)))
                                      (+ -18.727
                                         (* 2.785
                                            (ifltz (- goal_dist 0.299193)
                                                   (+ 0.977249 (% goal_dist 13.1508))
                                                   1.0))))
                               0.0))
  (joint front_right_hip (ifltz (+ px 2.45795)
                                (ifltz (sin (+ 0.0 (* 12.258 t)))
                                       (- -18.727
                                          (* 2.785
                                             (ifltz (- goal_dist 0.299193)
                                                    (+ 0.977249 (% goal_dist 13.1508))
                                                    1.0)))
                                       (+ -18.727
                                          (* 2.785
                                             (ifltz (- goal_dist 0.299193)
                                                    (+ 0.977249 (% goal_dist 13.1508))
                                                    1.0))))
                                0.0))
  (joint back_left_hip (ifltz (+ px 2.45795)
                              (ifltz (sin (+ 3.193 (* 12.258 t)))
                                     (- 15.77
                                        (* 25.008
                                           (ifltz (- goal_dist 0.299193)
                                                  (+ 0.977249 (% goal_dist 13.1508))
                                                  1.0)))
                                     (+ 15.77
                                        (* 25.008
                                           (ifltz (- goal_dist 0.299193)
                                                  (+ 0.977249 (% goal_dist 13.1508))
                                                  1.0))))
                              0.0))
  (joint back_right_hip (ifltz (+ px 2.45795)
                               (ifltz (sin (+ 3.193 (* 12.258 t)))
                                      (- 15.77
                                         (* 25.008
                                            (ifltz (- goal_dist 0.299193)
                                                   (+ 0.977249 (% goal_dist 13.1508))
                                                   1.0)))
                                      (+ 15.77
                                         (* 25.008
                                            (ifltz (- goal_dist 0.299193)
                                                   (+ 0.977249 (% goal_dist 13.1508))
                                                   1.0))))
                               0.0)))
