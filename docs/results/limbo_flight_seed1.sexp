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
    (name "limbo")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (goal_sensor "allotment")
    (end_on_fall false)
    (pace 0.1)
    (params
      (pole_distance 0.18)
      (height_range 0.24 0.32)
      (pole_radius 0.01)
      (pole_length 0.8)
      (contact_links "head"))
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
      (pole 5.0)
      (chatter 0.5)
      (shuffle 0.5))
    (failure_penalty 100.0)
    (must_stand false)
    (rest_speed 0.05)
    (miss_weight 0.0)
    (miss_radius 0.015))
  (origin
    (run "lamp_limbo_flight")
    (seed 1)
    (generation 14)
    (fitness 0.6734479483326463)
    (population 250)
    (generations 40)
    (luxogp "0.1.0")
    (config "configs/lamp_limbo_flight.yaml")
    (start_from "../docs/results/hop_recipe_seed1.sexp"))
  (joint j0 (ifltz (- goal_dist 6.472297691721924)
                   -0.06542002041376832
                   (sin (sin (+ 0.01647929569530167
                                (sin (sin (* 5.3215509914195565 t))))))))
  (joint j1 (ifltz 5.3920756229779645
                   0.09644780357664028
                   (ifltz (sin (+ 0.16939572597926064
                                  (ifltz (ifltz (- goal_dist 4.50189693369717)
                                                -30.64197255819863
                                                (- goal_dist 4.6719313035533165))
                                         -44.05387676084875
                                         -33.14627933518033)))
                          -38.6154330552444
                          -28.90222600956811)))
  (joint j2 (ifltz (- goal_dist 2.8220241273096627)
                   (sin (sin (sin (sin (* (sin (% pz vx)) t)))))
                   (ifltz (sin (+ 0.4886768590138749 (* 7.725186108966128 t)))
                          (ifltz (* (sin (% pz vx)) t)
                                 -56.691672415276415
                                 90.85571990020715)
                          46.450885359809924))))
