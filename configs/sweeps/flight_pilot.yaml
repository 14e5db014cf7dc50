# A first look at the levers for hops (issue: hops an animator would keep), not a screening:
# the quick demo's budget, three seeds, hop against hop_flight (style terms for flight) and
# hop_flight with an actuator that cannot buzz (the trees at 30 Hz, a 30 ms low-pass).
name: flight_pilot
base: ../lamp_hop_quick_scratch.yaml
set: {export.enabled: false}
vary: task.name
values:
  - {label: hop, set: {task.name: hop}}
  - {label: flight, set: {task.name: hop_flight}}
  - {label: flight_act, set: {task.name: hop_flight, sim.control_rate: 30, sim.target_smoothing: 0.03}}
seeds: [1, 2, 3]
heldout: "0.05:0.60:12"
