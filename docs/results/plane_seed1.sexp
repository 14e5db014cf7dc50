;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "swivel_lamp")
  (character_digest "a769af837f95fd49")
  (terminals t a0 a1 a2 a3 s0 px py pz vx vy vz goal_met goal_dist goal_bearing)
  (task
    (name "goal_in_plane")
    (duration 3.0)
    (hit_tolerance 0.015)
    (rest_time 1.0)
    (goal_sensor "allotment")
    (end_on_fall false)
    (params
      (bearing_range -60.0 60.0)))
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
    (run "swivel_lamp_goal_in_plane")
    (seed 1)
    (generation 20)
    (fitness 0.35616198021246814)
    (population 250)
    (generations 30)
    (luxogp "0.1.0")
    (config "configs/swivel_lamp_goal_in_plane.yaml")
    (start_from "../docs/results/fall3_seed1.sexp"))
  (joint swivel (+ s0 (- t (- s0 goal_bearing))))
  (joint j0 (+ goal_met goal_met))
  (joint j1 (+ (% vz 0.5240551048071623) a2))
  (joint j2 (ifltz (- a3 vx)
                   (ifltz a2
                          (- (- (- (- (ifltz a2
                                             (- (- (- (- (- (ifltz a2
                                                                   (- (- (ifltz t
                                                                                (% pz
                                                                                   vx)
                                                                                s0)
                                                                         (+ a3 a2))
                                                                      (ifltz a2
                                                                             goal_met
                                                                             vz))
                                                                   goal_met)
                                                            (ifltz a2 (+ a3 a2) vz))
                                                         (ifltz a2 goal_met vz))
                                                      (ifltz a2 goal_met vz))
                                                   (% pz vx))
                                                (ifltz a2 goal_met vz))
                                             goal_met)
                                      (ifltz a2 (+ a3 a2) vz))
                                   (ifltz a2 goal_met vz))
                                (ifltz a2 goal_met vz))
                             (% pz vx))
                          goal_met)
                   (* (ifltz a2 (+ (ifltz a2 goal_met vz) px) goal_met) (- a3 vx)))))
