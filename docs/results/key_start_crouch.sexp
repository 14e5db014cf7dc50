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
    (name "keyframes")
    (duration 2.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (params
      (goal_sensor "allotment")
      (end_on_fall false)
      (pace 0.1)
      (attitude false)
      (keys
        (-
          (t 0.4)
          (joints
            (j0 20.0)
            (j1 -25.0)
            (j2 25.0))
          (weight 2.0))
        (-
          (t 0.7)
          (min_height 0.03)
          (weight 1.0)))
      (angle_scale 30.0)
      (distance_scale 0.1))
    (terms "chatter" "shuffle")
    (term_params
      (min_flight 0.1)
      (max_take_offs 10.0)
      (lift 0.001)
      (air "base")
      (min_air 0.01)))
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
      (keys 6.0)
      (chatter 0.5)
      (shuffle 0.5))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "tools/key_start.py")
    (start "docs/results/hop_aimed_seed3.sexp")
    (hold 0.4))
  (joint j0 (ifltz (- t 0.4)
                   20.0
                   (ifltz (- goal_dist 1.0)
                          0.0
                          (ifltz (sin (+ 0.0 (* 6.085 t)))
                                 (ifltz (sin (+ 0.0 (* 6.085 t)))
                                        (- 18.052
                                           (* 20.347
                                              (ifltz (- goal_dist 9.0)
                                                     (+ 0.7 (% goal_dist 30.0))
                                                     1.0)))
                                        (+ 0.7 (% goal_dist 30.0)))
                                 (+ 18.052
                                    (* 20.347
                                       (ifltz (- goal_dist 9.0)
                                              (+ 0.7 (% goal_dist 30.0))
                                              1.0)))))))
  (joint j1 (ifltz (- t 0.4)
                   -25.0
                   (ifltz (+ 0.54 (* 6.085 t))
                          0.0
                          (ifltz (+ 0.54 (* 6.085 t))
                                 (- (ifltz (* 0.0
                                              (ifltz (* 6.085 t)
                                                     (+ 0.7 (% goal_dist 30.0))
                                                     1.0))
                                           (+ 0.7 (% goal_dist 30.0))
                                           1.0)
                                    (* 0.0 (+ 0.7 (% goal_dist 30.0))))
                                 (+ -34.402
                                    (* 0.0
                                       (ifltz (- goal_dist 9.0) (% goal_dist 30.0) 1.0)))))))
  (joint j2 (ifltz (- t 0.4)
                   25.0
                   (ifltz (- goal_dist 1.0)
                          0.0
                          (ifltz (sin (+ (* 56.881
                                            (ifltz (- goal_dist 9.0)
                                                   (ifltz (- goal_dist 9.0) 1.0 1.0)
                                                   1.0))
                                         (* 6.085 t)))
                                 (- 8.774
                                    (* 56.881
                                       (ifltz (- goal_dist 9.0)
                                              (+ 0.7 (% goal_dist 30.0))
                                              1.0)))
                                 (+ 8.774
                                    (* 56.881
                                       (ifltz (- goal_dist 9.0)
                                              (+ 0.7
                                                 (% goal_dist
                                                    (+ (+ (+ (+ (ifltz (sin 9.0)
                                                                       (- 8.774
                                                                          (- 8.774
                                                                             (* 56.881
                                                                                (ifltz (- goal_dist
                                                                                          9.0)
                                                                                       (% goal_dist
                                                                                          30.0)
                                                                                       1.0))))
                                                                       (+ 8.774
                                                                          (* 56.881
                                                                             (ifltz (% goal_dist
                                                                                       9.0)
                                                                                    (ifltz (- goal_dist
                                                                                              9.0)
                                                                                           1.0
                                                                                           1.0)
                                                                                    1.0))))
                                                                (- goal_dist 9.0))
                                                             (* 6.085 t))
                                                          (- goal_dist 9.0))
                                                       (* 6.085 t))))
                                              1.0))))))))
