;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "swivel_lamp")
  (character_digest "a769af837f95fd49")
  (terminals t a0 a1 a2 a3 s0 px py pz vx vy vz goal_met goal_dist goal_bearing heading)
  (task
    (name "goal_in_plane")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (params
      (goal_sensor "allotment")
      (end_on_fall false)
      (pace 0.1)
      (bearing_range -60.0 60.0)
      (heading_sensor true))
    (terms "chatter" "shuffle")
    (term_params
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
    (run "swivel_lamp_goal_in_plane_heading")
    (seed 3)
    (generation 7)
    (fitness 0.6844622639142842)
    (population 250)
    (generations 30)
    (luxogp "0.1.0")
    (config "configs/swivel_lamp_goal_in_plane_heading.yaml")
    (start_from "../docs/results/clock_hop_swivel_heading.sexp"))
  (joint swivel (- goal_bearing heading))
  (joint j0 (ifltz (- goal_dist 1.4)
                   0.0
                   (ifltz (sin (+ 0.0 (* 7.055 t)))
                          (- 1.65
                             (* 15.96
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 60.0))
                                       1.0)))
                          (+ 1.65
                             (* 15.96
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 60.0))
                                       1.0))))))
  (joint j1 (ifltz (+ 0.946 (* 7.055 t))
                   0.0
                   (ifltz (sin (+ 0.946 (* 7.055 t)))
                          (- -37.486
                             (* 6.911
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 60.0))
                                       1.0)))
                          (+ -37.486
                             (* 6.911
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 60.0))
                                       1.0))))))
  (joint j2 (ifltz (- goal_dist 1.4)
                   0.0
                   (ifltz (sin (+ 0.0 (* 7.055 t)))
                          (- 5.947
                             (* 55.731
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 60.0))
                                       1.0)))
                          (+ 5.947
                             (* 55.731
                                (ifltz (- goal_dist 21.0)
                                       (+ 0.65 (% goal_dist 0.0))
                                       (* 7.055 t))))))))
