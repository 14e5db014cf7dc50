;; luxogp controller: one expression per actuated joint giving its desired angle
;; in degrees relative to the joint's neutral angle, evaluated every time step.
;; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).
(luxogp-controller
  (format 1)
  (luxogp "0.1.0")
  (character "inchworm")
  (character_digest "ae58c26706e3031d")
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
    (run "inchworm_hop_quick")
    (seed 1)
    (generation 10)
    (fitness 0.9023075024101654)
    (population 150)
    (generations 12)
    (luxogp "0.1.0")
    (config "configs/inchworm_hop_quick.yaml"))
  (joint seg2_seg3 (% (+ a1 py) (+ a2 a2)))
  (joint seg3_seg4 (- (ifltz s0 vz py) (ifltz t a1 a0)))
  (joint seg2_seg1 (* (ifltz a0 vy a1) (* a0 py)))
  (joint seg1_seg0 (ifltz (- (* a1 vz) (- a2 27.272490109309153))
                          (- (- (ifltz px a0 vy) (+ pz vx)) (+ a3 vx))
                          (- a2 vy))))
